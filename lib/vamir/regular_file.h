#pragma once
// Input files read whole. Only regular files are opened: a directory's size reads as 2^63 - 1 on
// some systems (and allocating it fails), opening a FIFO for reading blocks until a writer comes,
// and a device never ends.
#include <string>

namespace vamir {

/// Checks that `path` names a regular file (after following symbolic links), without opening it.
/// \throw InputError "`path`: no such file" or "`path`: is not a regular file (a directory)".
void check_regular_file(const std::string& path);

/// The whole content of the regular file `path`.
/// \throw InputError naming `path` as check_regular_file, or when it cannot be opened or read.
std::string read_regular_file(const std::string& path);

}  // namespace vamir
