#include "vamir/cases_common.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>

namespace vamir::generators {
namespace {

void clean(std::vector<MaterialFraction>& cell) {
  double sum = 0;
  for (MaterialFraction& e : cell) {
    e.fraction = std::clamp(e.fraction, 0.0, 1.0);
    if (e.fraction < fraction_noise) e.fraction = 0;
    sum += e.fraction;
  }
  std::erase_if(cell, [](const MaterialFraction& e) { return e.fraction == 0; });
  if (sum > 0 && sum != 1)
    for (MaterialFraction& e : cell) e.fraction /= sum;
}

}  // namespace

std::vector<double> unit_nodes(int cells) {
  std::vector<double> nodes(cells + 1);
  for (int i = 0; i <= cells; ++i) nodes[i] = double(i) / cells;
  return nodes;
}

Grid unit_grid(int dimension, int cells, const std::string& source) {
  const std::vector<double> nodes = unit_nodes(cells);
  return make_grid(dimension, {nodes, nodes, dimension == 3 ? nodes : std::vector<double>{0, 1}},
                   source);
}

Fractions collect_fractions(const Grid& grid, CellFractions cell_fractions) {
  const CellCoord n = grid.cells();
  std::vector<std::vector<MaterialFraction>> cells(grid.cell_count());
  const auto rows = tbb::blocked_range<CellIndex>(0, CellIndex(n[1]) * n[2]);
  tbb::parallel_for(rows, [&](const tbb::blocked_range<CellIndex>& range) {
    for (CellIndex row = range.begin(); row != range.end(); ++row) {
      const int j = int(row % n[1]), k = int(row / n[1]);
      for (int i = 0; i < n[0]; ++i) {
        std::vector<MaterialFraction>& cell = cells[grid.index({i, j, k})];
        cell_fractions({i, j, k}, cell);
        clean(cell);
      }
    }
  });
  return Fractions::from_cells(std::move(cells));
}

}  // namespace vamir::generators
