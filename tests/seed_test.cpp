// The topology pipeline and the Seed (paper sections 3 and 4).
#include "vamir/topology/seed.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <map>

#include "topology_shapes.h"
#include "vamir/cases/cases.h"
#include "vamir/error.h"
#include "vamir/limits.h"
#include "vamir/topology/discrete_boundary.h"
#include "vamir/topology/marching.h"
#include "vamir/topology/noise_floor.h"

using namespace vamir;
using namespace vamir::testing;

namespace {

constexpr MaterialId A = 0, B = 1, C = 2;

Problem cells_problem(int dimension, CellCoord size,
                      std::vector<std::vector<MaterialFraction>> cells, int materials = 3) {
  Problem p;
  p.grid = make_uniform_grid(dimension, size, {0, 0, 0}, {1, 1, 1});
  for (int m = 0; m < materials; ++m) p.materials.push_back("m" + std::to_string(m));
  p.fractions = Fractions::from_cells(std::move(cells));
  return p;
}

std::vector<MaterialFraction> pure(MaterialId m) { return {{m, 1.0}}; }

/// A labeling with every vertex of `problem` set to `fill`.
VertexLabels uniform_labels(const Problem& problem, MaterialId fill) {
  VertexLabels labels;
  const CellCoord n = problem.grid.cells();
  labels.vertices = {n[0] + 1, n[1] + 1, problem.grid.dimension == 3 ? n[2] + 1 : 1};
  const std::size_t count =
      std::size_t(labels.vertices[0]) * labels.vertices[1] * labels.vertices[2];
  labels.label.assign(count, fill);
  labels.rule.assign(count, LabelRule::pure_cells);
  return labels;
}

void expect_components(const Seed& seed, const std::vector<int>& expected) {
  const SubcellImage image = subcell_image(seed);
  for (std::size_t m = 0; m < expected.size(); ++m)
    EXPECT_EQ(components(image, MaterialId(m)), expected[m]) << "material " << m;
}

/// The statistics add up and every stage is consistent with the cell's data as the Seed saw it:
/// the fractions without the haze below the default noise floor.
void expect_consistent(const Problem& given, const Seed& seed) {
  const Problem problem = remove_haze(given, SeedOptions{}.noise_floor).problem;
  const SeedStatistics& st = seed.statistics;
  EXPECT_EQ(st.marching_cells + st.discrete_cells, st.mixed_cells);
  EXPECT_EQ(st.unlabeled_vertex_cells + st.residual_material_cells + st.ambiguous_cells,
            st.discrete_cells);
  CellIndex mixed = 0, marching = 0;
  std::int64_t slivers = 0;
  const int n = seed.subcells_per_cell();
  for (CellIndex c = 0; c < seed.grid.cell_count(); ++c) {
    const auto cell = problem.fractions.cell(c);
    if (!is_mixed(cell)) {
      ASSERT_EQ(seed.stage[c], SeedStage::pure);
      ASSERT_EQ(seed.cell_material[c], dominant_material(cell));
      ASSERT_EQ(seed.subcell_offset[c], -1);
      continue;
    }
    ++mixed;
    ASSERT_NE(seed.stage[c], SeedStage::pure);
    ASSERT_GE(seed.subcell_offset[c], 0);
    std::map<MaterialId, int> counts;
    for (int s = 0; s < n; ++s) ++counts[seed.subcell_labels[seed.subcell_offset[c] + s]];
    std::map<MaterialId, int> present;
    for (const MaterialFraction& e : cell)
      if (e.fraction > 1e-6) present[e.material] = 0;
    if (seed.stage[c] == SeedStage::marching) {
      ++marching;
      for (auto& [m, k] : present) k = counts.count(m) ? counts[m] : 0;
      for (auto& [m, k] : present) EXPECT_GT(k, 0) << "cell " << c << " lost material " << m;
      EXPECT_EQ(counts.size(), present.size()) << "cell " << c;
    } else {
      // subcell_counts, but for dropped slivers (a count of 1 gone to another material).
      for (const MaterialCount& m : subcell_counts(cell, n)) {
        const int got = counts.count(m.material) ? counts[m.material] : 0;
        if (got != m.count) {
          EXPECT_EQ(m.count, 1) << "cell " << c;
          EXPECT_EQ(got, 0) << "cell " << c;
          ++slivers;
        }
      }
    }
  }
  EXPECT_EQ(slivers, st.dropped_slivers);
  EXPECT_EQ(mixed, st.mixed_cells);
  EXPECT_EQ(marching, st.marching_cells);
  for (std::size_t i = 1; i < st.potts_energy.size(); ++i)
    EXPECT_LE(st.potts_energy[i], st.potts_energy[i - 1]);
  if (!st.potts_energy.empty()) {
    EXPECT_EQ(st.potts_energy.back(), potts_energy(seed));
  }
}

MaterialId disc(const Vec3& x) {
  const double dx = x.x - 0.52, dy = x.y - 0.47;
  return dx * dx + dy * dy < 0.31 * 0.31 ? 1 : 0;
}

MaterialId ball(const Vec3& x) {
  const Vec3 d = x - Vec3{0.5, 0.52, 0.49};
  return dot(d, d) < 0.33 * 0.33 ? 1 : 0;
}

MaterialId tilted_plane(const Vec3& x) { return x.x + 0.3 * x.y + 0.2 * x.z < 0.71 ? 0 : 1; }

/// A disc split by a chord into materials 1 and 2, in material 0: two triple junctions.
MaterialId split_disc(const Vec3& x) {
  if (disc(x) == 0) return 0;
  return x.y < 0.45 + 0.2 * (x.x - 0.5) ? 1 : 2;
}

/// A tilted slab `thickness` cells thick (at 16 cells per axis) in material 0.
MaterialId slab(const Vec3& x, double thickness) {
  const double d = (x.x + 0.2 * x.y + 0.1 * x.z - 0.55) / std::sqrt(1.05);
  return std::abs(d) < 0.5 * thickness / 16 ? 1 : 0;
}

}  // namespace

