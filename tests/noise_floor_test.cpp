// The noise floor: solver haze below it is set aside before the Seed, so it grows no speck
// region, and the figures are reported against the fractions as given and as cleaned.
#include "vamir/topology/noise_floor.h"

#include <gtest/gtest.h>

#include <cmath>

#include "topology_shapes.h"
#include "vamir/analysis/region_surfaces.h"
#include "vamir/api/reconstruct.h"
#include "vamir/error.h"
#include "vamir/topology/seed.h"

using namespace vamir;

namespace {

constexpr double haze = 4e-4;  ///< below the default floor, as MULES's far-field values

/// A disk of material 1 in material 0 on the unit square (n x n cells), and a haze of material 1
/// in the cell at (i, j), far from the disk.
Problem disk_with_haze(int n, int i, int j) {
  Problem p = vamir::testing::sampled_problem(
      2, n, 2, [](const Vec3& x) { return std::hypot(x.x - 0.35, x.y - 0.35) < 0.2 ? 1 : 0; });
  const CellIndex c = p.grid.index({i, j, 0});
  std::vector<std::vector<MaterialFraction>> cells;
  for (CellIndex k = 0; k < p.grid.cell_count(); ++k) {
    const auto cell = p.fractions.cell(k);
    cells.emplace_back(cell.begin(), cell.end());
  }
  cells[std::size_t(c)] = {{0, 1 - haze}, {1, haze}};
  p.fractions = Fractions::from_cells(std::move(cells));
  return p;
}

Problem one_cell(std::vector<MaterialFraction> cell) {
  Problem p;
  p.grid = make_uniform_grid(2, {1, 1, 1}, {0, 0, 0}, {2, 1, 1});
  for (std::size_t m = 0; m < 4; ++m) p.materials.push_back("m" + std::to_string(m));
  p.fractions = Fractions::from_cells({std::move(cell)});
  return p;
}

int pieces(const Reconstruction& r, MaterialId m) {
  return analysis::region_components(r, m).solid_components;
}

}  // namespace

TEST(RemoveHaze, SetsAsideFractionsBelowTheFloorAndRescales) {
  const Problem p = one_cell({{0, 0.6}, {1, 0.3995}, {2, 5e-4}});
  const CleanedProblem cleaned = remove_haze(p, 1e-3);
  const auto cell = cleaned.problem.fractions.cell(0);
  ASSERT_EQ(cell.size(), 2u);
  EXPECT_DOUBLE_EQ(cell[0].fraction, 0.6 / 0.9995);
  EXPECT_DOUBLE_EQ(cell[1].fraction, 0.3995 / 0.9995);
  EXPECT_EQ(cleaned.report.cleaned_cells, 1);
  EXPECT_EQ(cleaned.report.mixed_made_pure, 0);  // still two materials
  EXPECT_DOUBLE_EQ(cleaned.report.largest_set_aside, 5e-4);
  EXPECT_DOUBLE_EQ(cleaned.report.set_aside[2], 5e-4 * 2);  // the cell's area is 2
  EXPECT_EQ(cleaned.report.set_aside[0], 0.0);
  EXPECT_EQ(cleaned.problem.materials, p.materials);
}

TEST(RemoveHaze, ACellOfHazeAloneBecomesPure) {
  const CleanedProblem cleaned = remove_haze(one_cell({{0, 1 - haze}, {3, haze}}), 1e-3);
  EXPECT_EQ(cleaned.report.mixed_made_pure, 1);
  EXPECT_EQ(cleaned.problem.fractions.cell(0).size(), 1u);
  EXPECT_EQ(cleaned.problem.fractions.of(0, 0), 1.0);
}

