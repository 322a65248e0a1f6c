#pragma once
// Checks of output paths before a run, so that a missing directory fails at once and not after
// minutes of work.
#include <filesystem>
#include <string>

#include "vamir/error.h"

namespace vamir::cli {

/// `path` names a file whose directory exists. \throw UsageError naming `option`.
inline void check_output_file(const std::string& option, const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent))
    throw UsageError(option + " " + path + ": the directory " + parent.string() +
                     " does not exist");
  if (std::filesystem::is_directory(path))
    throw UsageError(option + " " + path + ": is a directory, not a file name");
}

/// `path` is a directory or nothing yet. \throw UsageError naming `option`.
inline void check_output_directory(const std::string& option, const std::string& path) {
  if (std::filesystem::exists(path) && !std::filesystem::is_directory(path))
    throw UsageError(option + " " + path + ": exists and is not a directory");
}

}  // namespace vamir::cli