TEST(Marching, ResidualMaterialLeavesTheCellUninitialized) {
  // Fig. 2: a pocket of B in a cell whose vertices the pure A cells around label A.
  std::vector<std::vector<MaterialFraction>> cells(9, pure(A));
  cells[4] = {{A, 0.9}, {B, 0.1}};
  const Problem p = cells_problem(2, {3, 3, 1}, cells);
  const VertexLabels labels = vertex_labels(p);
  const CaseTable table(2, 5);
  EXPECT_EQ(march_cell(p, labels, table, 4).verdict, MarchingVerdict::residual_material);
  const Seed s = seed(p);
  EXPECT_EQ(s.stage[4], SeedStage::discrete);
  EXPECT_EQ(s.statistics.residual_material_cells, 1);
}

TEST(Marching, UnlabeledVertexLeavesTheCellUninitialized) {
  // Fig. 2's "X": pure A and pure B meet at a vertex of the mixed cell.
  const Problem p = cells_problem(2, {2, 2, 1}, {pure(A), pure(B), {{A, 0.5}, {B, 0.5}}, pure(B)});
  const VertexLabels labels = vertex_labels(p);
  EXPECT_EQ(labels.at({1, 1, 0}), -1);
  const CaseTable table(2, 5);
  EXPECT_EQ(march_cell(p, labels, table, 2).verdict, MarchingVerdict::unlabeled_vertex);
}

TEST(Marching, StraightInterfaceIsSetFromTheTable) {
  // Column 1 of a 3x2 grid holds the interface; its left vertices are A, its right ones B.
  const std::vector<MaterialFraction> mixed = {{A, 0.3}, {B, 0.7}};
  const Problem p = cells_problem(2, {3, 2, 1}, {pure(A), mixed, pure(B), pure(A), mixed, pure(B)});
  const VertexLabels labels = vertex_labels(p);
  const CaseTable table(2, 5);
  const MarchingCell m = march_cell(p, labels, table, 1);
  ASSERT_EQ(m.verdict, MarchingVerdict::set);
  EXPECT_EQ(m.labeling.materials[0], A);
  EXPECT_EQ(m.entry->counts[0], 15);  // the table's own volumes: the middle column goes to A
  const Seed s = seed(p);
  EXPECT_EQ(s.stage[1], SeedStage::marching);
  EXPECT_EQ(s.statistics.marching_cells, 2);
  EXPECT_EQ(s.statistics.discrete_cells, 0);
  EXPECT_EQ(s.label(1, 0, 0, 0), A);
  EXPECT_EQ(s.label(1, 2, 4, 0), A);
  EXPECT_EQ(s.label(1, 3, 0, 0), B);
}

TEST(Marching, AmbiguousEntryLeavesTheCellUninitialized) {
  const Problem p = cells_problem(2, {1, 1, 1}, {{{A, 0.5}, {B, 0.5}}});
  VertexLabels labels = uniform_labels(p, A);
  labels.label[labels.index({1, 0, 0})] = B;
  labels.label[labels.index({0, 1, 0})] = B;  // A B / B A
  const CaseTable table(2, 5);
  EXPECT_EQ(march_cell(p, labels, table, 0).verdict, MarchingVerdict::ambiguous);
  labels.label[labels.index({1, 1, 0})] = B;  // A B / B B
  EXPECT_EQ(march_cell(p, labels, table, 0).verdict, MarchingVerdict::set);
  labels.label[labels.index({1, 1, 0})] = C;  // a vertex label the cell lacks
  EXPECT_EQ(march_cell(p, labels, table, 0).verdict, MarchingVerdict::residual_material);
}

