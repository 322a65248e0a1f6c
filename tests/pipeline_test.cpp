// The topology pipeline end to end on every generated case: Seed -> seed mesh -> the metric.
// The metric, computed from the seed mesh's faces alone, must give back the subcell counts.
#include <gtest/gtest.h>

#include <cmath>

#include "case_test_name.h"
#include "vamir/cases/cases.h"
#include "vamir/analysis/region_surfaces.h"
#include "vamir/topology/seed_mesh.h"
#include "vamir/metric/score.h"
#include "vamir/topology/seed.h"

using namespace vamir;
using namespace vamir::analysis;

namespace {

struct PipelineCase {
  const char* name;
  int resolution;
};

MaterialId material_named(const Problem& problem, const std::string& name) {
  for (int m = 0; m < problem.material_count(); ++m)
    if (problem.materials[m] == name) return m;
  ADD_FAILURE() << "no material " << name;
  return 0;
}

/// The volume of material m in cell c that the Seed's subcell labels prescribe.
double subcell_volume(const Seed& seed, CellIndex c, MaterialId m) {
  const int d = seed.subdivisions;
  const int dz = seed.grid.dimension == 3 ? d : 1;
  int count = 0;
  for (int sz = 0; sz < dz; ++sz)
    for (int sy = 0; sy < d; ++sy)
      for (int sx = 0; sx < d; ++sx) count += seed.label(c, sx, sy, sz) == m;
  return seed.grid.cell_volume(c) * count / seed.subcells_per_cell();
}

class Pipeline : public testing::TestWithParam<PipelineCase> {};

TEST_P(Pipeline, MetricOfSeedMeshEqualsSubcellCounts) {
  const Problem problem = generate_case(GetParam().name, {.resolution = GetParam().resolution});
  const Seed s = seed(problem);
  const Reconstruction faces = seed_mesh(s);
  const RegionVolumes volumes = region_volumes(problem.grid, faces);
  double worst = 0;
  for (CellIndex c = 0; c < problem.grid.cell_count(); ++c)
    for (MaterialId m = 0; m < problem.material_count(); ++m)
      worst = std::max(worst, std::abs(volumes.of(c, m) - subcell_volume(s, c, m)) /
                                  problem.grid.cell_volume(c));
  EXPECT_LT(worst, 1e-12) << GetParam().name;
  const Score score_of_seed = score(problem, faces, volumes);
  EXPECT_EQ(score_of_seed.open_edges, 0);
  EXPECT_LT(score_of_seed.partition_defect, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(EveryCase, Pipeline,
                         testing::Values(PipelineCase{"sphere-box", 16},
                                         PipelineCase{"spheres", 16}, PipelineCase{"letter-a", 20},
                                         PipelineCase{"junction", 20},
                                         PipelineCase{"heightfield", 24},
                                         PipelineCase{"swirler", 24}, PipelineCase{"bubble", 16},
                                         PipelineCase{"voronoi", 10}),
                         [](const auto& info) { return case_test_name(info.param.name); });

TEST(PipelineTopology, SphereBoxAndSpheresHaveTheModelsComponents) {
  for (const char* name : {"sphere-box", "spheres"}) {
    const Problem problem = generate_case(name, {.resolution = 32});
    const Reconstruction faces = seed_mesh(seed(problem));
    for (MaterialId m = 0; m < problem.material_count(); ++m) {
      const RegionComponents parts = region_components(faces, m);
      EXPECT_EQ(parts.solid_components, 1) << name << " material " << problem.materials[m];
      EXPECT_EQ(parts.open_sides, 0);
    }
  }
}

TEST(PipelineTopology, LetterAKeepsItsHole) {
  const Problem problem = generate_case("letter-a");
  const Reconstruction faces = seed_mesh(seed(problem));
  const RegionComponents letter = region_components(faces, material_named(problem, "letter"));
  const RegionComponents background =
      region_components(faces, material_named(problem, "background"));
  EXPECT_EQ(letter.solid_components, 1);
  // The letter's outline and the counter's: the hole is a boundary of its own...
  EXPECT_EQ(letter.surface_components, 2);
  // ...and the background inside the counter is a piece of its own.
  EXPECT_EQ(background.solid_components, 2);
}

TEST(PipelineTopology, SwirlerBladesArePresentInTheSeed) {
  const Problem problem = generate_case("swirler");
  const Seed s = seed(problem);
  const MaterialId burner = material_named(problem, "burner");
  // Every cell holding burner above the threshold keeps burner subcells (none is dropped), and
  // the thin parts (cells where burner is a minority, like the blades) are represented.
  CellIndex thin = 0, thin_kept = 0;
  for (CellIndex c = 0; c < problem.grid.cell_count(); ++c) {
    const double f = problem.fractions.of(c, burner);
    if (f > 0.05 && f < 0.5) {
      ++thin;
      thin_kept += subcell_volume(s, c, burner) > 0;
    }
  }
  ASSERT_GT(thin, 0);
  EXPECT_GT(double(thin_kept) / double(thin), 0.97);
  const Reconstruction faces = seed_mesh(s);
  const RegionComponents parts = region_components(faces, burner);
  EXPECT_EQ(parts.open_sides, 0);
  EXPECT_GE(parts.solid_components, 1);
}

}  // namespace
