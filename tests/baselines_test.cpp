// The classic baselines (PLIC, the isosurface after Meredith, the discrete method) and the
// comparison of strategies: hand-checked tiny grids, exact volumes where a method promises them,
// watertightness where it promises that, and one scoring function for every method.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

#include "vamir/baselines/isosurface.h"
#include "vamir/baselines/plic.h"
#include "vamir/metric/interface_mismatch.h"
#include "vamir/cases/cases.h"
#include "vamir/cases/measure.h"
#include "vamir/strategy/compare.h"
#include "vamir/error.h"
#include "vamir/limits.h"
#include "vamir/baselines/discrete.h"
#include "vamir/mesh/explicit_strategy.h"
#include "vamir/metric/score.h"

using namespace vamir;

namespace {

Grid grid_of(int dimension, CellCoord cells, Vec3 spacing = {1, 1, 1}) {
  return make_uniform_grid(dimension, cells, {0, 0, 0}, spacing);
}

// Two materials: 1 where `inside` measures (its volume in a cell box), 0 elsewhere.
Problem two_materials(const Grid& grid, const std::function<double(const Box&)>& inside) {
  Problem p;
  p.grid = grid;
  p.materials = {"outside", "inside"};
  std::vector<std::vector<MaterialFraction>> cells(grid.cell_count());
  for (CellIndex c = 0; c < grid.cell_count(); ++c) {
    const CellCoord x = grid.coord(c);
    const double v = grid.cell_volume(x);
    const double f = std::clamp(inside(grid.cell_box(x)) / v, 0.0, 1.0);
    if (f < 1) cells[c].push_back({0, 1 - f});
    if (f > 0) cells[c].push_back({1, f});
  }
  p.fractions = Fractions::from_cells(std::move(cells));
  return p;
}

// Explicit fractions, one list per cell.
Problem given(const Grid& grid, int materials, std::vector<std::vector<MaterialFraction>> cells) {
  Problem p;
  p.grid = grid;
  for (int m = 0; m < materials; ++m) p.materials.push_back(std::to_string(m));
  p.fractions = Fractions::from_cells(std::move(cells));
  return p;
}

double overlap(const Box& a, const Box& b, int dimension) {
  double v = 1;
  for (int axis = 0; axis < dimension; ++axis)
    v *= std::max(0.0, std::min(a.hi[axis], b.hi[axis]) - std::max(a.lo[axis], b.lo[axis]));
  return v;
}

Problem disc(int n) {
  const Grid grid = make_uniform_grid(2, {n, n, 1}, {0, 0, 0}, {1.0 / n, 1.0 / n, 1});
  const Disk d{0.52, 0.47, 0.31};
  return two_materials(grid, [&](const Box& b) {
    return disk_rectangle_area({b.lo.x, b.lo.y, b.hi.x, b.hi.y}, d);
  });
}

Problem ball(int n) {
  const Grid grid = make_uniform_grid(3, {n, n, n}, {0, 0, 0}, {1.0 / n, 1.0 / n, 1.0 / n});
  return two_materials(grid, [&](const Box& b) {
    return ball_box_volume({0.52, 0.47, 0.5}, 0.31, b);
  });
}

// The half space x < x0 of a grid (planar, axis-aligned: Youngs' stencil recovers its normal).
Problem half_space(const Grid& grid, double x0) {
  const Box left{{-1, -1, -1}, {x0, 10, 10}};
  return two_materials(grid, [&](const Box& b) { return overlap(b, left, grid.dimension); });
}

// ---------------------------------------------------------------- PLIC

TEST(Plic, SingleMixedCellHandChecked) {
  // Material 1 fills the left column and 30% of the centre cell: the centre's Youngs gradient
  // is (-0.5, 0) (worked out by hand from its four corners), so the cut is the vertical line
  // x = 1.3 with material 1 on its left.
  const Grid grid = grid_of(2, {3, 3, 1});
  std::vector<std::vector<MaterialFraction>> cells(9);
  for (int j = 0; j < 3; ++j) {
    cells[grid.index({0, j, 0})] = {{1, 1.0}};
    cells[grid.index({1, j, 0})] = {{0, 1.0}};
    cells[grid.index({2, j, 0})] = {{0, 1.0}};
  }
  cells[grid.index({1, 1, 0})] = {{0, 0.7}, {1, 0.3}};
  const Problem p = given(grid, 2, cells);
  const Reconstruction r = plic(p);
  int cuts = 0;
  for (const Face& f : r.faces) {
    if (f.front == outside_material || f.back == outside_material) continue;
    const Vec3& a = r.points[f.vertex[0]];
    const Vec3& b = r.points[f.vertex[1]];
    if (std::abs(a.x - 1.3) > 1e-12 || std::abs(b.x - 1.3) > 1e-12) continue;
    ++cuts;
    // The normal (b.y - a.y, a.x - b.x) points to the front material: material 1 lies left.
    const double normal_x = b.y - a.y;
    EXPECT_EQ(std::set<MaterialId>({f.front, f.back}), std::set<MaterialId>({0, 1}));
    EXPECT_EQ(normal_x < 0, f.front == 1);
    EXPECT_NEAR(std::min(a.y, b.y), 1, 1e-12);
    EXPECT_NEAR(std::max(a.y, b.y), 2, 1e-12);
  }
  EXPECT_EQ(cuts, 1);
  const Score s = score(p, r);
  EXPECT_LT(s.e_max, 1e-12);
  EXPECT_EQ(s.open_edges, 0);
  // The centre's top and bottom edges disagree with their pure neighbours over x in [1, 1.3].
  EXPECT_NEAR(interface_mismatch(r, grid), 0.6, 1e-12);
}

TEST(Plic, TwoCellsHandChecked3D) {
  // Two cells along x with material 0 fractions 0.8 and 0.2: both gradients are (-0.3, 0, 0)
  // per unit spacing, so material 0 takes x <= 0.8 of the first cell and x in [1, 1.2] of the
  // second; on their common face the first shows material 1, the second material 0: the
  // whole face (2 x 3) is a crack.
  const Grid grid = grid_of(3, {2, 1, 1}, {1, 2, 3});
  const Problem p = given(grid, 2, {{{0, 0.8}, {1, 0.2}}, {{0, 0.2}, {1, 0.8}}});
  const Reconstruction r = plic(p);
  const Score s = score(p, r);
  EXPECT_LT(s.e_max, 1e-12);
  EXPECT_LT(s.partition_defect, 1e-12);
  EXPECT_EQ(s.open_edges, 0);
  std::set<double> cut_x;
  for (const Face& f : r.faces)
    if (f.front != outside_material && f.back != outside_material) {
      for (int k = 0; k < 3; ++k) cut_x.insert(std::round(r.points[f.vertex[k]].x * 1e9) / 1e9);
    }
  EXPECT_EQ(cut_x, (std::set<double>{0.8, 1.2}));
  EXPECT_NEAR(interface_mismatch(r, grid), 6, 1e-12);
}

TEST(Plic, PlanarInterfaceIsExactAndCrackFree) {
  for (int dimension : {2, 3}) {
    const Grid grid =
        make_uniform_grid(dimension, {7, 5, dimension == 3 ? 4 : 1}, {0, 0, 0}, {0.1, 0.2, 0.25});
    const Problem p = half_space(grid, 0.43);
    const Reconstruction r = plic(p);
    const Score s = score(p, r);
    EXPECT_LT(s.e_max, 1e-12) << dimension;
    EXPECT_EQ(s.open_edges, 0) << dimension;
    EXPECT_LT(interface_mismatch(r, grid), 1e-12) << dimension;
    for (const Face& f : r.faces)
      if (f.front != outside_material && f.back != outside_material) {
        for (int k = 0; k < dimension; ++k) EXPECT_NEAR(r.points[f.vertex[k]].x, 0.43, 1e-12);
      }
  }
}

TEST(Plic, CurvedInterfaceKeepsVolumesAndCracks) {
  for (const Problem& p : {disc(24), ball(12)}) {
    const Reconstruction r = plic(p);
    const Score s = score(p, r);
    EXPECT_LT(s.e_max, 1e-9);
    EXPECT_LT(s.partition_defect, 1e-9);
    EXPECT_EQ(s.open_edges, 0);
    EXPECT_GT(interface_mismatch(r, p.grid), 1e-4);
  }
}

TEST(Plic, ThreeMaterialsPeelInMaterialOrder) {
  const Problem p = generate_case("spheres", {.resolution = 12});
  const Reconstruction r = plic(p);
  const Score s = score(p, r);
  EXPECT_LT(s.e_max, 1e-9);
  EXPECT_LT(s.partition_defect, 1e-9);
  EXPECT_EQ(s.open_edges, 0);
}

// ---------------------------------------------------------------- isosurface

double interface_length_at_x(const Reconstruction& r, double x, double tolerance) {
  double length = 0;
  for (const Face& f : r.faces) {
    if (f.front == outside_material || f.back == outside_material) continue;
    const Vec3& a = r.points[f.vertex[0]];
    const Vec3& b = r.points[f.vertex[1]];
    if (std::abs(a.x - x) <= tolerance && std::abs(b.x - x) <= tolerance) length += norm(b - a);
  }
  return length;
}

TEST(Isosurface, MixedCellBetweenPureCellsHandChecked) {
  // Node values along x: (1, 0), (0.75, 0.25), (0.25, 0.75), (0, 1): in the middle cell the
  // interpolants cross at x = 1.5, which halves it exactly as its fractions say.
  const Grid grid = grid_of(2, {3, 1, 1});
  const Problem p = given(grid, 2, {{{0, 1.0}}, {{0, 0.5}, {1, 0.5}}, {{1, 1.0}}});
  const Reconstruction r = isosurface(p).reconstruction;
  const Score s = score(p, r);
  EXPECT_LT(s.e_max, 1e-12);
  EXPECT_EQ(s.open_edges, 0);
  EXPECT_NEAR(interface_length_at_x(r, 1.5, 1e-12), 1.0, 1e-12);
  double interface = 0;
  for (const Face& f : r.faces)
    if (f.front != outside_material && f.back != outside_material)
      interface += norm(r.points[f.vertex[1]] - r.points[f.vertex[0]]);
  EXPECT_NEAR(interface, 1.0, 1e-12);
}

TEST(Isosurface, TieAlongACellFaceIsEmittedOnce) {
  // Two pure cells: the shared nodes tie at (0.5, 0.5), and the interface is that face. The
  // first cell keeps it (ties go to the lower id), the second is all material 1.
  const Grid grid = grid_of(2, {2, 1, 1});
  const Problem p = given(grid, 2, {{{0, 1.0}}, {{1, 1.0}}});
  const Reconstruction r = isosurface(p).reconstruction;
  const Score s = score(p, r);
  EXPECT_LT(s.e_max, 1e-12);
  EXPECT_EQ(s.open_edges, 0);
  EXPECT_NEAR(interface_length_at_x(r, 1.0, 0), 1.0, 1e-15);
}

TEST(Isosurface, WatertightPartition) {
  std::vector<Problem> problems = {disc(24), ball(10), generate_case("junction"),
                                   generate_case("spheres", {.resolution = 16}),
                                   generate_case("voronoi", {.resolution = 10})};
  for (const Problem& p : problems)
    for (int iterations : {0, 5}) {
      const Reconstruction r = isosurface(p, {.iterations = iterations}).reconstruction;
      const Score s = score(p, r);
      EXPECT_EQ(s.open_edges, 0) << p.materials.size() << " materials, " << iterations;
      EXPECT_LT(s.partition_defect, 1e-9) << p.materials.size() << " materials, " << iterations;
      EXPECT_EQ(interface_mismatch(r, p.grid), 0);
    }
}

TEST(Isosurface, IterationLowersTheError) {
  const Problem p = disc(24);
  const IsosurfaceResult plain = isosurface(p);
  const IsosurfaceResult iterated = isosurface(p, {.iterations = 5, .damping = 0.4});
  ASSERT_EQ(iterated.trace.size(), 5u);
  const double e_plain = score(p, plain.reconstruction).e_mixed;
  EXPECT_NEAR(iterated.trace[0].error, e_plain, 1e-9);
  EXPECT_LT(score(p, iterated.reconstruction).e_mixed, e_plain);
}

TEST(Isosurface, FarAboveTheExplicitStrategyOnSpheres) {
  // Even capped at 8 sweeps (it converges further), the explicit strategy's E is several
  // times lower. The slowest test here: about 10 s of the explicit strategy.
  const Problem p = generate_case("spheres", {.resolution = 32});
  const double e_isosurface = score(p, isosurface(p).reconstruction).e_mixed;
  EvolutionParameters parameters;
  parameters.max_sweeps = 8;
  const Seed labels = seed(p);
  const StrategyResult evolved = mesh::ExplicitStrategy(parameters).evolve(p, labels);
  const double e_explicit = score(p, evolved.reconstruction).e_mixed;
  EXPECT_GT(e_isosurface, 5 * e_explicit) << e_isosurface << " vs " << e_explicit;
}

// ---------------------------------------------------------------- discrete

TEST(Discrete, SingleCellHandChecked) {
  // 25 subcells: 0.6/0.4 is 15/10, exact; 0.5/0.5 rounds 12.5 up for the lower id: 13/12,
  // an error of 1/50 = 1/(2 D^2).
  const Grid grid = grid_of(2, {1, 1, 1});
  const Problem exact = given(grid, 2, {{{0, 0.6}, {1, 0.4}}});
  EXPECT_LT(score(exact, discrete_reconstruction(exact)).e_max, 1e-15);
  const Problem half = given(grid, 2, {{{0, 0.5}, {1, 0.5}}});
  const Reconstruction r = discrete_reconstruction(half);
  EXPECT_NEAR(score(half, r).e_max, 1.0 / 50, 1e-15);
  const RegionVolumes v = region_volumes(grid, r);
  EXPECT_NEAR(v.of(0, 0), 13.0 / 25, 1e-15);
}

TEST(Discrete, ErrorQuantizedToOneSubcell) {
  for (const Problem& p : {disc(20), ball(10), generate_case("voronoi", {.resolution = 8})}) {
    const int d = 5;
    const double n = p.grid.dimension == 3 ? d * d * d : d * d;
    const Reconstruction r = discrete_reconstruction(p, {.subdivisions = d});
    const Score s = score(p, r);
    EXPECT_EQ(s.open_edges, 0);
    EXPECT_LT(s.partition_defect, 1e-9);
    const RegionVolumes v = region_volumes(p.grid, r);
    for (CellIndex c = 0; c < p.grid.cell_count(); ++c) {
      const auto cell = p.fractions.cell(c);
      const double volume = p.grid.cell_volume(c);
      std::set<MaterialId> materials;
      for (const auto& mf : cell) materials.insert(mf.material);
      for (const auto& mf : v.cell(c)) materials.insert(mf.material);
      // t: the materials too small to round to a subcell that get one all the same.
      const auto t = std::count_if(cell.begin(), cell.end(), [&](const MaterialFraction& mf) {
        return mf.fraction < 0.5 / n && mf.fraction > mixed_threshold;
      });
      for (MaterialId m : materials) {
        const double error = std::abs(v.of(c, m) / volume - p.fractions.of(c, m));
        EXPECT_LT(error, double(1 + t) / n) << "cell " << c << " material " << m;
        if (t == 0) {
          EXPECT_LT(error, 1 / n) << "cell " << c << " material " << m;
        }
        if (t == 0 && cell.size() == 2) {
          EXPECT_LE(error, 0.5 / n + 1e-12) << "cell " << c << " material " << m;
        }
      }
    }
  }
}

// ---------------------------------------------------------------- comparison

StrategyRegistry all_strategies() {
  StrategyRegistry registry;
  mesh::register_explicit_strategy(registry);
  register_plic_strategy(registry);
  register_isosurface_strategies(registry);
  register_discrete_strategy(registry);
  return registry;
}

TEST(Compare, EveryRowIsScoredByTheOneMetric) {
  const Problem p = generate_case("junction");
  ComparisonOptions options;
  options.parameters.max_sweeps = 20;
  options.keep_meshes = KeepMeshes::yes;
  std::vector<std::string> started;
  options.starting = [&](const std::string& name) { started.push_back(name); };
  const Comparison comparison = compare_strategies(p, all_strategies(), options);
  const std::vector<std::string> expected = {"explicit", "plic", "isosurface",
                                             "isosurface-iterated", "discrete"};
  EXPECT_EQ(started, expected);
  ASSERT_EQ(comparison.rows.size(), expected.size());
  EXPECT_EQ(comparison.subdivisions, 5);
  for (const ComparisonRow& row : comparison.rows) {
    // The same function on the same mesh gives the same figures, bit for bit.
    const Score s = score(p, row.reconstruction);
    EXPECT_EQ(row.score.e_mixed, s.e_mixed) << row.strategy;
    EXPECT_EQ(row.score.e_max, s.e_max) << row.strategy;
    EXPECT_EQ(row.score.e_all, s.e_all) << row.strategy;
    EXPECT_EQ(row.score.partition_defect, s.partition_defect) << row.strategy;
    EXPECT_EQ(row.score.open_edges, s.open_edges) << row.strategy;
    EXPECT_EQ(row.score.crack_measure, s.crack_measure) << row.strategy;
    EXPECT_EQ(row.score.faces, s.faces) << row.strategy;
    EXPECT_EQ(row.score.cell_error, s.cell_error) << row.strategy;
    EXPECT_EQ(row.mean_normal_angle, mean_normal_angle(row.reconstruction)) << row.strategy;
    EXPECT_EQ(row.interface_mismatch, interface_mismatch(row.reconstruction, p.grid));
    // The Seed's mixed cells are those of the fractions without the haze.
    EXPECT_EQ(row.cleaned_score.mixed_cells, comparison.seed_statistics.mixed_cells)
        << row.strategy;
  }
  // The figures separate the methods as the paper's section 6 says.
  const auto row = [&](const std::string& name) {
    return *std::find_if(comparison.rows.begin(), comparison.rows.end(),
                         [&](const ComparisonRow& r) { return r.strategy == name; });
  };
  // PLIC matches every cell of the fractions it worked from, those without the haze.
  EXPECT_LT(row("plic").cleaned_score.e_max, 1e-9);
  EXPECT_LE(row("plic").score.e_max, comparison.noise_floor.largest_set_aside + 1e-9);
  EXPECT_GT(row("plic").interface_mismatch, 0);
  EXPECT_EQ(row("isosurface").score.open_edges, 0);
  EXPECT_GT(row("isosurface").score.e_mixed, row("explicit").score.e_mixed);
}

TEST(Compare, ChoosesAndChecksNames) {
  const Problem p = disc(8);
  ComparisonOptions options;
  options.strategies = {"isosurface", "plic"};
  const Comparison c = compare_strategies(p, all_strategies(), options);
  ASSERT_EQ(c.rows.size(), 2u);
  EXPECT_EQ(c.rows[0].strategy, "isosurface");
  EXPECT_EQ(c.rows[1].strategy, "plic");
  EXPECT_TRUE(c.rows[0].reconstruction.faces.empty());  // not kept by default
  options.strategies = {"plic", "nonsense"};
  EXPECT_THROW(compare_strategies(p, all_strategies(), options), UsageError);
  options.strategies = {"plic", "plic"};
  EXPECT_THROW(compare_strategies(p, all_strategies(), options), UsageError);
}

}  // namespace
