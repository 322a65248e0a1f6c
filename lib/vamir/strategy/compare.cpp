#include "vamir/strategy/compare.h"

#include <algorithm>
#include <chrono>
#include <memory>

#include "vamir/metric/interface_mismatch.h"
#include "vamir/error.h"

namespace vamir::inline strategy {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

Comparison compare_strategies(const Problem& problem, const StrategyRegistry& registry,
                              const ComparisonOptions& options) {
  const std::vector<std::string> names =
      options.strategies.empty() ? registry.names() : options.strategies;
  // Every name is checked and every strategy built before the first one runs.
  std::vector<std::unique_ptr<Strategy>> strategies;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (std::find(names.begin(), names.begin() + std::ptrdiff_t(i), names[i]) !=
        names.begin() + std::ptrdiff_t(i))
      throw UsageError("The strategy '" + names[i] + "' is listed twice.");
    strategies.push_back(registry.create(names[i], options.parameters));
  }

  Comparison comparison;
  auto start = std::chrono::steady_clock::now();
  throw_if_cancelled(options.cancel);
  const CleanedProblem cleaned = remove_haze(problem, options.seed.noise_floor);
  comparison.noise_floor = cleaned.report;
  SeedOptions seed_options = options.seed;
  seed_options.noise_floor = 0;  // already applied
  const Seed labels = seed(cleaned.problem, seed_options);
  comparison.seed_seconds = seconds_since(start);
  comparison.subdivisions = labels.subdivisions;
  comparison.seed_statistics = labels.statistics;

  for (const std::unique_ptr<Strategy>& strategy : strategies) {
    throw_if_cancelled(options.cancel);
    if (options.starting) options.starting(strategy->name());
    ComparisonRow row;
    row.strategy = strategy->name();
    row.parameters = {{"D", labels.subdivisions}};
    for (const auto& parameter : strategy->parameters()) row.parameters.push_back(parameter);
    start = std::chrono::steady_clock::now();
    StrategyResult result =
        strategy->evolve(cleaned.problem, labels, RunControl({}, options.cancel));
    row.seconds = seconds_since(start);
    row.iterations = result.iterations;
    Reconstruction& mesh = result.reconstruction;
    if (mesh.materials.empty()) mesh.materials = problem.materials;
    const RegionVolumes volumes = region_volumes(problem.grid, mesh);
    row.score = score(problem, mesh, volumes);
    row.cleaned_score = score(cleaned.problem, mesh, volumes);
    row.mean_normal_angle = mean_normal_angle(mesh);
    row.interface_mismatch = interface_mismatch(mesh, problem.grid);
    if (options.keep_meshes == KeepMeshes::yes) row.reconstruction = std::move(mesh);
    comparison.rows.push_back(std::move(row));
  }
  return comparison;
}

}  // namespace vamir::strategy
