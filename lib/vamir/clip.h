#pragma once
// Exact clipping of simplices against the cells of a rectilinear grid (DESIGN: "Exact geometry").
// One module serves the metric, the active interface's swept volumes and the baselines.
#include <array>

#include "vamir/function_ref.h"
#include "vamir/grid.h"
#include "vamir/vec.h"

namespace vamir {

/// Receives (cell, signed volume of the simplex's part inside that cell), world units.
using CellVolumeVisitor = FunctionRef<void(CellIndex, double)>;

/// 3D: visits every cell the tetrahedron overlaps with the signed volume of its part there; the
/// sign is that of det(b - a, c - a, d - a) / 6, and the visited volumes sum to the tetrahedron's
/// signed volume (to floating-point accuracy). Parts outside the grid are dropped. Robust when
/// faces or vertices lie exactly on cell planes (no part is counted twice or lost).
void clip_tetrahedron(const Grid& grid, const std::array<Vec3, 4>& tet, CellVolumeVisitor visit);

/// 2D: the same for a triangle in the xy-plane (z ignored); signed area, positive when
/// counter-clockwise.
void clip_triangle(const Grid& grid, const std::array<Vec3, 3>& tri, CellVolumeVisitor visit);

}  // namespace vamir
