// The partial vertex labeling of rule-based marching (paper section 3.2).
#include "vamir/topology/vertex_labels.h"

#include <gtest/gtest.h>

#include <vector>

using namespace vamir;

namespace {

constexpr MaterialId A = 0, B = 1, C = 2, D = 3, E = 4, F = 5;

using CellMaterials = std::vector<std::vector<MaterialFraction>>;

std::vector<MaterialFraction> pure(MaterialId m) { return {{m, 1.0}}; }
/// Equal parts of the given materials.
std::vector<MaterialFraction> mix(std::vector<MaterialId> ms) {
  std::vector<MaterialFraction> cell;
  for (MaterialId m : ms) cell.push_back({m, 1.0 / double(ms.size())});
  return cell;
}

/// A unit-spaced grid; `cells` in cell-index order (i fastest).
Problem grid_problem(int dimension, CellCoord size, CellMaterials cells) {
  Problem p;
  p.grid = make_uniform_grid(dimension, size, {0, 0, 0}, {1, 1, 1});
  p.materials = {"a", "b", "c", "d", "e", "f"};
  p.fractions = Fractions::from_cells(std::move(cells));
  return p;
}

MaterialId rule_label(const Problem& p, CellCoord v, LabelRule* rule) {
  MaterialId label = -2;
  *rule = vertex_rule(p, v, &label);
  return label;
}

}  // namespace

TEST(VertexRules, PureCellsPushTheirMaterial) {
  // Centre vertex (1,1) of 2x2 cells: three pure A cells and one mixed cell.
  const Problem p = grid_problem(2, {2, 2, 1}, {pure(A), pure(A), mix({A, B}), pure(A)});
  LabelRule rule;
  EXPECT_EQ(rule_label(p, {1, 1, 0}, &rule), A);
  EXPECT_EQ(rule, LabelRule::pure_cells);
  // A mixed cell without A does not stop the pure cells rule.
  const Problem q = grid_problem(2, {2, 2, 1}, {pure(A), mix({B, C}), mix({B, C}), mix({B, C})});
  EXPECT_EQ(rule_label(q, {1, 1, 0}, &rule), A);
  EXPECT_EQ(rule, LabelRule::pure_cells);
}

TEST(VertexRules, PureCellsOfDifferentMaterialsLeaveTheVertexUndefined) {
  const Problem p = grid_problem(2, {2, 2, 1}, {pure(A), pure(B), mix({A, B}), mix({A, B})});
  LabelRule rule;
  EXPECT_EQ(rule_label(p, {1, 1, 0}, &rule), -1);
  EXPECT_EQ(rule, LabelRule::none);
}

TEST(VertexRules, NeighborhoodLabelsAThinFilament) {
  // Fig. 2's circled vertices: a filament of A crosses the vertex, every cell around holds it.
  const Problem p =
      grid_problem(2, {2, 2, 1}, {mix({A, B}), mix({A, C}), mix({A, B}), mix({A, C})});
  LabelRule rule;
  EXPECT_EQ(rule_label(p, {1, 1, 0}, &rule), A);
  EXPECT_EQ(rule, LabelRule::neighborhood);
}

TEST(VertexRules, NeighborhoodNeedsExactlyOneCommonMaterial) {
  LabelRule rule;
  const Problem two =
      grid_problem(2, {2, 2, 1}, {mix({A, B}), mix({A, B}), mix({A, B}), mix({A, B})});
  EXPECT_EQ(rule_label(two, {1, 1, 0}, &rule), -1);
  EXPECT_EQ(rule, LabelRule::none);
  // Fig. 2's "X" vertices: several materials meet and no material is common.
  const Problem none =
      grid_problem(2, {2, 2, 1}, {mix({A, B}), mix({B, C}), mix({A, C}), mix({A, B})});
  EXPECT_EQ(rule_label(none, {1, 1, 0}, &rule), -1);
  EXPECT_EQ(rule, LabelRule::none);
}

TEST(VertexRules, FractionsAtOrBelowTheThresholdDoNotCount) {
  const std::vector<MaterialFraction> trace_b = {{A, 0.5}, {C, 0.5 - 1e-7}, {B, 1e-7}};
  const Problem p = grid_problem(2, {2, 2, 1}, {mix({A, B}), trace_b, mix({A, B}), mix({A, B})});
  LabelRule rule;
  EXPECT_EQ(rule_label(p, {1, 1, 0}, &rule), A);
  EXPECT_EQ(rule, LabelRule::neighborhood);
}

