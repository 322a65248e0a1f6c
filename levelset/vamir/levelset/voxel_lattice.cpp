#include "vamir/levelset/voxel_lattice.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "vamir/error.h"

namespace vamir::levelset {
namespace {

// The world coordinate of lattice coordinate u along one axis: cell i = floor(u / R) is mapped
// affinely onto [x_i, x_{i+1}].
double world_coordinate(const std::vector<double>& nodes, int resolution, double u) {
  const int cells = int(nodes.size()) - 1;
  const int i = std::clamp(int(std::floor(u / resolution)), 0, cells - 1);
  const double s = (u - double(i) * resolution) / resolution;
  if (s == 0) return nodes[i];
  if (s == 1) return nodes[i + 1];
  return nodes[i] + s * (nodes[i + 1] - nodes[i]);
}

}  // namespace

double VoxelLattice::cell_volume() const {
  const double r = resolution;
  return grid.dimension == 3 ? r * r * r : r * r;
}

Vec3 VoxelLattice::world(const Vec3& u) const {
  Vec3 x{world_coordinate(grid.nodes[0], resolution, u.x),
         world_coordinate(grid.nodes[1], resolution, u.y), 0};
  if (grid.dimension == 3) x.z = world_coordinate(grid.nodes[2], resolution, u.z);
  return x;
}

VoxelLattice voxel_lattice(const Grid& grid, int resolution) {
  if (resolution < 1)
    throw UsageError("The level-set resolution R (voxels per cell axis) must be >= 1, not " +
                     std::to_string(resolution) + ".");
  VoxelLattice lattice;
  lattice.grid = grid;
  lattice.resolution = resolution;
  const CellCoord cells = grid.cells();
  // Ghost layers and narrow bands reach a few voxels past the domain: keep clear of int limits.
  constexpr long long largest = std::numeric_limits<int>::max() / 4;
  for (int a = 0; a < 3; ++a) {
    const long long n = (a < grid.dimension) ? (long long)(cells[a]) * resolution : 1;
    if (n > largest)
      throw UsageError("The level-set lattice would have " + std::to_string(n) +
                       " voxels along an axis; lower the resolution R.");
    lattice.voxels[a] = int(n);
  }
  const double r = resolution;
  lattice.index_grid = make_uniform_grid(grid.dimension, cells, {0, 0, 0}, {r, r, r});
  return lattice;
}

}  // namespace vamir::levelset
