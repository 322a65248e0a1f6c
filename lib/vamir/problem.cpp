#include "vamir/problem.h"

#include <algorithm>

namespace vamir {

ProblemSummary summarize(const Problem& problem) {
  ProblemSummary s;
  s.material_volumes.assign(problem.materials.size(), 0.0);
  const CellIndex n = problem.grid.cell_count();
  for (CellIndex c = 0; c < n; ++c) {
    const auto cell = problem.fractions.cell(c);
    const double volume = problem.grid.cell_volume(c);
    for (const auto& e : cell) s.material_volumes[e.material] += e.fraction * volume;
    const int count = material_count(cell);
    (count > 1 ? s.mixed_cells : s.pure_cells) += 1;
    s.max_materials_per_cell = std::max(s.max_materials_per_cell, count);
  }
  return s;
}

}  // namespace vamir