TEST(Seed, RejectsBadOptions) {
  const Problem p = cells_problem(2, {1, 1, 1}, {pure(A)});
  EXPECT_THROW(seed(p, {.subdivisions = 0}), UsageError);
  EXPECT_THROW(seed(p, {.subdivisions = max_subdivisions + 1}), UsageError);
  EXPECT_THROW(seed(p, {.max_sweeps = -1}), UsageError);
}

TEST(Seed, PureProblemHasNoSubcells) {
  const Problem p = cells_problem(3, {2, 1, 1}, {pure(A), pure(B)});
  const Seed s = seed(p);
  EXPECT_EQ(s.statistics.mixed_cells, 0);
  EXPECT_TRUE(s.subcell_labels.empty());
  EXPECT_EQ(s.label(0, 4, 4, 4), A);
  EXPECT_EQ(s.label(1, 0, 0, 0), B);
}

TEST(Seed, DiscKeepsOneComponentPerMaterial) {
  const Problem p = sampled_problem(2, 20, 2, disc);
  const Seed s = seed(p);
  expect_consistent(p, s);
  expect_components(s, {1, 1});
  EXPECT_GT(s.statistics.marching_cells, s.statistics.discrete_cells);
}

TEST(Seed, SplitDiscHasThreeComponents) {
  const Problem p = sampled_problem(2, 24, 3, split_disc);
  const Seed s = seed(p);
  expect_consistent(p, s);
  expect_components(s, {1, 1, 1});
}

TEST(Seed, TiltedPlaneIsMarchedEverywhere) {
  const Problem p = sampled_problem(3, 12, 2, tilted_plane, 6);
  const Seed s = seed(p);
  expect_consistent(p, s);
  expect_components(s, {1, 1});
  EXPECT_GT(s.statistics.marching_cells, 0);
}

TEST(Seed, BallKeepsOneComponentPerMaterial) {
  const Problem p = sampled_problem(3, 14, 2, ball, 6);
  const Seed s = seed(p);
  expect_consistent(p, s);
  expect_components(s, {1, 1});
  EXPECT_GT(s.statistics.marching_cells, 0);
}

TEST(Seed, ThinSlabsSurvive) {
  // No slab cell holds more than about 0.7 of slab, so no vertex rule labels a vertex slab (its
  // cells hold both materials or only the outside): every slab cell goes to the discretized
  // boundary method. A slab 0.7 cells thick stays whole and keeps the two sides apart; one 0.4
  // cells thick (2 subcells) stays one piece, though the quench may perforate it.
  const Problem thick = sampled_problem(
      3, 16, 2, [](const Vec3& x) { return slab(x, 0.7); }, 6);
  const Seed a = seed(thick);
  expect_consistent(thick, a);
  EXPECT_EQ(a.statistics.marching_cells, 0);
  expect_components(a, {2, 1});
  const Problem thin = sampled_problem(
      3, 16, 2, [](const Vec3& x) { return slab(x, 0.4); }, 6);
  const Seed b = seed(thin);
  expect_consistent(thin, b);
  EXPECT_EQ(components(subcell_image(b), 1), 1);
}

TEST(Seed, SameSeedForAnyThreadCount) {
  const Problem p = sampled_problem(
      3, 12, 3,
      [](const Vec3& x) {
        return ball(x) == 0 ? MaterialId(0)
                            : (x.z < 0.5 + 0.1 * x.x ? MaterialId(1) : MaterialId(2));
      },
      4);
  Seed seeds[2];
  for (int threads : {1, 2}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    seeds[threads - 1] = seed(p, {.random_seed = 9});
  }
  EXPECT_EQ(seeds[0].subcell_labels, seeds[1].subcell_labels);
  EXPECT_EQ(seeds[0].stage, seeds[1].stage);
  EXPECT_EQ(seeds[0].statistics.potts_energy, seeds[1].statistics.potts_energy);
  expect_consistent(p, seeds[0]);
}

TEST(Seed, GeneratedSpheresKeepTheirShells) {
  const Problem p = generate_case("spheres", {.resolution = 32});
  const Seed s = seed(p);
  expect_consistent(p, s);
  expect_components(s, {1, 1, 1, 1, 1, 1});
}

TEST(Seed, GeneratedSphereBoxKeepsItsRegions) {
  const Problem p = generate_case("sphere-box", {.resolution = 24});
  const Seed s = seed(p);
  expect_consistent(p, s);
  expect_components(s, {1, 1, 1});
}
