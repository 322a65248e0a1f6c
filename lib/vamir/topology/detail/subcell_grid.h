#pragma once
// Internal to the topology pipeline: the D^dim subcells of one cell, their face neighbours, and
// the discrete cells of a Seed. Directions are numbered 2 * axis + (step > 0).
#include <array>
#include <cstdlib>
#include <vector>

#include "vamir/topology/seed.h"

namespace vamir::inline topology::detail {

struct SubcellGrid {
  int dimension = 3;
  int d = 1;           ///< subcells per cell axis
  int count = 1;       ///< d^dimension
  int directions = 6;  ///< 2 * dimension
  std::vector<std::array<int, 3>> coord;
  std::vector<int> inner;      ///< count * directions: the neighbour inside the cell, or -1
  std::vector<int> facing;     ///< count * directions: where inner is -1, the subcell across the
                               ///< cell face in the neighbouring cell
  std::vector<int> face_slot;  ///< count * directions: where inner is -1, the index of the
                               ///< subcell within that face layer (0 .. d^(dimension-1) - 1)

  SubcellGrid(int dim, int subdivisions)
      : dimension(dim), d(subdivisions), count(dim == 3 ? d * d * d : d * d), directions(2 * dim) {
    coord.resize(count);
    inner.assign(std::size_t(count) * directions, -1);
    facing.assign(std::size_t(count) * directions, -1);
    face_slot.assign(std::size_t(count) * directions, -1);
    const int stride[3] = {1, d, d * d};
    for (int s = 0; s < count; ++s) {
      coord[s] = {s % d, (s / d) % d, s / (d * d)};
      for (int axis = 0; axis < dimension; ++axis)
        for (int up = 0; up < 2; ++up) {
          const int dir = 2 * axis + up;
          const int c = coord[s][axis] + (up ? 1 : -1);
          if (c >= 0 && c < d) {
            inner[s * directions + dir] = s + (up ? 1 : -1) * stride[axis];
            continue;
          }
          facing[s * directions + dir] = s + (up ? -1 : 1) * (d - 1) * stride[axis];
          const int a = (axis + 1) % 3, b = (axis + 2) % 3;
          face_slot[s * directions + dir] =
              dimension == 3 ? coord[s][a] + d * coord[s][b] : coord[s][axis == 0 ? 1 : 0];
        }
    }
  }
  int face_size() const { return dimension == 3 ? d * d : d; }
  bool adjacent(int s, int t) const {
    int distance = 0;
    for (int axis = 0; axis < 3; ++axis) distance += std::abs(coord[s][axis] - coord[t][axis]);
    return distance == 1;
  }
};

/// The cell across the face of cell c in direction dir, or -1 outside the domain.
inline CellIndex neighbour_cell(const Grid& grid, CellIndex c, int dir) {
  CellCoord x = grid.coord(c);
  const int axis = dir / 2;
  x[axis] += dir % 2 ? 1 : -1;
  if (x[axis] < 0 || x[axis] >= grid.cells()[axis]) return -1;
  return grid.index(x);
}

/// The cells of `seed` whose stage is discrete, by ascending index.
inline std::vector<CellIndex> discrete_cells(const Seed& seed) {
  std::vector<CellIndex> cells;
  for (CellIndex c = 0; c < CellIndex(seed.stage.size()); ++c)
    if (seed.stage[c] == SeedStage::discrete) cells.push_back(c);
  return cells;
}

}  // namespace vamir::topology::detail
