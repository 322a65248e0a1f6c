#include "vamir/mesh/explicit_strategy.h"

#include <chrono>

#include "vamir/error.h"
#include "vamir/mesh/flat_patch_coarsening.h"
#include "vamir/topology/seed_mesh.h"

namespace vamir::mesh {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

ActiveInterfaceOptions explicit_options(const EvolutionParameters& parameters) {
  ActiveInterfaceOptions o;
  const double ratio = o.beta / o.alpha;
  if (parameters.alpha) o.alpha = *parameters.alpha;
  if (parameters.beta) o.beta = *parameters.beta;
  if (parameters.alpha && !parameters.beta) o.beta = ratio * o.alpha;
  if (parameters.beta && !parameters.alpha) o.alpha = o.beta / ratio;
  if (parameters.tau) o.tau = *parameters.tau;
  if (parameters.tolerance) o.tolerance = o.tolerance_2d = *parameters.tolerance;
  if (parameters.max_sweeps) o.max_sweeps = *parameters.max_sweeps;
  o.random_seed = parameters.random_seed;
  if (!(o.alpha >= 0) || !(o.beta >= 0)) throw UsageError("alpha and beta must be >= 0.");
  if (!(o.tau > 0)) throw UsageError("tau must be > 0.");
  if (!(o.tolerance >= 0)) throw UsageError("The tolerance must be >= 0.");
  if (o.max_sweeps < 0) throw UsageError("max-sweeps must be >= 0.");
  return o;
}

ExplicitStrategy::ExplicitStrategy(const EvolutionParameters& parameters)
    : options_(explicit_options(parameters)) {}

StrategyResult ExplicitStrategy::evolve(const Problem& problem, const Seed& seed,
                                        const RunControl& control) const {
  StrategyResult result;
  auto start = std::chrono::steady_clock::now();
  Reconstruction initial = seed_mesh(seed);
  control.check();
  result.stage_seconds.emplace_back("seed_mesh", seconds_since(start));
  start = std::chrono::steady_clock::now();
  ActiveInterfaceResult evolved =
      evolve_active_interface(problem, std::move(initial), options_, control);
  result.stage_seconds.emplace_back("evolve", seconds_since(start));
  start = std::chrono::steady_clock::now();
  coarsen_walls(evolved.mesh, problem.grid);
  result.stage_seconds.emplace_back("walls", seconds_since(start));
  result.reconstruction = std::move(evolved.mesh);
  result.iterations = evolved.sweeps;
  result.trace = std::move(evolved.trace);
  return result;
}

ParameterList ExplicitStrategy::parameters() const {
  const ActiveInterfaceOptions& o = options_;
  return {{"alpha", o.alpha},
          {"beta", o.beta},
          {"tau", o.tau},
          {"tolerance", o.tolerance},
          {"tolerance_2d", o.tolerance_2d},
          {"max_sweeps", o.max_sweeps},
          {"random_seed", double(o.random_seed)},
          {"stall_sweeps", o.stall_sweeps},
          {"stall_improvement", o.stall_improvement},
          {"anneal_factor", o.anneal_factor},
          {"alpha_anneal_factor", o.alpha_anneal_factor},
          {"max_anneals", o.max_anneals},
          {"subdivision_interval", o.subdivision_interval},
          {"coarsening", o.coarsening},
          {"coarsen_after", o.coarsen_after},
          {"smoothing_sweeps", o.smoothing_sweeps},
          {"min_face_size", o.min_face_size},
          {"min_quality", o.min_quality},
          {"keep_material_above", o.keep_material_above},
          {"keep_material_above_2d", o.keep_material_above_2d},
          {"regrow_share_2d", o.regrow_share_2d},
          {"regrow_share_3d", o.regrow_share_3d},
          {"regrow_reach_3d", o.regrow_reach_3d},
          {"merge_seed_walls", o.merge_seed_walls ? 1.0 : 0.0}};
}

void register_explicit_strategy(StrategyRegistry& registry) {
  registry.add("explicit", [](const EvolutionParameters& parameters) {
    return std::make_unique<ExplicitStrategy>(parameters);
  });
}

}  // namespace vamir::mesh
