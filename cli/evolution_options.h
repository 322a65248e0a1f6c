#pragma once
// The evolution options `reconstruct` and `compare` share: --seed, -D, --noise-floor, and the
// weights, threshold, cap and tolerance that default to each strategy's own values when not given.
#include <CLI/CLI.hpp>

#include "vamir/api/reconstruct.h"

namespace vamir::cli {

/// What the options bind to: CLI11 binds plain values; evolution_options turns the ones given
/// into the facade's options.
struct EvolutionArguments {
  SeedOptions seed;  ///< -D and --noise-floor bind here, the one place D is set
  std::uint64_t random_seed = 1;
  double alpha = 0, beta = 0, tau = 0, tolerance = 0;
  int max_sweeps = 0;
};

/// Adds --seed, -D/--D, --noise-floor, --alpha, --beta, --tau, --max-sweeps and --tolerance to
/// `command`.
void add_evolution_options(CLI::App* command, EvolutionArguments& arguments);

/// The Seed's options and the strategy's parameters, each optional parameter set when its option
/// was given on `command`; --seed seeds both the Seed's and the strategy's random choices.
ReconstructOptions evolution_options(const EvolutionArguments& arguments,
                                     const CLI::App& command);

}  // namespace vamir::cli