TEST(RemoveHaze, TheDominantMaterialAlwaysStays) {
  const CleanedProblem cleaned = remove_haze(one_cell({{0, 0.3}, {1, 0.35}, {2, 0.35}}), 0.4);
  ASSERT_EQ(cleaned.problem.fractions.cell(0).size(), 1u);
  EXPECT_EQ(cleaned.problem.fractions.cell(0)[0].material, 1);  // lower id of the tied largest
  EXPECT_EQ(cleaned.problem.fractions.of(0, 1), 1.0);
}

TEST(RemoveHaze, AFloorOfZeroCopiesAndASecondPassChangesNothing) {
  const Problem p = disk_with_haze(12, 10, 10);
  const CleanedProblem copy = remove_haze(p, 0);
  EXPECT_EQ(copy.report.cleaned_cells, 0);
  const CleanedProblem once = remove_haze(p, 1e-3);
  const CleanedProblem twice = remove_haze(once.problem, 1e-3);
  EXPECT_EQ(twice.report.cleaned_cells, 0);
  for (CellIndex c = 0; c < p.grid.cell_count(); ++c) {
    const auto a = p.fractions.cell(c), b = copy.problem.fractions.cell(c);
    ASSERT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end()));
    const auto x = once.problem.fractions.cell(c), y = twice.problem.fractions.cell(c);
    ASSERT_TRUE(std::equal(x.begin(), x.end(), y.begin(), y.end()));
  }
}

TEST(RemoveHaze, RefusesFloorsOutsideTheRange) {
  const Problem p = one_cell({{0, 1}});
  EXPECT_THROW(remove_haze(p, -1e-3), UsageError);
  EXPECT_THROW(remove_haze(p, 0.5), UsageError);
  EXPECT_THROW(remove_haze(p, std::nan("")), UsageError);
  EXPECT_THROW(seed(p, {.noise_floor = 0.7}), UsageError);
}

TEST(NoiseFloor, HazeGetsNoSubcellsInTheSeed) {
  const Problem p = disk_with_haze(12, 10, 10);
  const CellIndex c = p.grid.index({10, 10, 0});
  const Seed kept = seed(p, {.noise_floor = 0});
  ASSERT_GE(kept.subcell_offset[c], 0);  // the at-least-one rule gives the haze a subcell
  const Seed cleaned = seed(p, {.noise_floor = 1e-3});
  EXPECT_LT(cleaned.subcell_offset[c], 0);
  EXPECT_EQ(cleaned.cell_material[c], 0);
  EXPECT_EQ(cleaned.statistics.mixed_cells, kept.statistics.mixed_cells - 1);
}

TEST(NoiseFloor, HazeGrowsNoSpeckRegion) {
  const Problem p = disk_with_haze(12, 10, 10);
  ReconstructOptions options;
  options.seed.noise_floor = 0;
  const ReconstructResult kept = reconstruct(p, options);
  EXPECT_EQ(pieces(kept.reconstruction, 1), 2);  // the disk and a speck
  EXPECT_EQ(kept.noise_floor.cleaned_cells, 0);
  EXPECT_EQ(kept.cleaned_score.e_mixed, kept.score.e_mixed);

  options.seed.noise_floor = 1e-3;
  const ReconstructResult cleaned = reconstruct(p, options);
  EXPECT_EQ(pieces(cleaned.reconstruction, 1), 1);
  EXPECT_EQ(cleaned.noise_floor.cleaned_cells, 1);
  EXPECT_NEAR(cleaned.noise_floor.set_aside[1], haze * p.grid.cell_volume(0), 1e-15);
  // Against the fractions as given the haze cell is missed by exactly the haze; against the
  // cleaned ones it is not.
  const CellIndex c = p.grid.index({10, 10, 0});
  EXPECT_NEAR(cleaned.score.cell_error[std::size_t(c)], haze, 1e-12);
  EXPECT_LT(cleaned.cleaned_score.cell_error[std::size_t(c)], 1e-12);
  EXPECT_EQ(cleaned.cleaned_score.mixed_cells, cleaned.score.mixed_cells - 1);
  EXPECT_EQ(cleaned.score.open_edges, 0);
}
