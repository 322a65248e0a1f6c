#include "vamir/regular_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "vamir/error.h"

namespace vamir {
namespace {

std::string kind(std::filesystem::file_type type) {
  switch (type) {
    case std::filesystem::file_type::directory:
      return " (a directory)";
    case std::filesystem::file_type::fifo:
      return " (a FIFO)";
    case std::filesystem::file_type::block:
    case std::filesystem::file_type::character:
      return " (a device)";
    case std::filesystem::file_type::socket:
      return " (a socket)";
    default:
      return "";
  }
}

// Closes the descriptor on every path out.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

void check_regular_file(const std::string& path) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) throw InputError(path + ": no such file");
  if (!std::filesystem::is_regular_file(status))
    throw InputError(path + ": is not a regular file" + kind(status.type()));
}

std::string read_regular_file(const std::string& path) {
  check_regular_file(path);
  // O_NONBLOCK: should the path become a FIFO after the check, opening it does not wait for a
  // writer; the descriptor's own type is checked again below.
  const Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (file.fd < 0) throw InputError(path + ": cannot open the file (" + std::strerror(errno) + ")");
  struct stat info {};
  if (::fstat(file.fd, &info) != 0 || !S_ISREG(info.st_mode))
    throw InputError(path + ": is not a regular file");
  std::string bytes(std::size_t(info.st_size), '\0');
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ::ssize_t n = ::read(file.fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      throw InputError(path + ": reading the file failed (" +
                       (n < 0 ? std::strerror(errno) : "it became shorter") + ")");
    done += std::size_t(n);
  }
  return bytes;
}

std::string read_regular_file(const std::string& path, MemoryBudget& budget) {
  check_regular_file(path);
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec)
    budget.charge(std::int64_t(std::min<std::uintmax_t>(size, std::uintmax_t(1) << 62)), path,
                  "the file's " + std::to_string(size) + " bytes");
  return read_regular_file(path);
}

}  // namespace vamir
