#pragma once
// The truth options `score`, `compare` and `reconstruct` share: --truth and --samples-per-cell.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "vamir/truth/interface_distance.h"

namespace vamir::cli {

struct TruthArguments {
  std::vector<std::string> specs;  ///< api::read_truth's specs; empty: no distance
  DistanceOptions distance;
};

/// Adds --truth (repeatable) and --samples-per-cell to `command`.
void add_truth_options(CLI::App* command, TruthArguments& arguments);

}  // namespace vamir::cli
