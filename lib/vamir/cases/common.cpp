#include "vamir/cases/common.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <span>

namespace vamir::inline cases::generators {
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
  std::sort(cell.begin(), cell.end(), [](const MaterialFraction& a, const MaterialFraction& b) {
    return a.material < b.material;
  });
}

// Fractions offers per-cell lists or a dense (cell, material) view; the dense view over the
// collected lists avoids a list per cell while every cell has few materials to look through.
constexpr int dense_assembly_limit = 32;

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

Fractions collect_fractions(const Grid& grid, int materials, CellFractions cell_fractions) {
  // Each row of cells (fixed j, k; contiguous cell indices) fills its own list, so no cell needs
  // an allocation of its own.
  const CellCoord n = grid.cells();
  const CellIndex row_count = CellIndex(n[1]) * n[2];
  std::vector<std::vector<MaterialFraction>> rows(row_count);
  std::vector<std::int32_t> counts(grid.cell_count());
  const auto fill_row = [&](CellIndex row, std::vector<MaterialFraction>& cell) {
    const int j = int(row % n[1]), k = int(row / n[1]);
    for (int i = 0; i < n[0]; ++i) {
      cell.clear();
      cell_fractions({i, j, k}, cell);
      clean(cell);
      counts[row * n[0] + i] = std::int32_t(cell.size());
      rows[row].insert(rows[row].end(), cell.begin(), cell.end());
    }
  };
  tbb::parallel_for(tbb::blocked_range<CellIndex>(0, row_count),
                    [&](const tbb::blocked_range<CellIndex>& range) {
                      std::vector<MaterialFraction> cell;
                      for (CellIndex row = range.begin(); row != range.end(); ++row)
                        fill_row(row, cell);
                    });
  std::vector<std::int64_t> offsets(grid.cell_count() + 1, 0);
  for (CellIndex c = 0; c < grid.cell_count(); ++c) offsets[c + 1] = offsets[c] + counts[c];
  std::vector<MaterialFraction> entries;
  entries.reserve(offsets.back());
  for (auto& row : rows) {
    entries.insert(entries.end(), row.begin(), row.end());
    std::vector<MaterialFraction>().swap(row);
  }
  const auto cell = [&](CellIndex c) {
    return std::span<const MaterialFraction>(entries.data() + offsets[c],
                                             entries.data() + offsets[c + 1]);
  };
  if (materials <= dense_assembly_limit) {
    return Fractions::from_dense(grid.cell_count(), materials, [&](CellIndex c, int m) {
      for (const MaterialFraction& e : cell(c))
        if (e.material == m) return e.fraction;
      return 0.0;
    });
  }
  std::vector<std::vector<MaterialFraction>> cells(grid.cell_count());
  for (CellIndex c = 0; c < grid.cell_count(); ++c) cells[c].assign(cell(c).begin(), cell(c).end());
  return Fractions::from_cells(std::move(cells));
}

}  // namespace vamir::cases::generators
