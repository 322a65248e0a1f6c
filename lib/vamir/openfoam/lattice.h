#pragma once
// The rectilinear grid an OpenFOAM mesh is, when it is one: blockMesh meshes of one or several
// blocks, uniform or graded, without refinement, obstacles or skewed blocks.
//
// A polyMesh is a list of polyhedra; vamir's Grid is a lattice of boxes between node coordinates.
// The mapping is exact or refused: every cell must be a hexahedron (6 faces of 4 points, 8 points)
// whose points are the corners of its bounding box and whose faces are the box's 6 sides; the
// distinct x, y and z coordinates of the boxes are the grid's nodes; every cell must span exactly
// one interval between consecutive nodes on each axis; and the cells must fill the lattice once.
// A refined cell's neighbours (9 faces), a hole where an obstacle was, a skewed block all fail.
//
// A 2D case (OpenFOAM User Guide, "2D and axi-symmetric problems") is one cell thick with the
// front and back faces in `empty` patches; it maps to a 2D grid when those faces are normal to z.
#include <array>
#include <vector>

#include "vamir/grid.h"
#include "vamir/openfoam/poly_mesh.h"

namespace vamir::inline openfoam {

struct LatticeOptions {
  /// Coordinates closer than this, as a fraction of the smallest cell's smallest extent, are one
  /// node. Ascii meshes carry writePrecision (6) significant digits, so one node read from
  /// several points can differ by 5e-7 of its magnitude: 1% of a cell covers that for meshes up to
  /// about 10^4 cells across, while distinct nodes are at least a whole cell apart. A cell's
  /// points must be its box's corners to this fraction of its own smallest extent.
  double node_tolerance = 1e-2;
};

/// Where the cells of one or several meshes (the processors of a decomposed case) sit on one grid.
struct Lattice {
  int dimension = 3;                          ///< 2 for a one-cell-thick case with empty patches
  std::array<std::vector<double>, 3> nodes;   ///< world units; in 2D nodes[2] is the z extent
  std::vector<std::vector<CellIndex>> cells;  ///< cells[m][c]: the grid index of cell c of mesh m
};

/// Maps the cells of `meshes` onto one rectilinear lattice.
/// \pre the meshes passed read_poly_mesh's checks.
/// \throw UsageError when options.node_tolerance is not in (0, 0.5).
/// \throw InputError, one line naming the mesh directory and the first cell that breaks the
/// lattice (how it breaks it) and what vamir reads, when the mapping is not exact; or when empty
/// patches are not normal to z (vamir's 2D problems lie in the x-y plane).
Lattice lattice_of(const std::vector<PolyMesh>& meshes, const LatticeOptions& options = {});

}  // namespace vamir::openfoam
