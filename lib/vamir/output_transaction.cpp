#include "vamir/output_transaction.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <random>
#include <stdexcept>
#include <streambuf>

#include "vamir/error.h"

namespace vamir {
namespace {

namespace fs = std::filesystem;
using Kind = OutputTransaction::Staged::Kind;

/// Every temporary of the process, so that a signal watcher can remove them (remove_temporary_
/// outputs). A file is created and listed under one lock, and a commit renames under it, so the
/// watcher sees either nothing of an output or all of its temporaries.
struct Registry {
  std::mutex mutex;
  std::vector<std::pair<std::string, bool>> entries;  ///< path, is a directory
  bool closing = false;                               ///< the process is ending on a signal
};

Registry& registry() {
  // Never destroyed: a signal may arrive while static objects are being destroyed at exit.
  static Registry* const r = new Registry;
  return *r;
}

void unlist(Registry& r, const std::string& path) {
  for (auto it = r.entries.begin(); it != r.entries.end(); ++it)
    if (it->first == path) {
      r.entries.erase(it);
      return;
    }
}

void remove_temporary(const std::string& path, bool is_directory) {
  std::error_code ignored;
  if (is_directory)
    fs::remove_all(path, ignored);
  else
    ::unlink(path.c_str());
}

std::string system_reason(int error) { return std::strerror(error); }

/// The directory a target lives in, "." for a bare name.
std::string directory_of(const std::string& target) {
  const fs::path parent = fs::path(target).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

void check_name_length(const std::string& target) {
  if (fs::path(target).filename().string().size() > NAME_MAX)
    throw InputError(target + ": the file name is longer than " + std::to_string(NAME_MAX) +
                     " bytes (" + system_reason(ENAMETOOLONG) + ")");
}

/// `.vamir-` and 12 random letters and digits (62^12 names: a collision with a planted name is
/// refused by O_EXCL and retried), then `extension` when short. The name stays short so that a
/// target name near the length limit still has a temporary beside it.
std::string temporary_name(const std::string& directory, const std::string& extension) {
  static constexpr char letters[] =
      "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  thread_local std::mt19937_64 random{std::random_device{}()};
  std::uniform_int_distribution<int> pick(0, int(sizeof letters) - 2);
  std::string name = ".vamir-";
  for (int i = 0; i < 12; ++i) name += letters[pick(random)];
  if (extension.size() <= 16) name += extension;
  return (fs::path(directory) / name).string();
}

/// Creates a new temporary file (O_EXCL: never an existing name or a symlink) beside `target`
/// and lists it; returns its path and open descriptor. The caller holds the registry's lock.
std::pair<std::string, int> create_file(Registry& r, const std::string& target) {
  if (r.closing) throw Cancelled();
  check_name_length(target);
  const std::string directory = directory_of(target);
  const std::string extension = fs::path(target).extension().string();
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string path = temporary_name(directory, extension);
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd >= 0) {
      r.entries.emplace_back(path, false);
      return {std::move(path), fd};
    }
    if (errno != EEXIST)
      throw InputError(target + ": cannot create a file in " + directory + " (" +
                       system_reason(errno) + ")");
  }
  throw InputError(target + ": cannot find a free temporary name in " + directory);
}

/// A stream buffer over a file descriptor that keeps the system's reason of a failed write.
class DescriptorBuffer : public std::streambuf {
 public:
  explicit DescriptorBuffer(int fd) : fd_(fd) { setp(buffer_, buffer_ + sizeof buffer_); }
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (!flush_buffer()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return flush_buffer() ? 0 : -1; }

 private:
  bool flush_buffer() {
    const char* at = pbase();
    while (at < pptr()) {
      const ssize_t n = ::write(fd_, at, std::size_t(pptr() - at));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        error_ = n < 0 ? errno : EIO;
        return false;
      }
      at += n;
    }
    setp(buffer_, buffer_ + sizeof buffer_);
    return true;
  }

  int fd_;
  int error_ = 0;
  char buffer_[1 << 16];
};

/// One rename of a commit, with what undoes it.
struct Move {
  std::string from, to;
  std::string backup;  ///< a hard link to the file `to` replaced, "" when none
};

/// Where a merged directory's entries go: each file of `from` into `to`.
void add_merged_moves(const OutputTransaction::Staged& s, std::vector<Move>& moves) {
  std::error_code ec;
  for (fs::directory_iterator it(s.from, ec), end; !ec && it != end; it.increment(ec))
    moves.push_back({it->path().string(), (fs::path(s.to) / it->path().filename()).string(), ""});
  if (ec) throw InputError(s.to + ": cannot list the files written (" + ec.message() + ")");
}

