// Coarsening of flat patches (mesh/flat_patch_coarsening.h): the same regions and cell volumes
// with fewer faces, on meshes whose answer is known (a box, two blocks, a step) and on every
// case's seed mesh, walls only and everywhere.
#include "vamir/mesh/flat_patch_coarsening.h"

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

TEST(FlatPatchCoarsening, AFinelyTiledBoxBecomesTwelveTriangles) {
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

TEST(FlatPatchCoarsening, KeepsTheInterfaceAndWhereItMeetsTheWalls) {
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

TEST(FlatPatchCoarsening, EdgesSpanAtMostEightCells) {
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

// A step of material 1 (x >= 0.35, below z = 0.6): the interface is two perpendicular planes
// meeting along a line, coarsened within each and along the line; every edge within the limit.
TEST(FlatPatchCoarsening, AStepKeepsItsVolumesAndLimits) {
  const auto lattice = steps(20);
  Reconstruction step = testing::block_reconstruction(
      {lattice, lattice, lattice}, [](int i, int, int k) { return i >= 7 && k < 12 ? 1 : 0; });
  const Reconstruction before = step;
  const Grid grid = make_uniform_grid(3, {4, 4, 4}, {0, 0, 0}, {0.25, 0.25, 0.25}, "test");
  mesh::FlatPatchLimits limits;
  limits.max_length = 0.2;
  limits.min_quality = 0.2;
  limits.walls_only = false;
  EXPECT_GT(mesh::coarsen_flat_patches(step, grid.bounds(), limits), 0u);
  EXPECT_LT(step.faces.size(), before.faces.size() / 2);
  EXPECT_LT(largest_change(grid, before, step), 1e-14);
  EXPECT_FALSE(first_open_edge(step).has_value());
  for (const Face& f : step.faces) {
    double squares = 0;
    for (int k = 0; k < 3; ++k) {
      const Vec3 e = step.points[f.vertex[(k + 1) % 3]] - step.points[f.vertex[k]];
      EXPECT_LE(norm(e), 0.2 + 1e-15);
      squares += dot(e, e);
    }
    const Vec3& a = step.points[f.vertex[0]];
    const double area = 0.5 * norm(cross(step.points[f.vertex[1]] - a, step.points[f.vertex[2]] - a));
    EXPECT_GE(4 * std::sqrt(3.0) * area / squares, 0.2);
  }
}

class FlatPatchCoarseningCases : public ::testing::TestWithParam<std::string> {};

// The seed mesh tiles every wall by subcell squares: coarsened, every cell keeps its volumes and
// the mesh stays closed and a partition.
TEST_P(FlatPatchCoarseningCases, SeedMeshKeepsItsVolumes) {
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

// Everywhere, under the active interface's seed limits: the same volumes, closed.
TEST_P(FlatPatchCoarseningCases, SeedMeshCoarsenedEverywhereKeepsItsVolumes) {
  const Problem problem = generate_case(GetParam(), {.resolution = 10});
  const Reconstruction before = seed_mesh(seed(problem));
  Reconstruction after = before;
  mesh::FlatPatchLimits limits;
  limits.max_length = 0.7 * (problem.grid.nodes[0][1] - problem.grid.nodes[0][0]);
  limits.min_quality = 0.2;
  limits.walls_only = false;
  mesh::coarsen_flat_patches(after, problem.grid.bounds(), limits);
  EXPECT_LT(after.faces.size(), before.faces.size() / 2);
  EXPECT_LT(largest_change(problem.grid, before, after), 1e-12);
  const Score s = score(problem, after);
  EXPECT_EQ(s.open_edges, 0);
  EXPECT_LT(s.partition_defect, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Every3DCase, FlatPatchCoarseningCases,
                         ::testing::Values("sphere-box", "spheres", "heightfield", "swirler",
                                           "bubble", "voronoi"),
                         [](const auto& info) { return case_test_name(info.param); });

}  // namespace
}  // namespace vamir
