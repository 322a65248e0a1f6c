#include "vamir/baselines/discrete.h"

#include <chrono>
#include <string>

#include "vamir/error.h"
#include "vamir/limits.h"
#include "vamir/topology/discrete_boundary.h"
#include "vamir/topology/seed_mesh.h"
#include "vamir/topology/subcell_placement.h"

namespace vamir::inline baselines {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void check(const DiscreteOptions& options) {
  if (options.subdivisions < 1 || options.subdivisions > max_subdivisions)
    throw UsageError("The discrete method's D is " + std::to_string(options.subdivisions) +
                     "; it must be 1 to " + std::to_string(max_subdivisions) + ".");
  if (options.max_sweeps < 0)
    throw UsageError("The discrete method's sweep cap is " + std::to_string(options.max_sweeps) +
                     "; it must be 0 or more.");
}

}  // namespace

Seed discrete_seed(const Problem& problem, const DiscreteOptions& options) {
  check(options);
  Seed s;
  s.grid = problem.grid;
  s.subdivisions = options.subdivisions;
  const CellIndex n = problem.grid.cell_count();
  s.cell_material.assign(n, -1);
  s.stage.assign(n, SeedStage::pure);
  s.subcell_offset.assign(n, -1);
  const int per_cell = s.subcells_per_cell();
  CellIndex mixed = 0;
  for (CellIndex c = 0; c < n; ++c) {
    const auto cell = problem.fractions.cell(c);
    if (!is_mixed(cell)) {
      s.cell_material[c] = dominant_material(cell);
      continue;
    }
    s.stage[c] = SeedStage::discrete;
    s.subcell_offset[c] = std::int64_t(mixed++) * per_cell;
  }
  s.subcell_labels.assign(std::size_t(mixed) * per_cell, -1);
  // Anderson et al. 2008: proportional labels, then the quenched Potts model.
  place_discrete_subcells(problem, s);
  const DiscreteBoundaryResult quenched =
      quench(s, {.random_seed = options.random_seed, .max_sweeps = options.max_sweeps});
  SeedStatistics& st = s.statistics;
  st.mixed_cells = mixed;
  st.discrete_cells = mixed;
  st.potts_sweeps = quenched.sweeps;
  st.potts_energy = quenched.energy;
  return s;
}

Reconstruction discrete_reconstruction(const Problem& problem, const DiscreteOptions& options) {
  Reconstruction r = seed_mesh(discrete_seed(problem, options));
  r.materials = problem.materials;
  return r;
}

DiscreteStrategy::DiscreteStrategy(const EvolutionParameters& parameters) {
  options_.random_seed = parameters.random_seed;
  if (parameters.max_sweeps) options_.max_sweeps = *parameters.max_sweeps;
  check(options_);
}

StrategyResult DiscreteStrategy::evolve(const Problem& problem, const Seed& seed,
                                        const RunControl&) const {
  DiscreteOptions options = options_;
  options.subdivisions = seed.subdivisions;
  StrategyResult result;
  auto start = std::chrono::steady_clock::now();
  const Seed labels = discrete_seed(problem, options);
  result.stage_seconds.emplace_back("discrete_seed", seconds_since(start));
  start = std::chrono::steady_clock::now();
  result.reconstruction = seed_mesh(labels);
  result.reconstruction.materials = problem.materials;
  result.stage_seconds.emplace_back("seed_mesh", seconds_since(start));
  result.iterations = labels.statistics.potts_sweeps;
  return result;
}

ParameterList DiscreteStrategy::parameters() const {
  return {{"random_seed", double(options_.random_seed)},
          {"max_sweeps", options_.max_sweeps}};
}

void register_discrete_strategy(StrategyRegistry& registry) {
  registry.add("discrete", [](const EvolutionParameters& parameters) {
    return std::make_unique<DiscreteStrategy>(parameters);
  });
}

}  // namespace vamir::baselines
