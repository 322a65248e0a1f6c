#include "vamir/openfoam/case_layout.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <optional>

#include "vamir/error.h"
#include "vamir/openfoam/foam_file.h"

namespace fs = std::filesystem;

namespace vamir::inline openfoam {
namespace {

/// The value of a time directory's name, when the whole name is a finite number.
std::optional<double> time_value(const std::string& name) {
  double v = 0;
  const auto [end, ec] = std::from_chars(name.data(), name.data() + name.size(), v);
  if (ec != std::errc() || end != name.data() + name.size() || !std::isfinite(v)) return {};
  return v;
}

bool has_mesh(const std::string& dir) {
  return !existing_foam_path(dir + "/constant/polyMesh/faces").empty();
}

std::vector<std::string> time_directories(const std::string& dir) {
  std::vector<std::string> times;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    std::error_code type_ec;
    const std::string name = entry.path().filename().string();
    if (entry.is_directory(type_ec) && time_value(name)) times.push_back(name);
  }
  return times;
}

void sort_by_value(std::vector<std::string>& times) {
  std::stable_sort(times.begin(), times.end(), [](const std::string& a, const std::string& b) {
    return *time_value(a) < *time_value(b);
  });
}

/// The times of the root (when it has a mesh) and of processor0 (when there is one).
std::vector<std::string> root_times(const std::string& case_dir) {
  return has_mesh(case_dir) ? time_directories(case_dir) : std::vector<std::string>{};
}
std::vector<std::string> processor_times(const std::string& case_dir) {
  const std::vector<std::string> processors = processor_directories(case_dir);
  return processors.empty() ? std::vector<std::string>{} : time_directories(processors.front());
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

/// The times for a message: all of them, or the first and last few of a long series.
std::string times_text(const std::vector<std::string>& times) {
  constexpr std::size_t shown = 5;
  if (times.size() <= 2 * shown + 2) return comma_list(times);
  const std::vector<std::string> first(times.begin(), times.begin() + shown);
  const std::vector<std::string> last(times.end() - shown, times.end());
  return comma_list(first) + ", ... (" + std::to_string(times.size() - 2 * shown) + " more), " +
         comma_list(last);
}

}  // namespace

bool is_case_directory(const std::string& path) {
  return has_mesh(path) || has_mesh(path + "/processor0");
}

std::vector<std::string> processor_directories(const std::string& case_dir) {
  std::vector<std::string> dirs;
  std::error_code ec;
  while (fs::is_directory(case_dir + "/processor" + std::to_string(dirs.size()), ec))
    dirs.push_back(case_dir + "/processor" + std::to_string(dirs.size()));
  return dirs;
}

std::vector<std::string> case_times(const std::string& case_dir, CaseLayout layout) {
  std::vector<std::string> times;
  if (layout != CaseLayout::decomposed) times = root_times(case_dir);
  if (layout != CaseLayout::reconstructed)
    for (const std::string& t : processor_times(case_dir))
      if (!contains(times, t)) times.push_back(t);
  sort_by_value(times);
  return times;
}

ChosenTime choose_time(const std::string& case_dir, const std::string& time, CaseLayout layout) {
  if (!is_case_directory(case_dir))
    throw InputError(case_dir + ": not an OpenFOAM case (no constant/polyMesh/faces, nor " +
                     "processor0/constant/polyMesh/faces)");
  const std::vector<std::string> times = case_times(case_dir, layout);
  if (times.empty())
    throw InputError(case_dir + ": no time directories" +
                     (layout == CaseLayout::reconstructed ? " beside constant/polyMesh"
                      : layout == CaseLayout::decomposed  ? " in processor0"
                                                          : ""));
  std::string name;
  if (time == "latest") {
    name = times.back();
  } else if (contains(times, time)) {
    name = time;
  } else if (const auto value = time_value(time)) {
    for (const std::string& t : times)
      if (*time_value(t) == *value) name = t;
  }
  if (name.empty())
    throw InputError(case_dir + ": no time directory '" + time + "'; the times are " +
                     times_text(times));
  ChosenTime chosen{name, layout};
  if (layout == CaseLayout::automatic)
    chosen.layout =
        contains(root_times(case_dir), name) ? CaseLayout::reconstructed : CaseLayout::decomposed;
  return chosen;
}

}  // namespace vamir::openfoam
