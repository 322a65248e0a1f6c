#pragma once
// Exact clipping of simplices against the cells of a rectilinear grid (docs/ARCHITECTURE.md,
// "Exact geometry").
// One module serves the metric, the active interface's swept volumes and the baselines.
#include <array>

#include "vamir/function_ref.h"
#include "vamir/grid.h"
#include "vamir/vec.h"

namespace vamir::inline geometry {

/// Receives (cell, signed volume of the simplex's part inside that cell), world units.
using CellVolumeVisitor = FunctionRef<void(CellIndex, double)>;

/// 3D: visits every cell the tetrahedron overlaps with the signed volume of its part there; the
/// sign is that of det(b - a, c - a, d - a) / 6, and the visited volumes sum to the tetrahedron's
/// signed volume (to floating-point accuracy: a few ulps of (longest edge)^3 / 6). Parts outside
/// the grid are dropped. Robust when faces or vertices lie exactly on cell planes (no part is
/// counted twice or lost).
///
/// Each cell is visited at most once per call, in no promised order; cells whose part has
/// exactly zero volume (only touched) are not visited, and a tetrahedron of zero volume visits
/// nothing. The tetrahedron is cut along the grid planes of x, then y, then z (Powell and Abel
/// 2015: a polyhedron of three-neighbour vertices, cut by planes, measured by face traversal);
/// one that lies in a single cell costs one determinant. No heap allocation; safe to call from
/// many threads at once.
/// \pre finite coordinates.
/// \throw std::logic_error only if an internal fixed-size buffer overflows, which exact convex
/// geometry rules out (a piece has at most 16 vertices; the buffer holds 64).
void clip_tetrahedron(const Grid& grid, const std::array<Vec3, 4>& tet, CellVolumeVisitor visit);

/// 2D: the same for a triangle in the xy-plane (z ignored, and the grid's z extent too): visits
/// cell (i, j, 0) with the signed area of the triangle's part in it, positive when the triangle is
/// counter-clockwise.
void clip_triangle(const Grid& grid, const std::array<Vec3, 3>& tri, CellVolumeVisitor visit);

}  // namespace vamir::geometry
