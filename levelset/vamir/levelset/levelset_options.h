#pragma once
// The parameters of the level-set strategy and their defaults: the one place they are set.
#include <cstdint>
#include <string>

#include "vamir/strategy/strategy.h"

namespace vamir::levelset {

/// Options of the multi-region level-set evolution (level_set_evolution.h). The weights, limits and
/// annealing rule mirror the explicit strategy's (ActiveInterfaceOptions) so that the two are
/// compared on the same terms: per step a material's front moves outward by
///   alpha * (-K / (2 (dim - 1)))  -  beta * eps(c, m) * R        (voxel units),
/// K the sum of its principal curvatures, eps the reconstructed minus the given fraction of the
/// material in the voxel's cell. The first term is what the explicit strategy's umbrella
/// smoothing d - p does to a mesh of one-voxel edges (l^2 H / 2 with H the mean curvature); the
/// second moves a cell's interface by the distance that removes its error when beta = 1, as the
/// explicit volume force eps h_c n does (paper section 5).
struct LevelSetOptions {
  double alpha = 0.5;        ///< weight of the smoothing (curvature) term
  double beta = 0.75;        ///< weight of the volume term; the paper's guide beta = 1.5 alpha (section 7)
  double tolerance = 1e-5;   ///< stop when the measured E is at most this (fraction units)
  int max_steps = 400;       ///< cap on evolution steps (EvolutionParameters::max_sweeps)
  /// Echoed only: the evolution makes no random choice, so its result does not depend on it.
  std::uint64_t random_seed = 1;
  /// R, voxels per cell axis; 0: the Seed's D, so that a voxel is a subcell and the seed's
  /// interface (on subcell faces) is exactly the level sets' initial zero crossing.
  int resolution = 0;
  int half_width = 3;        ///< narrow-band half-width, voxels (OpenVDB's default)
  /// Largest front displacement per step, voxels: below one voxel, since the tracker grows each
  /// band by one voxel per step (CFL).
  double max_step = 0.5;
  int normalize_iterations = 1;  ///< Eikonal iterations (OpenVDB's LevelSetTracker) per step
  /// Annealing, as the explicit strategy (section 5: alpha and beta "decreased at a rate relative
  /// to the change in error"): when the best E has not fallen by stall_improvement (relative) for
  /// stall_steps steps, alpha and beta are both multiplied by anneal_factor.
  int stall_steps = 8;
  double stall_improvement = 0.02;
  double anneal_factor = 0.6;
  int max_anneals = 8;       ///< stop (converged) after this many reductions
  /// When not empty, the final level sets are written there (OpenVDB file, one FloatGrid per
  /// material named after it; see LevelSetEvolution::save).
  std::string save_path;
};

/// `defaults` with every field set in `parameters` replacing its counterpart; max_sweeps sets
/// max_steps. When only one of alpha and beta is given the other keeps the default ratio
/// beta / alpha. tau (the explicit strategy's subdivision threshold) has no meaning here and is
/// ignored; subdivisions is the Seed's D, which the Seed itself carries.
/// \throw UsageError on out-of-range values (negative or non-finite weights, a negative tolerance
/// or step cap, resolution outside 0..64, half_width < 2, max_step outside (0, 1), ...).
LevelSetOptions levelset_options(const EvolutionParameters& parameters,
                                 const LevelSetOptions& defaults = {});

/// Throws UsageError naming the first out-of-range field of `options`.
void check_options(const LevelSetOptions& options);

}  // namespace vamir::levelset
