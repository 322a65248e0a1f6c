#pragma once
// Time series: one run per time of an OpenFOAM case (`--time all` or `--time T1,T2,...`), each
// writing the files its output patterns name with `{time}` replaced by the time, and a ParaView
// collection (.pvd) of the finished outputs, rewritten after every step so that a step that fails
// leaves the collection listing exactly the steps before it.
#include <string>

#include "vamir/api/problem_files.h"
#include "vamir/function_ref.h"

namespace vamir::cli {

/// True when `options.time` names more than one time ("all", or a list with a comma).
bool is_series(const ReadOptions& options);

/// The outputs of one step, `{time}` replaced.
struct SeriesStep {
  std::string time;
  std::string output;
  std::string report;  ///< "" when none was asked for
  std::string trace;   ///< "" when none was asked for
};

/// The .pvd a pattern's series is listed in: the pattern without `{time}` (and a `_`, `-` or `.`
/// just before it), with the extension .pvd: out_{time}.vtp -> out.pvd.
std::string collection_path(const std::string& output_pattern);

/// Runs `step` for every time `input` and `options.time` name, in order, then lists its output
/// in collection_path(output_pattern). \throw UsageError when output_pattern (or a non-empty
/// report or trace pattern) lacks `{time}`; whatever `step` throws, prefixed with the time.
void run_series(const std::string& input, const ReadOptions& options, const SeriesStep& patterns,
                FunctionRef<void(const SeriesStep&)> step);

}  // namespace vamir::cli
