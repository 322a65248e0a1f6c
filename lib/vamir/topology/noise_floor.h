#pragma once
// The noise floor: solver haze set aside before the topology pipeline.
//
// Volume-of-fluid solvers leave faint fractions far from any interface: OpenFOAM's MULES scheme
// writes 1e-6 .. 1e-3 of water in 19-25% of the cells of the corpus's damBreak runs
// (data/corpus). The Seed gives every material above mixed_threshold at least one subcell
// (discrete_boundary.h: subcell_counts), so each such cell would grow a speck region of its own.
// Below the noise floor a fraction counts as solver noise: it is set aside and the cell's other
// fractions are rescaled to sum 1, so the material gets no subcells there.
#include <vector>

#include "vamir/problem.h"

namespace vamir::inline topology {

/// What the noise floor set aside.
struct NoiseFloorReport {
  double noise_floor = 0;         ///< the floor applied, fraction units
  CellIndex cleaned_cells = 0;    ///< cells where some fraction was set aside
  CellIndex mixed_made_pure = 0;  ///< of those, cells mixed as given (is_mixed) and pure after
  double largest_set_aside = 0;   ///< largest single fraction set aside
  std::vector<double> set_aside;  ///< per material: the volume set aside, world units (2D: area)
};

struct CleanedProblem {
  /// The problem without its haze: every fraction below the floor removed (except each cell's
  /// dominant material, which always stays) and each cell rescaled to sum 1; grid, names and
  /// fields as given.
  Problem problem;
  NoiseFloorReport report;
};

/// Sets aside every fraction of `problem` below `noise_floor` (strictly). With a floor of 0 the
/// result is an exact copy. Applying it to its own result changes nothing more: the fractions
/// that stay only grow.
/// \pre `problem` has passed validate() (fractions in [0, 1] summing to 1).
/// \throw UsageError when noise_floor is not in [0, 0.5).
CleanedProblem remove_haze(const Problem& problem, double noise_floor);

/// \throw UsageError naming the floor and the rule when it is not in [0, 0.5).
void check_noise_floor(double noise_floor);

}  // namespace vamir::inline topology
