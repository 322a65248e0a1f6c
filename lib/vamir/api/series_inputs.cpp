#include "vamir/api/series_inputs.h"

#include "vamir/error.h"
#include "vamir/io/collection.h"

namespace vamir::inline api {
namespace {

bool names_several_times(const ReadOptions& options) {
  return options.time && (*options.time == "all" || options.time->find(',') != std::string::npos);
}

bool is_collection(const std::string& path) { return lower_extension(path) == ".pvd"; }

}  // namespace

bool is_series(const std::vector<std::string>& paths, const ReadOptions& options) {
  return paths.size() > 1 || (paths.size() == 1 && is_collection(paths[0])) ||
         names_several_times(options);
}

std::vector<SeriesInput> series_inputs(const std::vector<std::string>& paths,
                                       const ReadOptions& options) {
  if (paths.empty()) throw UsageError("a series needs at least one input");
  const bool several_times = names_several_times(options);
  std::vector<SeriesInput> steps;
  if (paths.size() == 1 && is_collection(paths[0])) {
    if (several_times)
      throw UsageError("--time " + *options.time + " names times of OpenFOAM cases; " + paths[0] +
                       " is a collection, whose steps are its DataSets");
    for (CollectionStep& s : read_collection(paths[0]))
      steps.push_back({std::move(s.time), std::move(s.file), options});
    return steps;
  }
  if (paths.size() == 1) {
    for (std::string& time : input_times(paths[0], options.time.value_or("latest"))) {
      ReadOptions one = options;
      one.time = time;
      steps.push_back({std::move(time), paths[0], std::move(one)});
    }
    return steps;
  }
  if (several_times)
    throw UsageError("--time " + *options.time +
                     " makes a series of one OpenFOAM case; with several inputs each input is a "
                     "step (give one time, or none)");
  for (std::size_t i = 0; i < paths.size(); ++i) {
    if (is_collection(paths[i]))
      throw UsageError(paths[i] + ": a collection is a series of its own; give it alone");
    steps.push_back({std::to_string(i), paths[i], options});
  }
  return steps;
}

}  // namespace vamir::inline api
