#pragma once
// The evolution options `reconstruct` and `compare` share: --seed, -D, and the weights, threshold,
// cap and tolerance that default to each strategy's own values when not given.
#include <CLI/CLI.hpp>

#include "vamir/strategy/strategy.h"

namespace vamir::cli {

/// What the options bind to: CLI11 binds plain values, and the optional fields of `parameters`
/// are set from the ones given (evolution_parameters).
struct EvolutionArguments {
  EvolutionParameters parameters;
  double alpha = 0, beta = 0, tau = 0, tolerance = 0;
  int max_sweeps = 0;
};

/// Adds --seed, -D/--D, --alpha, --beta, --tau, --max-sweeps and --tolerance to `command`.
void add_evolution_options(CLI::App* command, EvolutionArguments& arguments);

/// The parameters with each optional field set when its option was given on `command`.
EvolutionParameters evolution_parameters(const EvolutionArguments& arguments,
                                         const CLI::App& command);

}  // namespace vamir::cli
