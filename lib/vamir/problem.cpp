#include "vamir/problem.h"

#include <algorithm>

namespace vamir {

ValidationReport& ValidationReport::operator+=(const ValidationReport& other) {
  clipped_cells += other.clipped_cells;
  renormalized_cells += other.renormalized_cells;
  changed_cells += other.changed_cells;
  max_outside = std::max(max_outside, other.max_outside);
  max_sum_deviation = std::max(max_sum_deviation, other.max_sum_deviation);
  max_change = std::max(max_change, other.max_change);
  return *this;
}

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
