#pragma once
// The crack of a discontinuous reconstruction across cell faces, a column of every comparison
// beside the metric's score (PLIC's interfaces break where cells meet; watertight ones do not).
#include "vamir/grid.h"
#include "vamir/reconstruction.h"

namespace vamir::inline metric {

/// PLIC's crack: the measure (length in 2D, area in 3D, world units) of the cell faces inside the
/// domain on which the two neighbouring cells' reconstructions disagree. Only one-sided faces
/// (exactly one of front and back outside_material) lying exactly in an interior grid plane
/// count: each covers its side of that plane with its material; the result sums, over the grid
/// faces, the measure where both sides are covered with different materials. It is 0 for any
/// reconstruction without such faces (every watertight one: explicit, isosurface, the seed mesh),
/// and for PLIC on a planar interface whose normal Youngs' stencil recovers exactly (to rounding),
/// and positive where a curved interface breaks across cell faces.
/// \pre each side of a grid face is covered by non-overlapping faces (true of PLIC).
/// \throw UsageError when the reconstruction's dimension differs from the grid's or a face names
/// a vertex that does not exist.
double interface_mismatch(const Reconstruction& reconstruction, const Grid& grid);

}  // namespace vamir::metric
