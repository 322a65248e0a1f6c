#pragma once
// Input files read whole. Only regular files are opened: a directory's size reads as 2^63 - 1 on
// some systems (and allocating it fails), opening a FIFO for reading blocks until a writer comes,
// and a device never ends.
#include <string>

#include "vamir/budget.h"

namespace vamir {

/// Checks that `path` names a regular file (after following symbolic links), without opening it.
/// \throw InputError "`path`: no such file" or "`path`: is not a regular file (a directory)".
void check_regular_file(const std::string& path);

/// The whole content of the regular file `path`.
/// \throw InputError naming `path` as check_regular_file, or when it cannot be opened or read.
std::string read_regular_file(const std::string& path);

/// read_regular_file(path), after charging the file's size to `budget`, so that a file larger
/// than the memory limit is refused before it is read.
/// \throw InputError as read_regular_file, or as MemoryBudget::charge ("`path`: the file's N
/// bytes brings the estimated peak memory to ...").
std::string read_regular_file(const std::string& path, MemoryBudget& budget);

}  // namespace vamir
