#pragma once
// One output file as a transaction of its own (output_transaction.h): written under an
// unpredictable temporary name beside the target and renamed when complete, so a failed run
// never leaves a half-written file (docs/ARCHITECTURE.md, "Conventions").
#include <functional>
#include <ostream>
#include <string>

namespace vamir {

/// Calls `write` with a binary stream to a new temporary file next to `path`, then renames it
/// onto `path` (replacing a file or symlink there, never writing through it). If `write` throws
/// or the stream fails, the temporary file is removed and the error propagates.
/// \throw InputError naming `path` when the file cannot be created, written or renamed.
void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace vamir
