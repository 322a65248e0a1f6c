#pragma once
// The options of every command that reads a fraction file: --spacing and --origin (for .npy
// inputs) and --time (for OpenFOAM case directories), bound to the facade's ReadOptions
// (api/problem_files.h).
#include <CLI/CLI.hpp>

#include "vamir/api/problem_files.h"

namespace vamir::cli {

/// Adds --spacing and --origin to `command` (one value for every axis, or one per axis) and
/// --time.
void add_input_options(CLI::App* command, ReadOptions& options);

}  // namespace vamir::cli
