#include "vamir/topology/vertex_labels.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cassert>

#include "vamir/limits.h"

namespace vamir::inline topology {
namespace {

/// The cells (that exist) whose closures hold a vertex, edge or face: those with coordinates in
/// [lo, hi] per axis, clipped to the grid.
struct CellList {
  std::array<CellIndex, 8> cell{};
  int size = 0;
};

CellList cells_in(const Grid& grid, CellCoord lo, CellCoord hi) {
  const CellCoord n = grid.cells();
  for (int axis = 0; axis < 3; ++axis) {
    lo[axis] = std::max(lo[axis], 0);
    hi[axis] = std::min(hi[axis], n[axis] - 1);
  }
  CellList list;
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i) list.cell[list.size++] = grid.index({i, j, k});
  return list;
}

CellList vertex_cells(const Grid& grid, const CellCoord& v) {
  CellCoord lo = v;
  for (int axis = 0; axis < grid.dimension; ++axis) --lo[axis];
  return cells_in(grid, lo, v);
}

CellList edge_cells(const Grid& grid, const CellCoord& v, int axis) {
  CellCoord lo = v;
  for (int a = 0; a < grid.dimension; ++a)
    if (a != axis) --lo[a];
  return cells_in(grid, lo, v);
}

CellList face_cells(const Grid& grid, const CellCoord& v, int axis) {
  CellCoord lo = v;
  --lo[axis];
  return cells_in(grid, lo, v);
}

/// The material of a pure cell, -1 for a mixed one.
MaterialId pure_material(std::span<const MaterialFraction> cell) {
  return material_count(cell) <= 1 ? dominant_material(cell) : -1;
}

bool present(std::span<const MaterialFraction> cell, MaterialId m) {
  const auto it =
      std::lower_bound(cell.begin(), cell.end(), m,
                       [](const MaterialFraction& e, MaterialId x) { return e.material < x; });
  return it != cell.end() && it->material == m && it->fraction > mixed_threshold;
}

enum class RuleOutcome { none, pure_conflict, pure_cells, neighborhood };

struct RuleResult {
  RuleOutcome outcome = RuleOutcome::none;
  MaterialId material = -1;
};

/// The pure-cells rule, then the neighborhood rule, over the cells around a vertex, along an
/// edge or beside a face (3.2). `pure_of(c)` gives a cell's pure material or -1.
template <class PureOf>
RuleResult apply_rules(const Problem& problem, const CellList& cells, const PureOf& pure_of) {
  MaterialId pure = -1;
  for (int i = 0; i < cells.size; ++i) {
    const MaterialId m = pure_of(cells.cell[i]);
    if (m < 0) continue;
    if (pure >= 0 && m != pure) return {RuleOutcome::pure_conflict, -1};
    pure = m;
  }
  if (pure >= 0) return {RuleOutcome::pure_cells, pure};
  MaterialId common = -1;
  for (const MaterialFraction& e : problem.fractions.cell(cells.cell[0])) {
    if (e.fraction <= mixed_threshold) continue;
    bool everywhere = true;
    for (int i = 1; i < cells.size && everywhere; ++i)
      everywhere = present(problem.fractions.cell(cells.cell[i]), e.material);
    if (!everywhere) continue;
    if (common >= 0) return {};
    common = e.material;
  }
  return common >= 0 ? RuleResult{RuleOutcome::neighborhood, common} : RuleResult{};
}

LabelRule as_label_rule(const RuleResult& r) {
  switch (r.outcome) {
    case RuleOutcome::pure_cells:
      return LabelRule::pure_cells;
    case RuleOutcome::neighborhood:
      return LabelRule::neighborhood;
    default:
      return LabelRule::none;
  }
}

Crossing as_crossing(const RuleResult& r) {
  switch (r.outcome) {
    case RuleOutcome::pure_cells:
      return Crossing::none_pure_cells;
    case RuleOutcome::neighborhood:
      return Crossing::none_neighborhood;
    default:
      return Crossing::unknown;
  }
}

auto pure_from_fractions(const Problem& problem) {
  return [&problem](CellIndex c) { return pure_material(problem.fractions.cell(c)); };
}

CellCoord vertex_coord(const CellCoord& vertices, std::int64_t index) {
  return {int(index % vertices[0]), int((index / vertices[0]) % vertices[1]),
          int(index / (std::int64_t(vertices[0]) * vertices[1]))};
}

CellCoord shifted(CellCoord v, int axis, int step) {
  v[axis] += step;
  return v;
}

/// The other two axes of a 3D face normal to `axis`.
std::array<int, 2> face_axes(int axis) { return {(axis + 1) % 3, (axis + 2) % 3}; }

/// Bits 0..5: the edges at a vertex (2 * axis + direction); bits 6..17 (3D): the faces holding
/// it, 6 + 4 * normal + (db + 2 * dd), the face's lowest corner being v - db e_b - dd e_d.
using LinkMask = std::uint32_t;

template <class PureOf>
LinkMask uncrossable_links(const Problem& problem, const CellCoord& v, const PureOf& pure_of) {
  const Grid& grid = problem.grid;
  const CellCoord n = grid.cells();
  LinkMask mask = 0;
  for (int axis = 0; axis < grid.dimension; ++axis)
    for (int dir = 0; dir < 2; ++dir) {
      const CellCoord start = dir == 0 ? shifted(v, axis, -1) : v;
      if (start[axis] < 0 || start[axis] >= n[axis]) continue;
      const RuleResult r = apply_rules(problem, edge_cells(grid, start, axis), pure_of);
      if (as_crossing(r) != Crossing::unknown) mask |= LinkMask(1) << (2 * axis + dir);
    }
  if (grid.dimension != 3) return mask;
  for (int normal = 0; normal < 3; ++normal) {
    const auto [b, d] = face_axes(normal);
    for (int corner = 0; corner < 4; ++corner) {
      const CellCoord lo = shifted(shifted(v, b, -(corner & 1)), d, -(corner >> 1));
      if (lo[b] < 0 || lo[d] < 0 || lo[b] >= n[b] || lo[d] >= n[d]) continue;
      const RuleResult r = apply_rules(problem, face_cells(grid, lo, normal), pure_of);
      if (as_crossing(r) != Crossing::unknown) mask |= LinkMask(1) << (6 + 4 * normal + corner);
    }
  }
  return mask;
}

/// Calls f(w) for every vertex w that a set bit of `mask` joins to v.
template <class F>
void for_each_linked(const CellCoord& v, LinkMask mask, const F& f) {
  for (int bit = 0; bit < 6; ++bit)
    if (mask >> bit & 1) f(shifted(v, bit / 2, bit % 2 == 0 ? -1 : 1));
  for (int bit = 6; bit < 18; ++bit) {
    if (!(mask >> bit & 1)) continue;
    const int normal = (bit - 6) / 4, corner = (bit - 6) % 4;
    const auto [b, d] = face_axes(normal);
    const CellCoord lo = shifted(shifted(v, b, -(corner & 1)), d, -(corner >> 1));
    for (int q = 0; q < 4; ++q) {
      const CellCoord w = shifted(shifted(lo, b, q & 1), d, q >> 1);
      if (w != v) f(w);
    }
  }
}

std::int64_t find_root(std::vector<std::int64_t>& parent, std::int64_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

/// Labels through uncrossable edges and faces (3.2: L(v1) = L(v2)), resolved per group of
/// unlabeled vertices so the fixed point does not depend on a visiting order.
template <class PureOf>
void propagate_labels(const Problem& problem, const PureOf& pure_of, VertexLabels& labels) {
  std::vector<std::int64_t> unlabeled;
  for (std::int64_t i = 0; i < std::int64_t(labels.label.size()); ++i)
    if (labels.label[i] < 0) unlabeled.push_back(i);
  const std::int64_t count = std::int64_t(unlabeled.size());
  std::vector<LinkMask> links(count);
  tbb::parallel_for(std::int64_t(0), count, [&](std::int64_t u) {
    links[u] = uncrossable_links(problem, vertex_coord(labels.vertices, unlabeled[u]), pure_of);
  });
  const auto compact = [&](const CellCoord& w) {
    const auto it = std::lower_bound(unlabeled.begin(), unlabeled.end(), labels.index(w));
    return it != unlabeled.end() && *it == labels.index(w) ? std::int64_t(it - unlabeled.begin())
                                                           : std::int64_t(-1);
  };
  std::vector<std::int64_t> parent(count);
  for (std::int64_t u = 0; u < count; ++u) parent[u] = u;
  for (std::int64_t u = 0; u < count; ++u)
    for_each_linked(vertex_coord(labels.vertices, unlabeled[u]), links[u], [&](const CellCoord& w) {
      const std::int64_t x = compact(w);
      if (x >= 0) parent[find_root(parent, u)] = find_root(parent, x);
    });
  constexpr MaterialId no_label = -2, conflict = -1;
  std::vector<MaterialId> group_label(count, no_label);
  for (std::int64_t u = 0; u < count; ++u)
    for_each_linked(vertex_coord(labels.vertices, unlabeled[u]), links[u], [&](const CellCoord& w) {
      const MaterialId m = labels.at(w);
      if (m < 0) return;
      MaterialId& g = group_label[find_root(parent, u)];
      g = g == no_label || g == m ? m : conflict;
    });
  for (std::int64_t u = 0; u < count; ++u) {
    const MaterialId g = group_label[find_root(parent, u)];
    if (g < 0) continue;
    labels.label[unlabeled[u]] = g;
    labels.rule[unlabeled[u]] = LabelRule::propagated;
  }
}

}  // namespace

LabelRule vertex_rule(const Problem& problem, const CellCoord& v, MaterialId* label) {
  const RuleResult r =
      apply_rules(problem, vertex_cells(problem.grid, v), pure_from_fractions(problem));
  *label = r.material;
  return as_label_rule(r);
}

Crossing edge_crossing(const Problem& problem, const CellCoord& v, int axis) {
  assert(axis >= 0 && axis < problem.grid.dimension);
  return as_crossing(
      apply_rules(problem, edge_cells(problem.grid, v, axis), pure_from_fractions(problem)));
}

Crossing face_crossing(const Problem& problem, const CellCoord& v, int axis) {
  assert(problem.grid.dimension == 3 && axis >= 0 && axis < 3);
  return as_crossing(
      apply_rules(problem, face_cells(problem.grid, v, axis), pure_from_fractions(problem)));
}

VertexLabels vertex_labels(const Problem& problem) {
  const Grid& grid = problem.grid;
  const CellIndex cells = grid.cell_count();
  std::vector<MaterialId> pure(cells);
  tbb::parallel_for(CellIndex(0), cells,
                    [&](CellIndex c) { pure[c] = pure_material(problem.fractions.cell(c)); });
  const auto pure_of = [&pure](CellIndex c) { return pure[c]; };

  VertexLabels labels;
  const CellCoord n = grid.cells();
  labels.vertices = {n[0] + 1, n[1] + 1, grid.dimension == 3 ? n[2] + 1 : 1};
  const std::int64_t count =
      std::int64_t(labels.vertices[0]) * labels.vertices[1] * labels.vertices[2];
  labels.label.assign(count, -1);
  labels.rule.assign(count, LabelRule::none);
  tbb::parallel_for(std::int64_t(0), count, [&](std::int64_t i) {
    const RuleResult r =
        apply_rules(problem, vertex_cells(grid, vertex_coord(labels.vertices, i)), pure_of);
    labels.label[i] = r.material;
    labels.rule[i] = as_label_rule(r);
  });
  propagate_labels(problem, pure_of, labels);
  return labels;
}

}  // namespace vamir::topology
