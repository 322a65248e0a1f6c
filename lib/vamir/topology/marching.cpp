#include "vamir/topology/marching.h"

#include <array>
#include <cassert>

#include "vamir/limits.h"

namespace vamir::inline topology {
namespace {

/// The labels of the cell's vertices in case-table order (vertex v at (v & 1, v >> 1 & 1, v >> 2)).
int corner_labels(const Grid& grid, const VertexLabels& labels, CellIndex cell,
                  std::array<MaterialId, 8>& out) {
  const CellCoord c = grid.coord(cell);
  const int vertices = 1 << grid.dimension;
  for (int v = 0; v < vertices; ++v)
    out[v] = labels.at({c[0] + (v & 1), c[1] + (v >> 1 & 1), c[2] + (v >> 2 & 1)});
  return vertices;
}

/// M == M': the materials present in the cell are exactly its vertex labels.
bool materials_match(std::span<const MaterialFraction> cell, const CanonicalLabeling& labeling) {
  int matched = 0;
  for (const MaterialFraction& e : cell) {
    if (e.fraction <= mixed_threshold) continue;
    if (matched == labeling.material_count || labeling.materials[matched] != e.material)
      return false;
    ++matched;
  }
  return matched == labeling.material_count;
}

}  // namespace

MarchingCell march_cell(const Problem& problem, const VertexLabels& labels, const CaseTable& table,
                        CellIndex cell) {
  assert(table.dimension() == problem.grid.dimension);
  std::array<MaterialId, 8> corners{};
  const int vertices = corner_labels(problem.grid, labels, cell, corners);
  MarchingCell result;
  for (int v = 0; v < vertices; ++v)
    if (corners[v] < 0) return result;
  result.labeling = canonical_labeling(std::span(corners.data(), vertices));
  if (!materials_match(problem.fractions.cell(cell), result.labeling)) {
    result.verdict = MarchingVerdict::residual_material;
    return result;
  }
  const CaseTableEntry& entry = table.entry(result.labeling);
  if (entry.ambiguity != CaseAmbiguity::none) {
    result.verdict = MarchingVerdict::ambiguous;
    return result;
  }
  result.verdict = MarchingVerdict::set;
  result.entry = &entry;
  return result;
}

}  // namespace vamir::topology
