#include "vamir/api/reconstruct.h"

#include <memory>

#include "vamir/api/memory_estimate.h"
#include "vamir/api/registry.h"
#include "vamir/stopwatch.h"
#include "vamir/topology/seed_mesh.h"

namespace vamir::inline api {
namespace {

std::unique_ptr<Strategy> make_strategy(const ReconstructOptions& options) {
  if (options.registry) return options.registry->create(options.strategy, options.evolution);
  return default_registry().create(options.strategy, options.evolution);
}

ParameterList echoed_parameters(int subdivisions, const Strategy& strategy) {
  ParameterList parameters{{"D", subdivisions}};
  for (const auto& parameter : strategy.parameters()) parameters.push_back(parameter);
  return parameters;
}

}  // namespace

ParameterList check_options(const ReconstructOptions& options) {
  check_noise_floor(options.seed.noise_floor);
  return echoed_parameters(options.seed.subdivisions, *make_strategy(options));
}

ReconstructResult reconstruct(const Problem& problem, const ReconstructOptions& options) {
  const std::unique_ptr<Strategy> strategy = make_strategy(options);
  check_reconstruct_memory(problem, options);
  throw_if_cancelled(options.cancel);
  ReconstructResult result;
  result.strategy = strategy->name();
  Stopwatch clock;

  // One cleaned problem for the Seed, the strategy and the second score.
  const CleanedProblem cleaned = remove_haze(problem, options.seed.noise_floor);
  result.noise_floor = cleaned.report;
  SeedOptions seed_options = options.seed;
  seed_options.noise_floor = 0;  // already applied
  const Seed labels = seed(cleaned.problem, seed_options);
  result.subdivisions = labels.subdivisions;
  result.seed_statistics = labels.statistics;
  result.parameters = echoed_parameters(labels.subdivisions, *strategy);
  result.seconds.seed = clock.lap();
  throw_if_cancelled(options.cancel);

  StrategyResult evolved =
      strategy->evolve(cleaned.problem, labels, RunControl(options.progress, options.cancel));
  result.seconds.evolve = clock.lap();
  result.seconds.strategy = std::move(evolved.stage_seconds);
  result.iterations = evolved.iterations;
  result.trace = std::move(evolved.trace);
  result.reconstruction = std::move(evolved.reconstruction);
  result.reconstruction.materials = problem.materials;
  throw_if_cancelled(options.cancel);

  // The metric takes seconds on a 64^3 grid: the flag is read between its parts too.
  const RegionVolumes volumes = region_volumes(problem.grid, result.reconstruction);
  throw_if_cancelled(options.cancel);
  result.score = score(problem, result.reconstruction, volumes);
  throw_if_cancelled(options.cancel);
  result.cleaned_score = score(cleaned.problem, result.reconstruction, volumes);
  throw_if_cancelled(options.cancel);
  result.mean_normal_angle = mean_normal_angle(result.reconstruction);
  result.seed_mean_normal_angle = mean_normal_angle(seed_mesh(labels));
  result.seconds.score = clock.lap();
  return result;
}

}  // namespace vamir::api
