#pragma once
// Cell fields carried onto a reconstruction, so that interfaces can be textured with simulation
// data (temperature, pressure, ...): the fields become point arrays of the output mesh
// (MeshWriteOptions::point_arrays), and per-cell figures become face arrays.
#include <string>
#include <vector>

#include "vamir/problem.h"
#include "vamir/reconstruction.h"
#include "vamir/meshio/reconstruction_io.h"

namespace vamir::inline meshio {

/// The named cell fields of `problem` at every point of `reconstruction`, one DataArray per name
/// (named after the field, in the order asked). A field's values sit at the cell centres; a point
/// gets the trilinear (2D: bilinear) interpolation of the 8 (4) surrounding centres, and beyond the
/// outermost centres (within half a cell of the domain boundary, or outside the domain) the
/// coordinate is clamped to them, so values never extrapolate. Rectilinear grids interpolate
/// between their actual centres. A point with a non-finite coordinate gets NaN. Deterministic for
/// any thread count.
/// \throw UsageError naming the known fields when a name is not a field of `problem` (or the
/// problem has none), when the reconstruction's dimension differs from the grid's, or when a
/// field does not hold one value per cell.
std::vector<DataArray> interpolate_fields(const Problem& problem,
                                          const Reconstruction& reconstruction,
                                          const std::vector<std::string>& names);

/// Per face, the value of `cell_values` (one per cell of `grid`, e.g. Score::cell_error) at the
/// cell holding the face's centroid (clamped into the grid), for per-face pseudocolor.
/// \throw UsageError when cell_values does not hold one value per cell, the dimensions differ, or
/// a face names a point that does not exist.
std::vector<double> face_cell_values(const Grid& grid, const Reconstruction& reconstruction,
                                     const std::vector<double>& cell_values);

}  // namespace vamir::meshio
