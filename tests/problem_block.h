#pragma once
// A block of a 3D problem's cells as a problem of its own: a small test case cut from a large one.
#include <array>
#include <utility>
#include <vector>

#include "vamir/problem.h"

namespace vamir::testing {

/// The cells from `lo` (inclusive) to `hi` (exclusive) along each axis of a 3D `problem`, with
/// their coordinates and fractions.
inline Problem problem_block(const Problem& problem, CellCoord lo, CellCoord hi) {
  const Grid& g = problem.grid;
  std::array<std::vector<double>, 3> nodes;
  for (int a = 0; a < 3; ++a)
    nodes[a].assign(g.nodes[a].begin() + lo[a], g.nodes[a].begin() + hi[a] + 1);
  Problem out;
  out.grid = make_grid(3, nodes, "the block");
  out.materials = problem.materials;
  std::vector<std::vector<MaterialFraction>> cells(out.grid.cell_count());
  for (CellIndex c = 0; c < out.grid.cell_count(); ++c) {
    const CellCoord k = out.grid.coord(c);
    const auto fractions =
        problem.fractions.cell(g.index({k[0] + lo[0], k[1] + lo[1], k[2] + lo[2]}));
    cells[c].assign(fractions.begin(), fractions.end());
  }
  out.fractions = Fractions::from_cells(std::move(cells));
  return out;
}

}  // namespace vamir::testing
