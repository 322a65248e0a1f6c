#pragma once
// Internal to the metric: the checks on a reconstruction that every public entry runs first.
#include "vamir/grid.h"
#include "vamir/reconstruction.h"

namespace vamir::inline metric::detail {

/// Checks that `r` can be measured on `grid`.
/// \throw UsageError when the reconstruction's dimension differs from the grid's, the grid exceeds
/// the size limits of limits.h, a face names a vertex that does not exist, or a face names a
/// material below -1 or at or above `material_limit`.
void check_reconstruction(const Grid& grid, const Reconstruction& r, int material_limit);

}  // namespace vamir::metric::detail
