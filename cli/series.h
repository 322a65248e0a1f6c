#pragma once
// Time series: one run per step (api/series_inputs.h: the times of an OpenFOAM case with `--time
// all` or `--time T1,T2,...`, the DataSets of a .pvd collection, or several input files), each
// writing the files its output patterns name with `{time}` replaced by the step's time, and a
// ParaView collection (.pvd) of the finished outputs, rewritten in every step's transaction
// (output_transaction.h) so that a step that fails leaves neither its outputs nor a collection
// listing them: exactly the steps before it.
#include <string>

#include "vamir/api/problem_files.h"
#include "vamir/api/series_inputs.h"
#include "vamir/function_ref.h"
#include "vamir/output_transaction.h"

namespace vamir::cli {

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

/// Runs `step` for every step `inputs` and `options` name (series_inputs), in order, with a
/// transaction it writes the step's outputs into; lists its output in collection_path(
/// output_pattern) in the same transaction, commits it (cancelled by the interrupt flag) and
/// prints what `step` returned. \throw UsageError when output_pattern (or a non-empty report or
/// trace pattern) lacks `{time}`, or the collection would overwrite an input collection;
/// Cancelled; whatever `step` throws, an InputError prefixed with the step's time.
void run_series(
    const std::vector<std::string>& inputs, const ReadOptions& options, const SeriesStep& patterns,
    FunctionRef<std::string(const SeriesInput&, const SeriesStep&, OutputTransaction&)> step);

}  // namespace vamir::cli
