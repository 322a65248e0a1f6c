#pragma once
// The whole pipeline behind one call (docs/ARCHITECTURE.md, "Data flow"): the Seed of a problem,
// a strategy's evolution from it, and the metric's score of the mesh that comes out.
#include <string>
#include <utility>
#include <vector>

#include "vamir/budget.h"
#include "vamir/metric/score.h"
#include "vamir/problem.h"
#include "vamir/reconstruction.h"
#include "vamir/strategy/strategy.h"
#include "vamir/topology/noise_floor.h"
#include "vamir/topology/seed.h"

namespace vamir::inline api {

struct ReconstructOptions {
  std::string strategy = "explicit";  ///< a name of the registry
  /// The Seed: D (subdivisions, the one place it is set), the Potts model's random seed, the
  /// noise floor (the haze below it is set aside for the Seed and the strategy alike).
  SeedOptions seed;
  /// The strategy's parameters; unset fields take the strategy's own defaults.
  EvolutionParameters evolution;
  /// The strategies to choose from; null: default_registry().
  const StrategyRegistry* registry = nullptr;
  /// Called after every sweep (iteration) with the strategy's own error estimate; may be empty.
  Observer progress;
  /// When given and set (from any thread, or a signal handler), the run stops between stages or
  /// at the end of the current sweep by throwing Cancelled.
  const CancelFlag* cancel = nullptr;
  /// The memory limit: a problem whose estimated peak (memory_estimate.h) exceeds it is refused
  /// before the Seed. Default: default_memory_limit() (budget.h).
  MemoryLimit memory{};
};

/// Wall times, seconds.
struct StageSeconds {
  double seed = 0;    ///< the topology pipeline
  double evolve = 0;  ///< Strategy::evolve
  double score = 0;   ///< the metric and the mean normal angles
  std::vector<std::pair<std::string, double>> strategy;  ///< the strategy's own stages
};

struct ReconstructResult {
  std::string strategy;
  Reconstruction reconstruction;  ///< its materials named as the problem's
  /// score(problem, reconstruction), against the fractions as given: every figure a report
  /// prints comes from here or from cleaned_score.
  Score score;
  /// score(cleaned problem, reconstruction), against the fractions without the haze the noise
  /// floor set aside (what the Seed and the strategy worked from); equal to `score` when the
  /// floor set nothing aside.
  Score cleaned_score;
  NoiseFloorReport noise_floor;       ///< what the noise floor set aside
  double mean_normal_angle = 0;       ///< of the output, radians (metric/score.h)
  double seed_mean_normal_angle = 0;  ///< of the blocky seed mesh, radians
  int subdivisions = 0;               ///< D of the Seed
  SeedStatistics seed_statistics;
  int iterations = 0;                 ///< sweeps (steps) the strategy ran
  std::vector<TracePoint> trace;      ///< the strategy's own estimates, for curves only
  ParameterList parameters;           ///< D, then the strategy's effective parameters
  StageSeconds seconds;
};

/// Fails fast on options that reconstruct would refuse: an unknown strategy name (the message
/// lists the known ones), parameter values the strategy rejects, or a noise floor outside
/// [0, 0.5). Returns the parameters the run will echo (ReconstructResult::parameters), for
/// progress displays.
/// \throw UsageError
ParameterList check_options(const ReconstructOptions& options);

/// Sets aside the haze below options.seed.noise_floor (remove_haze), seeds the cleaned problem,
/// evolves the Seed with the named strategy toward the cleaned fractions and scores the result
/// against both the given and the cleaned fractions.
/// Deterministic for given options whatever the thread count.
/// \throw UsageError as check_options; InputError as check_reconstruct_memory (memory_estimate.h)
/// when the estimated peak exceeds options.memory; Cancelled when options.cancel is set; whatever
/// the strategy throws.
ReconstructResult reconstruct(const Problem& problem, const ReconstructOptions& options = {});

}  // namespace vamir::api
