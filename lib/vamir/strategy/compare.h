#pragma once
// The comparison of strategies on equal terms (paper section 6, Table 2): every strategy runs
// from the same problem and the same Seed, and every figure comes from one scoring function,
// vamir::score, applied to each output mesh, with mean_normal_angle and interface_mismatch
// beside it.
#include <functional>
#include <string>
#include <vector>

#include "vamir/metric/score.h"
#include "vamir/problem.h"
#include "vamir/reconstruction.h"
#include "vamir/strategy/strategy.h"
#include "vamir/topology/noise_floor.h"
#include "vamir/topology/seed.h"

namespace vamir::inline strategy {

/// Whether the rows keep their reconstructions (for pictures; they can be large).
enum class KeepMeshes { no, yes };

struct ComparisonOptions {
  /// Strategy names in the order to run; empty: every registered one, in registration order.
  std::vector<std::string> strategies;
  /// The one Seed every strategy receives: D, the Potts model's random seed, the noise floor
  /// (every strategy works from the fractions without the haze it sets aside).
  SeedOptions seed;
  /// Given to every strategy's factory.
  EvolutionParameters parameters;
  KeepMeshes keep_meshes = KeepMeshes::no;
  /// Called with a strategy's name before it runs (progress display); may be empty.
  std::function<void(const std::string&)> starting;
  /// When given and set, the comparison stops between strategies or at the end of a sweep by
  /// throwing Cancelled.
  const CancelFlag* cancel = nullptr;
};

struct ComparisonRow {
  std::string strategy;
  Score score;                    ///< vamir::score of the output mesh, fractions as given
  Score cleaned_score;            ///< vamir::score against the fractions without the haze
  double mean_normal_angle = 0;   ///< vamir::mean_normal_angle, radians
  double interface_mismatch = 0;  ///< baseline_plic.h: the crack across cell faces, world units
  double seconds = 0;             ///< wall time of Strategy::evolve
  int iterations = 0;
  ParameterList parameters;       ///< D of the Seed, then the strategy's effective parameters
  Reconstruction reconstruction;  ///< only with KeepMeshes::yes
};

struct Comparison {
  int subdivisions = 0;            ///< D of the one Seed every strategy received
  SeedStatistics seed_statistics;  ///< of that Seed
  double seed_seconds = 0;         ///< wall time of the topology pipeline
  NoiseFloorReport noise_floor;    ///< what the noise floor set aside
  std::vector<ComparisonRow> rows;
};

/// Sets aside the haze below options.seed.noise_floor (remove_haze), computes one Seed of the
/// cleaned problem, then runs each strategy on (cleaned problem, Seed) and scores its output: the
/// row's score is exactly score(problem, output) and its cleaned_score score(cleaned problem,
/// output), so every figure of every method comes from the same function.
/// \throw UsageError on an unknown or repeated strategy name (before anything runs), and
/// whatever a factory or strategy throws.
Comparison compare_strategies(const Problem& problem, const StrategyRegistry& registry,
                              const ComparisonOptions& options = {});

}  // namespace vamir::strategy
