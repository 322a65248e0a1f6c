#pragma once
// The options of every command that reads a fraction file: --spacing and --origin (for .npy
// inputs) and --time (for OpenFOAM case directories), bound to the facade's ReadOptions
// (api/problem_files.h).
#include <CLI/CLI.hpp>

#include "vamir/api/problem_files.h"

namespace vamir::cli {

/// Whether a command's --time takes a series of times (series.h) or one time.
enum class TimeSeries { one_time, series };

/// Adds --spacing and --origin to `command` (one value for every axis, or one per axis) and
/// --time. With TimeSeries::one_time, a --time naming several ("all", T1,T2,...) is a usage
/// error saying which commands take a series.
void add_input_options(CLI::App* command, ReadOptions& options,
                       TimeSeries times = TimeSeries::one_time);

}  // namespace vamir::cli