/// A hard link to the file a move replaces, so a failed commit can put it back. Filesystems
/// without hard links (and immutable files) get none; the rename then decides.
void take_backup(Registry& r, Move& m) {
  struct stat st {};
  if (::lstat(m.to.c_str(), &st) != 0 || S_ISDIR(st.st_mode)) return;
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string backup = temporary_name(directory_of(m.to), "");
    if (::link(m.to.c_str(), backup.c_str()) == 0) {
      r.entries.emplace_back(backup, false);
      m.backup = std::move(backup);
      return;
    }
    if (errno != EEXIST) return;
  }
}

/// Puts back the first `done` moves, latest first: the new output back to its temporary name
/// and the replaced file back from its link. A link that cannot be put back is kept (and no
/// longer listed as a temporary): it is then the only name of the earlier file.
void undo(Registry& r, std::vector<Move>& moves, std::size_t done) {
  while (done-- > 0) {
    Move& m = moves[done];
    ::rename(m.to.c_str(), m.from.c_str());
    if (!m.backup.empty() && ::rename(m.backup.c_str(), m.to.c_str()) != 0) {
      unlist(r, m.backup);
      m.backup.clear();
    }
  }
}

void remove_backups(Registry& r, const std::vector<Move>& moves) {
  for (const Move& m : moves)
    if (!m.backup.empty()) {
      ::unlink(m.backup.c_str());
      unlist(r, m.backup);
    }
}

}  // namespace

OutputTransaction::~OutputTransaction() {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  for (auto s = staged_.rbegin(); s != staged_.rend(); ++s) {
    remove_temporary(s->from, s->kind != Kind::file);
    unlist(r, s->from);
  }
}

std::string OutputTransaction::file(const std::string& target) {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  auto [path, fd] = create_file(r, target);
  ::close(fd);
  staged_.push_back({Kind::file, path, target});
  return path;
}

void OutputTransaction::write(const std::string& target,
                              const std::function<void(std::ostream&)>& write) {
  Registry& r = registry();
  int fd = -1;
  {
    const std::lock_guard lock(r.mutex);
    auto created = create_file(r, target);
    fd = created.second;
    staged_.push_back({Kind::file, created.first, target});
  }
  DescriptorBuffer buffer(fd);
  int error = 0;
  try {
    std::ostream out(&buffer);
    write(out);
    out.flush();
    if (!out) error = buffer.error() != 0 ? buffer.error() : EIO;
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) throw InputError(target + ": writing failed (" + system_reason(error) + ")");
}

std::string OutputTransaction::directory(const std::string& target) {
  check_name_length(target);
  struct stat st {};
  const bool exists = ::stat(target.c_str(), &st) == 0;
  if (!exists && errno != ENOENT)
    throw InputError(target + ": cannot use the directory (" + system_reason(errno) + ")");
  if (exists && !S_ISDIR(st.st_mode)) throw InputError(target + ": exists and is not a directory");
  // A new directory is made beside its name and renamed at commit; files for an existing one
  // are gathered inside it, on the same filesystem as their final names.
  const std::string parent = exists ? target : directory_of(target);
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  if (r.closing) throw Cancelled();
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string path = temporary_name(parent, "");
    if (::mkdir(path.c_str(), 0777) == 0) {
      r.entries.emplace_back(path, true);
      staged_.push_back({exists ? Kind::merged_directory : Kind::new_directory, path, target});
      return path;
    }
    if (errno != EEXIST)
      throw InputError(target + ": cannot create a directory in " + parent + " (" +
                       system_reason(errno) + ")");
  }
  throw InputError(target + ": cannot find a free temporary name in " + parent);
}

void OutputTransaction::commit(const std::atomic<bool>* cancel) {
  if (committed_) throw std::logic_error("OutputTransaction::commit called twice");
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  if (r.closing || (cancel && cancel->load())) throw Cancelled();  // the destructor cleans up
  std::vector<Move> moves;
  for (const Staged& s : staged_)
    if (s.kind == Kind::merged_directory)
      add_merged_moves(s, moves);
    else
      moves.push_back({s.from, s.to, ""});
  for (Move& m : moves) take_backup(r, m);
  for (std::size_t i = 0; i < moves.size(); ++i)
    if (::rename(moves[i].from.c_str(), moves[i].to.c_str()) != 0) {
      const int error = errno;
      undo(r, moves, i);
      remove_backups(r, moves);
      throw InputError(moves[i].to + ": cannot put the output in place (" + system_reason(error) +
                       "); no output of the run was changed");
    }
  remove_backups(r, moves);
  for (const Staged& s : staged_) {
    if (s.kind == Kind::merged_directory) remove_temporary(s.from, true);
    unlist(r, s.from);
  }
  staged_.clear();
  committed_ = true;
}

void remove_temporary_outputs() noexcept {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  r.closing = true;
  for (auto e = r.entries.rbegin(); e != r.entries.rend(); ++e)
    remove_temporary(e->first, e->second);
  r.entries.clear();
}

}  // namespace vamir