TEST(VertexRules, DomainBoundaryCountsOnlyExistingCells) {
  const Problem p = grid_problem(2, {2, 1, 1}, {pure(B), mix({A, C})});
  LabelRule rule;
  EXPECT_EQ(rule_label(p, {0, 0, 0}, &rule), B);  // a corner: one cell
  EXPECT_EQ(rule, LabelRule::pure_cells);
  EXPECT_EQ(rule_label(p, {2, 1, 0}, &rule), -1);  // a corner of the mixed cell: A and C
  EXPECT_EQ(rule_label(p, {1, 1, 0}, &rule), B);   // an edge vertex: two cells, one pure
  const Problem q = grid_problem(3, {1, 1, 1}, {mix({A, C})});
  EXPECT_EQ(rule_label(q, {1, 1, 1}, &rule), -1);
}

TEST(VertexRules, ThreeDimensionalVertexHasEightCells) {
  CellMaterials cells(8, mix({A, B}));
  cells[5] = mix({A, C});
  const Problem p = grid_problem(3, {2, 2, 2}, cells);
  LabelRule rule;
  EXPECT_EQ(rule_label(p, {1, 1, 1}, &rule), A);
  EXPECT_EQ(rule, LabelRule::neighborhood);
  cells[2] = pure(B);
  const Problem q = grid_problem(3, {2, 2, 2}, cells);
  EXPECT_EQ(rule_label(q, {1, 1, 1}, &rule), B);
  EXPECT_EQ(rule, LabelRule::pure_cells);
}

TEST(EdgeRules, TwoDimensional) {
  // Cells (0,0) | (1,0) stacked under (0,1) | (1,1); the edge from (1,0) to (1,1) separates
  // cell (0,0) from (1,0).
  const Problem p = grid_problem(2, {2, 2, 1}, {pure(A), mix({A, B}), mix({A, B}), mix({B, C})});
  EXPECT_EQ(edge_crossing(p, {1, 0, 0}, 1), Crossing::none_pure_cells);
  EXPECT_EQ(edge_crossing(p, {0, 1, 0}, 0), Crossing::none_pure_cells);
  EXPECT_EQ(edge_crossing(p, {1, 1, 0}, 0), Crossing::none_neighborhood);  // {A,B} and {B,C}
  EXPECT_EQ(edge_crossing(p, {1, 1, 0}, 1), Crossing::none_neighborhood);  // {A,B} and {B,C}
  EXPECT_EQ(edge_crossing(p, {1, 0, 0}, 0), Crossing::unknown);  // on the boundary: {A,B} alone
  EXPECT_EQ(edge_crossing(p, {1, 2, 0}, 0), Crossing::unknown);  // on the boundary: {B,C} alone
  const Problem q = grid_problem(2, {2, 1, 1}, {pure(A), pure(B)});
  EXPECT_EQ(edge_crossing(q, {1, 0, 0}, 1), Crossing::unknown);  // a boundary-method interface
  EXPECT_EQ(edge_crossing(q, {0, 0, 0}, 0), Crossing::none_pure_cells);
}

TEST(EdgeRules, ThreeDimensionalEdgesAndFaces) {
  // 2x2x1 cells around the z edge from (1,1,0) to (1,1,1).
  const Problem p =
      grid_problem(3, {2, 2, 1}, {mix({A, B}), mix({A, C}), mix({A, D}), mix({A, B})});
  EXPECT_EQ(edge_crossing(p, {1, 1, 0}, 2), Crossing::none_neighborhood);
  EXPECT_EQ(face_crossing(p, {1, 0, 0}, 0), Crossing::none_neighborhood);  // {A,B} | {A,C}
  EXPECT_EQ(face_crossing(p, {0, 1, 0}, 1), Crossing::none_neighborhood);  // {A,B} | {A,D}
  EXPECT_EQ(face_crossing(p, {0, 0, 0}, 2), Crossing::unknown);            // boundary face of {A,B}
  const Problem q = grid_problem(3, {2, 2, 1}, {mix({A, B}), mix({A, B}), mix({A, B}), pure(C)});
  EXPECT_EQ(edge_crossing(q, {1, 1, 0}, 2), Crossing::none_pure_cells);
  EXPECT_EQ(face_crossing(q, {1, 1, 0}, 0), Crossing::none_pure_cells);
  EXPECT_EQ(face_crossing(q, {1, 0, 0}, 0), Crossing::unknown);
  const Problem r = grid_problem(3, {2, 1, 1}, {pure(A), pure(B)});
  EXPECT_EQ(face_crossing(r, {1, 0, 0}, 0), Crossing::unknown);
  EXPECT_EQ(edge_crossing(r, {1, 0, 0}, 2), Crossing::unknown);
}

