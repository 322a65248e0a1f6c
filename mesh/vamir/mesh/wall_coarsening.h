#pragma once
// Coarsening of the flat patches a reconstruction keeps on the domain boundary. The active
// interface holds its edges below a cell width (its parallel invariant), so a wall inside one
// material stays tiled by triangles a fraction of a cell wide: on heightfield's flat cells they
// were nearly three quarters of the output. Once the evolution is over nothing needs them.
#include <cstddef>

#include "vamir/grid.h"
#include "vamir/reconstruction.h"

namespace vamir::mesh {

/// Merges every vertex that lies inside a flat wall patch into a neighbour, until none can go:
/// a vertex on exactly one domain-boundary plane whose faces all lie in it and carry the same
/// two materials (one of them outside_material), over an edge satisfying the link condition,
/// when every face left keeps its orientation in the plane and a positive area and no edge spans
/// more than a few of the grid's smallest cell widths along an axis. Each patch then
/// covers the same polygon with fewer triangles, so every region stays closed and every cell
/// volume the same, to rounding. Vertices on domain edges, where an interface meets the wall, or
/// off the walls are kept where they are; the remaining faces and points keep their order.
/// Sequential: the result does not depend on the thread count. Returns the vertices merged.
std::size_t coarsen_walls(Reconstruction& mesh, const Grid& grid);

}  // namespace vamir::mesh
