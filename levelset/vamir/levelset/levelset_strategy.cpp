#include "vamir/levelset/levelset_strategy.h"

#include <chrono>

namespace vamir::levelset {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

LevelSetStrategy::LevelSetStrategy(const EvolutionParameters& parameters,
                                   const LevelSetOptions& defaults)
    : options_(levelset_options(parameters, defaults)) {}

StrategyResult LevelSetStrategy::evolve(const Problem& problem, const Seed& seed,
                                        const RunControl& control) const {
  StrategyResult result;
  auto start = std::chrono::steady_clock::now();
  LevelSetEvolution evolution(problem, seed, options_, control);
  result.stage_seconds.emplace_back("level_sets", seconds_since(start));
  start = std::chrono::steady_clock::now();
  const LevelSetRun run = run_evolution(evolution, options_, control);
  result.stage_seconds.emplace_back("evolve", seconds_since(start));
  start = std::chrono::steady_clock::now();
  control.check();
  result.reconstruction = evolution.mesh();
  control.check();
  result.stage_seconds.emplace_back("extract", seconds_since(start));
  if (!options_.save_path.empty()) {
    start = std::chrono::steady_clock::now();
    evolution.save(options_.save_path);
    result.stage_seconds.emplace_back("save", seconds_since(start));
  }
  result.iterations = run.steps;
  result.trace = run.trace;
  return result;
}

ParameterList LevelSetStrategy::parameters() const {
  const LevelSetOptions& o = options_;
  return {{"alpha", o.alpha},
          {"beta", o.beta},
          {"tolerance", o.tolerance},
          {"max_sweeps", o.max_steps},
          {"random_seed", double(o.random_seed)},
          {"R", o.resolution},  // 0: R = D, the Seed's
          {"half_width", o.half_width},
          {"max_step", o.max_step},
          {"normalize_iterations", o.normalize_iterations},
          {"stall_sweeps", o.stall_steps},
          {"stall_improvement", o.stall_improvement},
          {"anneal_factor", o.anneal_factor},
          {"max_anneals", o.max_anneals}};
}

void register_levelset_strategy(StrategyRegistry& registry, const LevelSetOptions& defaults) {
  registry.add("levelset", [defaults](const EvolutionParameters& parameters) {
    return std::unique_ptr<Strategy>(std::make_unique<LevelSetStrategy>(parameters, defaults));
  });
}

}  // namespace vamir::levelset
