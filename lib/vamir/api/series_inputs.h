#pragma once
// Time series of inputs: the steps a list of inputs names, each read like a single input
// (problem_files.h), for commands that run once per step (vamir reconstruct's series).
#include <string>
#include <vector>

#include "vamir/api/problem_files.h"

namespace vamir::inline api {

/// One step of a series: the name it goes by (in output file names and the collection written
/// of them) and how to read it.
struct SeriesInput {
  std::string time;
  std::string path;
  ReadOptions options;  ///< the caller's, with time set to the step's for an OpenFOAM case
};

/// True when `paths` and `options` name a series: several paths, a ParaView collection (.pvd),
/// or options.time naming several times ("all", or a list with a comma).
bool is_series(const std::vector<std::string>& paths, const ReadOptions& options);

/// The steps of a series:
///  - one OpenFOAM case with options.time "all" or "T1,T2,...": one step per time (input_times),
///    named by it;
///  - one .pvd collection (io/collection.h): its DataSets in order, named by their timesteps;
///  - several paths: one step per path in order, named 0, 1, 2, ...; a path may not be a
///    collection, and options.time, when set, applies to every one (one time each).
/// \throw UsageError when paths is empty, or a time series comes with several paths or a .pvd;
/// InputError as input_times and read_collection.
std::vector<SeriesInput> series_inputs(const std::vector<std::string>& paths,
                                       const ReadOptions& options = {});

}  // namespace vamir::inline api
