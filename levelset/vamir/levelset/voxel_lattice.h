#pragma once
// The voxel lattice of the level-set strategy and its "index space".
//
// Every cell of the problem's rectilinear grid is R voxels wide along each axis, whatever its
// size in world units: index space is the grid with every cell stretched to an R x R x R cube.
// Lattice coordinates u run from 0 to n_a R along axis a; voxel (i, j, k) spans
// [i, i+1] x [j, j+1] x [k, k+1] and is OpenVDB's voxel (i, j, k), its centre at u = i + 1/2.
// Within a cell the map from index space to world space is affine per axis, so a cell's volume
// fractions are the same in both spaces: the evolution measures and corrects fractions in index
// space, and only the output mesh is mapped back, node coordinate by node coordinate. On a
// uniform grid the map is one affine map and the metric's world volumes equal the index-space
// ones; on a non-uniform grid a mesh face that spans two cells of different widths is straight in
// world space while its index-space image is not, which the index-space volumes ignore (a second
// order difference, small next to a cell's fraction error).
//
// 2D grids are one voxel thick in z (a slab): lattice z runs over [0, 1] and the mesh is read off
// the z = 0 plane.
#include <array>

#include "vamir/grid.h"
#include "vamir/vec.h"

namespace vamir::levelset {

using VoxelCoord = std::array<int, 3>;

struct VoxelLattice {
  Grid grid;               ///< the problem's grid, world units
  int resolution = 1;      ///< R: voxels per cell along each axis
  VoxelCoord voxels{};     ///< voxel counts per axis (z: 1 in 2D)
  /// The cells in index space (cell i spans [i R, (i+1) R]; 2D: z spans [0, 1]), for clipping.
  Grid index_grid;

  int dimension() const { return grid.dimension; }
  bool contains(const VoxelCoord& v) const {
    return v[0] >= 0 && v[1] >= 0 && v[2] >= 0 && v[0] < voxels[0] && v[1] < voxels[1] &&
           v[2] < voxels[2];
  }
  CellCoord cell_of(const VoxelCoord& v) const {
    return {v[0] / resolution, v[1] / resolution, grid.dimension == 3 ? v[2] / resolution : 0};
  }
  CellIndex cell_index(const VoxelCoord& v) const { return grid.index(cell_of(v)); }
  /// Index-space volume of a cell: R^3, or R^2 in 2D.
  double cell_volume() const;
  /// The world point of lattice coordinates u (2D: z = 0). Exact at cell nodes.
  Vec3 world(const Vec3& u) const;
};

/// The lattice of `grid` at R = `resolution` voxels per cell axis.
/// \throw UsageError when resolution < 1 or a voxel count would exceed OpenVDB's int coordinates.
VoxelLattice voxel_lattice(const Grid& grid, int resolution);

/// The voxel coordinate along one axis that mirrors k into [0, n) (reflection across the domain
/// faces, repeated for ghost layers thicker than the domain): the Neumann boundary condition.
constexpr int mirror_index(int k, int n) {
  const int period = 2 * n;
  int r = k % period;
  if (r < 0) r += period;
  return r < n ? r : period - 1 - r;
}

}  // namespace vamir::levelset
