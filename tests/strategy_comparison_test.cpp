// The two evolution strategies compared on equal terms (the level-set issue): one Seed, one
// Reconstruction type, one scoring function; and on the 2D cases both keep the model's topology.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "vamir/cases/cases.h"
#include "vamir/strategy/compare.h"
#include "vamir/levelset/levelset_strategy.h"
#include "vamir/mesh/explicit_strategy.h"
#include "vamir/analysis/region_surfaces.h"
#include "vamir/metric/score.h"

namespace vamir {
using namespace analysis;

namespace {

StrategyRegistry evolution_strategies() {
  StrategyRegistry registry;
  mesh::register_explicit_strategy(registry);
  levelset::register_levelset_strategy(registry);
  return registry;
}

MaterialId material_named(const Problem& p, const std::string& name) {
  for (MaterialId m = 0; m < p.material_count(); ++m)
    if (p.materials[m] == name) return m;
  ADD_FAILURE() << "no material " << name;
  return 0;
}

Comparison compare_both(const Problem& p) {
  ComparisonOptions options;
  options.strategies = {"explicit", "levelset"};
  options.keep_meshes = KeepMeshes::yes;
  return compare_strategies(p, evolution_strategies(), options);
}

TEST(StrategyComparison, BothRowsAreScoredByTheOneMetric) {
  const Problem p = generate_case("junction");
  const Comparison comparison = compare_both(p);
  ASSERT_EQ(comparison.rows.size(), 2u);
  EXPECT_EQ(comparison.rows[0].strategy, "explicit");
  EXPECT_EQ(comparison.rows[1].strategy, "levelset");
  for (const ComparisonRow& row : comparison.rows) {
    // Bit for bit what vamir::score gives on the row's own mesh: no strategy bookkeeping.
    const Score s = score(p, row.reconstruction);
    EXPECT_EQ(row.score.e_mixed, s.e_mixed) << row.strategy;
    EXPECT_EQ(row.score.e_max, s.e_max) << row.strategy;
    EXPECT_EQ(row.score.e_all, s.e_all) << row.strategy;
    EXPECT_EQ(row.score.partition_defect, s.partition_defect) << row.strategy;
    EXPECT_EQ(row.score.cell_error, s.cell_error) << row.strategy;
    EXPECT_EQ(row.mean_normal_angle, mean_normal_angle(row.reconstruction)) << row.strategy;
    // The Seed's mixed cells are those of the fractions without the haze.
    EXPECT_EQ(row.cleaned_score.mixed_cells, comparison.seed_statistics.mixed_cells)
        << row.strategy;
    EXPECT_EQ(row.score.open_edges, 0) << row.strategy;
    EXPECT_LT(row.score.partition_defect, 1e-9) << row.strategy;
    EXPECT_LT(row.score.e_mixed, 0.01) << row.strategy;  // the 1%
    for (MaterialId m = 0; m < p.material_count(); ++m)
      EXPECT_EQ(region_components(row.reconstruction, m).solid_components, 1)
          << row.strategy << " " << p.materials[m];
  }
  EXPECT_LT(comparison.rows[0].score.e_mixed, 1e-4);  // explicit: the 0.01%
}

TEST(StrategyComparison, LetterAKeepsItsHoleInBoth) {
  const Problem p = generate_case("letter-a");
  for (const ComparisonRow& row : compare_both(p).rows) {
    const RegionComponents letter =
        region_components(row.reconstruction, material_named(p, "letter"));
    const RegionComponents background =
        region_components(row.reconstruction, material_named(p, "background"));
    EXPECT_EQ(letter.solid_components, 1) << row.strategy;
    EXPECT_EQ(letter.surface_components, 2) << row.strategy;
    EXPECT_EQ(background.solid_components, 2) << row.strategy;
    EXPECT_EQ(row.score.open_edges, 0) << row.strategy;
    EXPECT_LT(row.score.e_mixed, 0.01) << row.strategy;
  }
}

}  // namespace
}  // namespace vamir
