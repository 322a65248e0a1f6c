#pragma once
// All outputs of a run or none (docs/ARCHITECTURE.md, "Conventions"): every file and directory is
// first written under an unpredictable temporary name in its target's directory, created
// exclusively and never through a symlink, and renamed into place only when every one of them was
// written. A failure, a cancellation or a transaction destroyed without commit removes every
// temporary, so earlier files of the same names stay as they were.
#include <atomic>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace vamir {

/// The outputs of one run. Not copyable; one transaction per run and thread.
class OutputTransaction {
 public:
  OutputTransaction() = default;
  OutputTransaction(const OutputTransaction&) = delete;
  OutputTransaction& operator=(const OutputTransaction&) = delete;
  /// Removes every temporary file and directory not committed.
  ~OutputTransaction();

  /// A new, empty temporary file in `target`'s directory, named `.vamir-` and 12 random letters
  /// and digits plus `target`'s extension (so writers that choose the format by extension choose
  /// the same one), with the permissions a new file gets (0666 less the umask). A writer writes it
  /// by path (directly or through write_atomically); commit renames it onto `target`, replacing
  /// a file or symlink there (never writing through the symlink).
  /// \throw InputError naming `target` when the file cannot be created (no such directory, no
  /// permission, a name too long); Cancelled when the process is ending on a signal.
  std::string file(const std::string& target);

  /// Writes `write`'s bytes to file(target) through a stream. \throw InputError as file(), or
  /// when a write fails (naming `target` and the system's reason); whatever `write` throws.
  void write(const std::string& target, const std::function<void(std::ostream&)>& write);

  /// A new, empty temporary directory for the files of the directory `target`: beside `target`
  /// when it does not exist (commit renames the directory into place), inside it when it does
  /// (commit moves each file into `target`, replacing files of the same names).
  /// \throw InputError naming `target` when it exists and is not a directory, or the temporary
  /// directory cannot be made; Cancelled when the process is ending on a signal.
  std::string directory(const std::string& target);

  /// Renames every output into place, in the order they were staged, with the signal cleanup
  /// (remove_temporary_outputs) held off until it is done. When `cancel` is set, nothing is
  /// renamed. When a rename fails, those already made are undone (a replaced file is restored
  /// from a hard link taken before, where the filesystem allows one) and the temporaries removed.
  /// \throw Cancelled when `cancel` is set or the process is ending on a signal; InputError naming the target and the reason when a
  /// rename fails; std::logic_error when called twice.
  void commit(const std::atomic<bool>* cancel = nullptr);

  /// One staged output: a temporary `from` that commit moves to `to`.
  struct Staged {
    enum class Kind { file, new_directory, merged_directory };
    Kind kind = Kind::file;
    std::string from;
    std::string to;
  };

 private:
  std::vector<Staged> staged_;
  bool committed_ = false;
};

/// Removes the temporary files and directories of every open transaction of the process and
/// stops new ones (file() and commit() then throw), waiting for a commit in progress to finish
/// first; for a signal watcher that ends the process right after. Safe from any thread; not from
/// a signal handler.
void remove_temporary_outputs() noexcept;

}  // namespace vamir
