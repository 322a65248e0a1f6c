// Coarsening of the flat wall patches (mesh/wall_coarsening.h): the same regions and cell volumes
// with fewer faces, on meshes whose answer is known (a box, two blocks) and on every case's seed
// mesh.
#include "vamir/mesh/wall_coarsening.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "block_meshes.h"
#include "case_test_name.h"
#include "vamir/cases/cases.h"
#include "vamir/metric/score.h"
#include "vamir/topology/seed.h"
#include "vamir/topology/seed_mesh.h"

namespace vamir {
namespace {

std::vector<double> steps(int count) {
  std::vector<double> x(count + 1);
  for (int i = 0; i <= count; ++i) x[i] = double(i) / count;
  return x;
}

// max over cells and materials of |volume after - volume before| / cell volume.
double largest_change(const Grid& grid, const Reconstruction& before,
                      const Reconstruction& after) {
  const RegionVolumes a = region_volumes(grid, before), b = region_volumes(grid, after);
  double worst = 0;
  for (CellIndex c = 0; c < grid.cell_count(); ++c) {
    std::set<MaterialId> materials;
    for (const auto& e : a.cell(c)) materials.insert(e.material);
    for (const auto& e : b.cell(c)) materials.insert(e.material);
    for (const MaterialId m : materials)
      worst = std::max(worst, std::abs(a.of(c, m) - b.of(c, m)) / grid.cell_volume(c));
  }
  return worst;
}

bool on_a_wall(const Reconstruction& r, const Face& f, const Box& domain) {
  for (int a = 0; a < 3; ++a)
    for (const double bound : {domain.lo[a], domain.hi[a]})
      if (std::all_of(f.vertex.begin(), f.vertex.end(),
                      [&](std::uint32_t v) { return r.points[v][a] == bound; }))
        return true;
  return false;
}

// The faces off the walls as coordinate triples with their materials, in order.
using FaceCoordinates = std::vector<std::tuple<Vec3, Vec3, Vec3, MaterialId, MaterialId>>;
FaceCoordinates faces_off_the_walls(const Reconstruction& r, const Box& domain) {
  FaceCoordinates out;
  for (const Face& f : r.faces)
    if (!on_a_wall(r, f, domain))
      out.emplace_back(r.points[f.vertex[0]], r.points[f.vertex[1]], r.points[f.vertex[2]],
                       f.front, f.back);
  return out;
}

TEST(WallCoarsening, AFinelyTiledBoxBecomesTwelveTriangles) {
  const auto lattice = steps(20);
  Reconstruction box = testing::block_reconstruction({lattice, lattice, lattice},
                                                     [](int, int, int) { return 0; });
  const Reconstruction before = box;
  const Grid grid = make_uniform_grid(3, {4, 4, 4}, {0, 0, 0}, {0.25, 0.25, 0.25}, "test");
  EXPECT_GT(mesh::coarsen_walls(box, grid), 0u);
  EXPECT_EQ(box.faces.size(), 12u);
  EXPECT_EQ(box.points.size(), 8u);
  EXPECT_LT(largest_change(grid, before, box), 1e-14);
  EXPECT_FALSE(first_open_edge(box).has_value());
}

TEST(WallCoarsening, KeepsTheInterfaceAndWhereItMeetsTheWalls) {
  const auto lattice = steps(20);
  // Material 1 beyond x = 0.35: an interface plane crossing four walls.
  Reconstruction blocks = testing::block_reconstruction(
      {lattice, lattice, lattice}, [](int i, int, int) { return i < 7 ? 0 : 1; });
  const Reconstruction before = blocks;
  const Grid grid = make_uniform_grid(3, {4, 4, 4}, {0, 0, 0}, {0.25, 0.25, 0.25}, "test");
  mesh::coarsen_walls(blocks, grid);
  EXPECT_EQ(faces_off_the_walls(blocks, grid.bounds()), faces_off_the_walls(before, grid.bounds()));
  EXPECT_LT(blocks.faces.size(), before.faces.size() / 4);
  EXPECT_LT(largest_change(grid, before, blocks), 1e-14);
  EXPECT_FALSE(first_open_edge(blocks).has_value());
}

TEST(WallCoarsening, EdgesSpanAtMostEightCells) {
  const Grid grid = make_uniform_grid(3, {32, 4, 4}, {0, 0, 0}, {0.125, 1, 1}, "test");
  Reconstruction box = testing::block_reconstruction({steps(64), steps(8), steps(8)},
                                                     [](int, int, int) { return 0; });
  for (Vec3& p : box.points) p.x *= 4, p.y *= 4, p.z *= 4;
  const Reconstruction before = box;
  mesh::coarsen_walls(box, grid);
  EXPECT_LT(box.faces.size(), before.faces.size() / 4);
  for (const Face& f : box.faces)
    for (int k = 0; k < 3; ++k) {
      const Vec3 e = box.points[f.vertex[(k + 1) % 3]] - box.points[f.vertex[k]];
      EXPECT_LE(std::abs(e.x), 8 * 0.125);
      EXPECT_LE(std::abs(e.y), 8 * 1.0);
    }
  EXPECT_LT(largest_change(grid, before, box), 1e-14);
  EXPECT_FALSE(first_open_edge(box).has_value());
}

class WallCoarseningCases : public ::testing::TestWithParam<std::string> {};

// The seed mesh tiles every wall by subcell squares: coarsened, every cell keeps its volumes and
// the mesh stays closed and a partition.
TEST_P(WallCoarseningCases, SeedMeshKeepsItsVolumes) {
  const Problem problem = generate_case(GetParam(), {.resolution = 10});
  const Reconstruction before = seed_mesh(seed(problem));
  Reconstruction after = before;
  mesh::coarsen_walls(after, problem.grid);
  EXPECT_LT(after.faces.size(), before.faces.size());
  EXPECT_LT(largest_change(problem.grid, before, after), 1e-12);
  const Score s = score(problem, after);
  EXPECT_EQ(s.open_edges, 0);
  EXPECT_LT(s.partition_defect, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Every3DCase, WallCoarseningCases,
                         ::testing::Values("sphere-box", "spheres", "heightfield", "swirler",
                                           "bubble", "voronoi"),
                         [](const auto& info) { return case_test_name(info.param); });

}  // namespace
}  // namespace vamir