TEST(VertexLabels, LabelsPropagateThroughUncrossableEdges) {
  // Centre (1,1): no common material, but the edges to (1,0) and (2,1) cannot be crossed and
  // both end on A.
  const Problem p =
      grid_problem(2, {2, 2, 1}, {mix({A, B}), mix({A, C}), mix({C, D}), mix({A, B})});
  const VertexLabels labels = vertex_labels(p);
  EXPECT_EQ(labels.vertices, (CellCoord{3, 3, 1}));
  EXPECT_EQ(labels.at({1, 0, 0}), A);
  EXPECT_EQ(labels.rule[labels.index({1, 0, 0})], LabelRule::neighborhood);
  EXPECT_EQ(labels.at({2, 1, 0}), A);
  EXPECT_EQ(labels.at({1, 1, 0}), A);
  EXPECT_EQ(labels.rule[labels.index({1, 1, 0})], LabelRule::propagated);
  EXPECT_EQ(labels.at({0, 1, 0}), -1);
}

TEST(VertexLabels, DisagreeingPropagationLeavesTheVertexUndefined) {
  // Four materials meet: each edge from the centre carries a different single material.
  const Problem p =
      grid_problem(2, {2, 2, 1}, {mix({A, B}), mix({A, C}), mix({B, D}), mix({C, D})});
  const VertexLabels labels = vertex_labels(p);
  EXPECT_EQ(labels.at({1, 0, 0}), A);
  EXPECT_EQ(labels.at({0, 1, 0}), B);
  EXPECT_EQ(labels.at({2, 1, 0}), C);
  EXPECT_EQ(labels.at({1, 2, 0}), D);
  EXPECT_EQ(labels.at({1, 1, 0}), -1);
  EXPECT_EQ(labels.rule[labels.index({1, 1, 0})], LabelRule::none);
}

TEST(VertexLabels, PropagationRunsThroughChainsOfUnlabeledVertices) {
  // 3x2 cells. (1,1) and (2,1) see no common material; the edge between them and the edge from
  // (2,1) up to (2,2) each see A only, and (2,2) is A by the neighborhood rule.
  const Problem p = grid_problem(
      2, {3, 2, 1}, {mix({E, F}), mix({A, B}), mix({E, F}), mix({E, F}), mix({A, C}), mix({A, D})});
  const VertexLabels labels = vertex_labels(p);
  EXPECT_EQ(labels.at({2, 2, 0}), A);
  EXPECT_EQ(labels.rule[labels.index({2, 2, 0})], LabelRule::neighborhood);
  for (const CellCoord v : {CellCoord{1, 1, 0}, CellCoord{2, 1, 0}}) {
    EXPECT_EQ(labels.at(v), A);
    EXPECT_EQ(labels.rule[labels.index(v)], LabelRule::propagated);
  }
  EXPECT_EQ(labels.at({1, 2, 0}), -1);
  EXPECT_EQ(labels.at({3, 1, 0}), -1);
}

TEST(VertexLabels, ThreeDimensionalFaceRuleJoinsDiagonalVertices) {
  // 2x2x2 cells: P = (0,0,0) {A,B} under Q = (0,0,1) {A,C}, every other cell {E,F}. The face
  // between P and Q sees A only and joins its four corners; its corner (1,1,1) is joined to
  // nothing else, so only the face rule labels it.
  CellMaterials cells(8, mix({E, F}));
  cells[0] = mix({A, B});
  cells[4] = mix({A, C});
  const Problem p = grid_problem(3, {2, 2, 2}, cells);
  EXPECT_EQ(face_crossing(p, {0, 0, 1}, 2), Crossing::none_neighborhood);
  EXPECT_EQ(edge_crossing(p, {1, 0, 1}, 1), Crossing::unknown);
  EXPECT_EQ(edge_crossing(p, {0, 1, 1}, 0), Crossing::unknown);
  const VertexLabels labels = vertex_labels(p);
  EXPECT_EQ(labels.at({0, 0, 1}), A);
  EXPECT_EQ(labels.rule[labels.index({0, 0, 1})], LabelRule::neighborhood);
  EXPECT_EQ(labels.at({1, 1, 1}), A);
  EXPECT_EQ(labels.rule[labels.index({1, 1, 1})], LabelRule::propagated);
  EXPECT_EQ(labels.at({2, 2, 2}), -1);
}
