#include "output_paths.h"

#include <climits>
#include <filesystem>

#include "vamir/error.h"

namespace vamir::cli {
namespace {

namespace fs = std::filesystem;

void check_name_and_parent(const std::string& option, const std::string& path) {
  if (fs::path(path).filename().string().size() > NAME_MAX)
    throw UsageError(option + " " + path + ": the file name is longer than " +
                     std::to_string(NAME_MAX) + " bytes");
  const fs::path parent = fs::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !fs::is_directory(parent, ec))
    throw UsageError(option + " " + path + ": the directory " + parent.string() +
                     " does not exist");
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::equivalent(a, b, ec) && !ec) return true;
  std::error_code ea, eb;
  const fs::path ca = fs::weakly_canonical(a, ea), cb = fs::weakly_canonical(b, eb);
  return !ea && !eb && ca == cb;
}

}  // namespace

void check_output_file(const std::string& option, const std::string& path) {
  check_name_and_parent(option, path);
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw UsageError(option + " " + path + ": is a directory, not a file name");
}

void check_output_directory(const std::string& option, const std::string& path) {
  check_name_and_parent(option, path);
  std::error_code ec;
  if (fs::exists(path, ec) && !fs::is_directory(path, ec))
    throw UsageError(option + " " + path + ": exists and is not a directory");
}

void check_distinct_paths(const std::vector<NamedPath>& inputs,
                          const std::vector<NamedPath>& outputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const NamedPath& out = outputs[i];
    if (out.path.empty()) continue;
    for (const NamedPath& in : inputs)
      if (!in.path.empty() && same_file(out.path, in.path))
        throw UsageError(out.option + " " + out.path + " is the same file as " + in.option + " " +
                         in.path + "; an output must not replace an input");
    for (std::size_t j = 0; j < i; ++j)
      if (!outputs[j].path.empty() && same_file(out.path, outputs[j].path))
        throw UsageError(out.option + " " + out.path + " is the same file as " + outputs[j].option +
                         " " + outputs[j].path + "; give every output its own name");
  }
}

}  // namespace vamir::cli
