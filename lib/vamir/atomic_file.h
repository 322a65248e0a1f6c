#pragma once
// Output files are written to a temporary name beside the target and renamed when complete, so a
// failed run never leaves a half-written file (docs/ARCHITECTURE.md, "Conventions").
#include <functional>
#include <ostream>
#include <string>

namespace vamir {

/// Calls `write` with a binary stream to a temporary file next to `path`, then renames it onto
/// `path`. If `write` throws or the stream fails, the temporary file is removed and the error
/// propagates. \throw InputError when the file cannot be created or written.
void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace vamir
