#pragma once
// Checks of output paths before a run, so that a missing directory, a name too long or an output
// that would destroy an input fails at once and not after minutes of work.
#include <string>
#include <vector>

namespace vamir::cli {

/// A path as the command line named it: the option (or "the input") and its value.
struct NamedPath {
  std::string option;
  std::string path;
};

/// `path` names a file whose directory exists, with a name the filesystem accepts.
/// \throw UsageError naming `option`.
void check_output_file(const std::string& option, const std::string& path);

/// `path` is a directory or nothing yet, in a directory that exists. \throw UsageError naming
/// `option`.
void check_output_directory(const std::string& option, const std::string& path);

/// No output is one of the inputs or another output: the same canonical path (symlinks
/// resolved), or the same file through a hard link. Empty paths are skipped.
/// \throw UsageError naming both options and paths.
void check_distinct_paths(const std::vector<NamedPath>& inputs,
                          const std::vector<NamedPath>& outputs);

}  // namespace vamir::cli
