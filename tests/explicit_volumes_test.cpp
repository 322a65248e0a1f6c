// The explicit strategy's incremental volumes (paper section 5: the swept triangles/tetrahedra
// clipped against the cells they touch) against the metric's exact volumes of the mesh itself, on
// every generated case, through sweeps, coarsening and subdivision.
#include <gtest/gtest.h>

#include <string>

#include "case_test_name.h"
#include "vamir/cases/cases.h"
#include "vamir/mesh/active_interface.h"
#include "vamir/topology/seed_mesh.h"
#include "vamir/metric/score.h"
#include "vamir/topology/seed.h"
#include "volume_checks.h"

namespace vamir {
namespace {

using vamir::testing::largest_volume_difference;

struct VolumeCase {
  std::string name;
  int resolution;
};

class ExplicitVolumes : public ::testing::TestWithParam<VolumeCase> {};

TEST_P(ExplicitVolumes, BookkeepingEqualsTheMetric) {
  const Problem problem = generate_case(GetParam().name, {.resolution = GetParam().resolution});
  mesh::ActiveInterface interface(problem, seed_mesh(seed(problem)));
  EXPECT_LT(largest_volume_difference(problem, interface), 1e-9) << "seed mesh";
  for (int i = 0; i < 3; ++i) interface.sweep(0.5, 0.75);
  interface.coarsen();
  interface.subdivide();
  for (int i = 0; i < 3; ++i) interface.sweep(0.5, 0.75);
  EXPECT_LT(largest_volume_difference(problem, interface), 1e-9);
  const Score s = score(problem, interface.mesh());
  EXPECT_EQ(s.open_edges, 0);
  EXPECT_LT(s.partition_defect, 1e-9);
}

// The seed's walls merged first (ActiveInterfaceOptions::merge_seed_walls): fewer vertices, the
// same bookkeeping.
TEST(ExplicitVolumesMergedWalls, BookkeepingEqualsTheMetric) {
  const Problem problem = generate_case("sphere-box", {.resolution = 10});
  mesh::ActiveInterfaceOptions merged;
  merged.merge_seed_walls = true;
  mesh::ActiveInterface plain(problem, seed_mesh(seed(problem)));
  mesh::ActiveInterface interface(problem, seed_mesh(seed(problem)), merged);
  EXPECT_LT(interface.mesh().points.size(), plain.mesh().points.size() * 3 / 4);
  EXPECT_LT(largest_volume_difference(problem, interface), 1e-9) << "seed mesh";
  for (int i = 0; i < 3; ++i) interface.sweep(0.5, 0.75);
  interface.coarsen();
  interface.subdivide();
  EXPECT_LT(largest_volume_difference(problem, interface), 1e-9);
  const Score s = score(problem, interface.mesh());
  EXPECT_EQ(s.open_edges, 0);
  EXPECT_LT(s.partition_defect, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(EveryCase, ExplicitVolumes,
                         ::testing::Values(VolumeCase{"sphere-box", 10}, VolumeCase{"spheres", 10},
                                           VolumeCase{"letter-a", 20}, VolumeCase{"junction", 20},
                                           VolumeCase{"heightfield", 16}, VolumeCase{"swirler", 12},
                                           VolumeCase{"bubble", 10}, VolumeCase{"voronoi", 8}),
                         [](const auto& info) { return case_test_name(info.param.name); });

}  // namespace
}  // namespace vamir
