#include "vamir/levelset/levelset_options.h"

#include <cmath>

#include "vamir/error.h"

namespace vamir::levelset {

void check_options(const LevelSetOptions& o) {
  const auto require = [](bool ok, const std::string& what) {
    if (!ok) throw UsageError("Level-set strategy: " + what + ".");
  };
  require(std::isfinite(o.alpha) && o.alpha >= 0, "alpha must be a finite number >= 0");
  require(std::isfinite(o.beta) && o.beta >= 0, "beta must be a finite number >= 0");
  require(std::isfinite(o.tolerance) && o.tolerance >= 0, "the tolerance must be >= 0");
  require(o.max_steps >= 0, "max-sweeps (the step cap) must be >= 0");
  require(o.resolution >= 0 && o.resolution <= 64, "the resolution R must be 0 (the Seed's D) to 64");
  require(o.half_width >= 2 && o.half_width <= 16, "the narrow-band half-width must be 2 to 16 voxels");
  require(o.max_step > 0 && o.max_step < 1, "max_step must be in (0, 1) voxels");
  require(o.normalize_iterations >= 1, "normalize_iterations must be >= 1");
  require(o.stall_steps >= 1, "stall_steps must be >= 1");
  require(o.stall_improvement >= 0 && o.stall_improvement < 1, "stall_improvement must be in [0, 1)");
  require(o.anneal_factor > 0 && o.anneal_factor < 1, "anneal_factor must be in (0, 1)");
  require(o.max_anneals >= 0, "max_anneals must be >= 0");
}

LevelSetOptions levelset_options(const EvolutionParameters& parameters,
                                 const LevelSetOptions& defaults) {
  LevelSetOptions o = defaults;
  const double ratio = defaults.alpha > 0 ? defaults.beta / defaults.alpha : 0;
  if (parameters.alpha) o.alpha = *parameters.alpha;
  if (parameters.beta) o.beta = *parameters.beta;
  if (parameters.alpha && !parameters.beta) o.beta = ratio * o.alpha;
  if (parameters.beta && !parameters.alpha && ratio > 0) o.alpha = o.beta / ratio;
  if (parameters.tolerance) o.tolerance = *parameters.tolerance;
  if (parameters.max_sweeps) o.max_steps = *parameters.max_sweeps;
  o.random_seed = parameters.random_seed;
  check_options(o);
  return o;
}

}  // namespace vamir::levelset
