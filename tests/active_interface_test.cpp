// The active interface (paper section 5): incremental volumes against the metric, convergence,
// orientation, watertightness, determinism across thread counts, subdivision.
#include "vamir/mesh/active_interface.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <array>
#include <cmath>
#include <functional>

#include "problem_block.h"
#include "vamir/cases/cases.h"
#include "vamir/mesh/interface_mesh.h"
#include "vamir/mesh/subdivision.h"
#include "vamir/metric/score.h"
#include "vamir/topology/seed.h"
#include "vamir/topology/seed_mesh.h"
#include "volume_checks.h"

namespace vamir::mesh {
namespace {

using vamir::testing::largest_volume_difference;
using vamir::testing::problem_block;

// A material id for every point of the domain.
using Shape = std::function<MaterialId(const Vec3&)>;

// Fractions of `shape` sampled on `samples` points per axis and cell, and a Seed whose subcell
// labels are the majority of the samples in each subcell (ties to the lower id), so a cell is
// pure exactly when all its samples agree.
struct Case {
  Problem problem;
  Seed seed;
};

Case sampled_case(Grid grid, int materials, const Shape& shape, int d = 5, int per_subcell = 2) {
  Case c;
  const int dimension = grid.dimension;
  c.problem.grid = std::move(grid);
  for (int m = 0; m < materials; ++m) c.problem.materials.push_back("m" + std::to_string(m));
  const Grid& g = c.problem.grid;
  const int s = d * per_subcell;  // samples per cell axis
  const int sz = dimension == 3 ? s : 1, dz = dimension == 3 ? d : 1;
  std::vector<std::vector<MaterialFraction>> fractions(g.cell_count());
  c.seed.grid = g;
  c.seed.subdivisions = d;
  c.seed.cell_material.assign(g.cell_count(), -1);
  c.seed.subcell_offset.assign(g.cell_count(), -1);
  c.seed.stage.assign(g.cell_count(), SeedStage::pure);
  for (CellIndex cell = 0; cell < g.cell_count(); ++cell) {
    const Box b = g.cell_box(g.coord(cell));
    std::vector<int> count(materials, 0);
    std::vector<std::vector<int>> sub(std::size_t(d * d * dz), std::vector<int>(materials, 0));
    for (int k = 0; k < sz; ++k)
      for (int j = 0; j < s; ++j)
        for (int i = 0; i < s; ++i) {
          const Vec3 p{b.lo.x + (i + 0.5) / s * (b.hi.x - b.lo.x),
                       b.lo.y + (j + 0.5) / s * (b.hi.y - b.lo.y),
                       dimension == 3 ? b.lo.z + (k + 0.5) / s * (b.hi.z - b.lo.z) : 0.0};
          const MaterialId m = shape(p);
          ++count[m];
          ++sub[(i / per_subcell) +
                d * ((j / per_subcell) + d * (dimension == 3 ? k / per_subcell : 0))][m];
        }
    int present = 0;
    for (int m = 0; m < materials; ++m)
      if (count[m] > 0) {
        ++present;
        fractions[cell].push_back({m, double(count[m]) / double(s * s * sz)});
      }
    if (present == 1) {
      c.seed.cell_material[cell] = fractions[cell][0].material;
      continue;
    }
    c.seed.stage[cell] = SeedStage::discrete;
    c.seed.subcell_offset[cell] = std::int64_t(c.seed.subcell_labels.size());
    for (const auto& votes : sub)
      c.seed.subcell_labels.push_back(
          MaterialId(std::max_element(votes.begin(), votes.end()) - votes.begin()));
  }
  c.problem.fractions = Fractions::from_cells(std::move(fractions));
  return c;
}

// The same on the unit square or cube with `cells` cells per axis.
Case sampled_case(int dimension, int cells, int materials, const Shape& shape) {
  const CellCoord n{cells, cells, dimension == 3 ? cells : 1};
  const double h = 1.0 / cells;
  return sampled_case(make_uniform_grid(dimension, n, {0, 0, 0}, {h, h, h}), materials, shape);
}

MaterialId disc(const Vec3& p) {
  return (p.x - 0.5) * (p.x - 0.5) + (p.y - 0.47) * (p.y - 0.47) < 0.3 * 0.3 ? 1 : 0;
}

// A disc cut in two by a vertical line: outside 0, left 1, right 2 (two triple points).
MaterialId split_disc(const Vec3& p) {
  if (disc(p) == 0) return 0;
  return p.x < 0.53 ? 1 : 2;
}

MaterialId ball(const Vec3& p) {
  const Vec3 d = p - Vec3{0.5, 0.48, 0.52};
  return dot(d, d) < 0.3 * 0.3 ? 1 : 0;
}

TEST(ActiveInterface, IncrementalVolumesEqualTheMetric2D) {
  const Case c = sampled_case(2, 8, 3, split_disc);
  ActiveInterface interface(c.problem, seed_mesh(c.seed));
  EXPECT_LT(largest_volume_difference(c.problem, interface), 1e-12);
  for (int i = 0; i < 6; ++i) interface.sweep(0.5, 0.75);
  EXPECT_GT(interface.coarsen(), 0);
  interface.subdivide();
  for (int i = 0; i < 4; ++i) interface.sweep(0.5, 0.75);
  EXPECT_LT(largest_volume_difference(c.problem, interface), 1e-9);
  EXPECT_EQ(score(c.problem, interface.mesh()).open_edges, 0);
}

TEST(ActiveInterface, IncrementalVolumesEqualTheMetric3D) {
  const Case c = sampled_case(3, 5, 2, ball);
  ActiveInterface interface(c.problem, seed_mesh(c.seed));
  for (int i = 0; i < 3; ++i) interface.sweep(0.5, 0.75);
  const std::size_t before = interface.mesh().points.size();
  EXPECT_GT(interface.coarsen(), 0);
  EXPECT_LT(interface.mesh().points.size(), before);
  for (int i = 0; i < 3; ++i) interface.sweep(0.5, 0.75);
  EXPECT_LT(largest_volume_difference(c.problem, interface), 1e-9);
  EXPECT_EQ(score(c.problem, interface.mesh()).open_edges, 0);
}

TEST(ActiveInterface, ErrorFallsAndTheMeshStaysClosed2D) {
  const Case c = sampled_case(2, 10, 3, split_disc);
  const Reconstruction start = seed_mesh(c.seed);
  const double e0 = score(c.problem, start).e_mixed;
  ActiveInterfaceOptions options;
  options.max_sweeps = 150;
  const ActiveInterfaceResult r = evolve_active_interface(c.problem, start, options);
  const Score s = score(c.problem, r.mesh);
  EXPECT_LT(s.e_mixed, e0 / 4);
  EXPECT_LT(s.e_mixed, 0.01);
  EXPECT_EQ(s.open_edges, 0);
  EXPECT_LT(s.partition_defect, 1e-9);
  EXPECT_LT(mean_normal_angle(r.mesh), mean_normal_angle(start));
  ASSERT_FALSE(r.trace.empty());
  EXPECT_NEAR(r.trace.back().error, s.e_mixed, 1e-9);
}

// Every interface face of the disc must keep the outside (0) on the side its normal points to
// when that is its front: an inverted face would point inwards.
TEST(ActiveInterface, FacesKeepTheirOrientation2D) {
  const Case c = sampled_case(2, 10, 2, disc);
  ActiveInterfaceOptions options;
  options.max_sweeps = 100;
  const Reconstruction out = evolve_active_interface(c.problem, seed_mesh(c.seed), options).mesh;
  int checked = 0;
  for (const Face& f : out.faces) {
    if (f.front < 0 || f.back < 0) continue;
    const Vec3 p = out.points[f.vertex[0]], q = out.points[f.vertex[1]];
    const Vec3 normal{q.y - p.y, p.x - q.x, 0};
    const Vec3 outward = 0.5 * (p + q) - Vec3{0.5, 0.47, 0};
    EXPECT_EQ(dot(normal, outward) > 0, f.front == 0);
    ++checked;
  }
  EXPECT_GT(checked, 20);
}

TEST(ActiveInterface, ErrorFallsAndTheMeshStaysClosed3D) {
  const Problem problem = generate_case("sphere-box", {.resolution = 8});
  const Reconstruction start = seed_mesh(seed(problem));
  const double e0 = score(problem, start).e_mixed;
  ActiveInterfaceOptions options;
  options.max_sweeps = 60;
  const ActiveInterfaceResult r = evolve_active_interface(problem, start, options);
  const Score s = score(problem, r.mesh);
  EXPECT_LT(s.e_mixed, e0 / 10);
  EXPECT_LT(s.e_mixed, 0.01);
  EXPECT_EQ(s.open_edges, 0);
  EXPECT_LT(s.partition_defect, 1e-9);
}

// Every interface face of the ball must keep the outside (0) on its front side iff its normal
// points away from the centre: an inverted face would point inwards.
TEST(ActiveInterface, FacesKeepTheirOrientation3D) {
  const Case c = sampled_case(3, 6, 2, ball);
  ActiveInterfaceOptions options;
  options.max_sweeps = 30;
  const ActiveInterfaceResult r = evolve_active_interface(c.problem, seed_mesh(c.seed), options);
  EXPECT_EQ(score(c.problem, r.mesh).open_edges, 0);
  for (const Face& f : r.mesh.faces) {
    if (f.front < 0 || f.back < 0) continue;
    const Vec3 a = r.mesh.points[f.vertex[0]], b = r.mesh.points[f.vertex[1]],
               d = r.mesh.points[f.vertex[2]];
    const Vec3 outward = (1.0 / 3) * (a + b + d) - Vec3{0.5, 0.48, 0.52};
    EXPECT_EQ(dot(cross(b - a, d - a), outward) > 0, f.front == 0);
  }
}

// set_tau changes only the threshold of the passes to come: a change undone between passes
// leaves the sweeps (keyed by the sweep count) exactly as they were, and a finer tau kept makes
// the next pass split faces.
TEST(ActiveInterface, SetTauKeepsTheSweepsAndAppliesAtTheNextPass) {
  const Case c = sampled_case(3, 5, 2, ball);
  ActiveInterface unchanged(c.problem, seed_mesh(c.seed));
  ActiveInterface undone(c.problem, seed_mesh(c.seed));
  ActiveInterface finer(c.problem, seed_mesh(c.seed));
  for (int i = 0; i < 3; ++i) {
    unchanged.sweep(0.5, 0.75);
    undone.sweep(0.5, 0.75);
    finer.sweep(0.5, 0.75);
  }
  const double tau = unchanged.tau();
  // tau / 100 = 0.005 cell widths squared: below the seed's subcell triangles (1 / (2 D^2) = 0.02).
  undone.set_tau(tau / 100);
  undone.set_tau(tau);
  finer.set_tau(tau / 100);
  EXPECT_EQ(finer.tau(), tau / 100);
  EXPECT_EQ(finer.mesh().faces.size(), unchanged.mesh().faces.size());
  for (int i = 0; i < 2; ++i) {
    unchanged.sweep(0.5, 0.75);
    undone.sweep(0.5, 0.75);
    finer.sweep(0.5, 0.75);
  }
  EXPECT_EQ(undone.sweeps(), 5);
  EXPECT_EQ(finer.sweeps(), 5);
  ASSERT_EQ(undone.mesh().points.size(), unchanged.mesh().points.size());
  for (std::size_t v = 0; v < unchanged.mesh().points.size(); ++v) {
    EXPECT_EQ(undone.mesh().points[v], unchanged.mesh().points[v]) << "vertex " << v;
    EXPECT_EQ(finer.mesh().points[v], unchanged.mesh().points[v]) << "vertex " << v;
  }
  const int splits = unchanged.subdivide();
  EXPECT_EQ(undone.subdivide(), splits);
  EXPECT_GT(finer.subdivide(), splits + 10);
  EXPECT_LT(largest_volume_difference(c.problem, finer), 1e-9);
  EXPECT_THROW(finer.set_tau(0), UsageError);
  EXPECT_THROW(finer.set_tau(std::nan("")), UsageError);
}

// The faces of `r` with a material on both sides (the domain boundary left out).
Reconstruction interface_only(const Reconstruction& r) {
  Reconstruction out = r;
  std::erase_if(out.faces, [](const Face& f) { return f.front < 0 || f.back < 0; });
  return out;
}

// A 32^2 x 10 piece of heightfield at 256^2 x 10 (exact fractions), where the cells are three
// times as tall as wide and so are the seed's staircase risers. No face may end up overhanging
// (facing down into the ground), and the interface must be far smoother than the staircase.
TEST(ActiveInterface, FlatCellsGiveNoOverhangs) {
  const Problem heightfield = generate_case("heightfield", {.resolution = 256});
  const Problem problem =
      problem_block(heightfield, {96, 96, 0}, {128, 128, heightfield.grid.cells()[2]});
  // Exact fractions: every one is kept, so the seed and the evolution see the same ones.
  const Reconstruction start = seed_mesh(seed(problem, {.noise_floor = 0}));
  const ActiveInterfaceResult r = evolve_active_interface(problem, start);
  EXPECT_EQ(r.smoothing_sweeps, 30);  // aspect ratio about 3: 3 x 9, capped
  const MaterialId ground = 1;
  int overhanging = 0, interface_faces = 0;
  for (const Face& f : r.mesh.faces) {
    if (f.front < 0 || f.back < 0) continue;
    const Vec3 a = r.mesh.points[f.vertex[0]], b = r.mesh.points[f.vertex[1]],
               d = r.mesh.points[f.vertex[2]];
    const double up = cross(b - a, d - a).z * (f.front == ground ? -1 : 1);
    ++interface_faces;
    overhanging += up < 0;
  }
  EXPECT_GT(interface_faces, 1000);
  EXPECT_EQ(overhanging, 0);
  const double seed_angle = mean_normal_angle(interface_only(start)),
               angle = mean_normal_angle(interface_only(r.mesh));
  EXPECT_LT(angle, seed_angle / 5) << "seed " << seed_angle;
  const Score s = score(problem, r.mesh);
  EXPECT_LT(s.e_mixed, 1e-3);
  EXPECT_EQ(s.open_edges, 0);
}

TEST(ActiveInterface, RegrowthSharesAreShares) {
  const Case c = sampled_case(3, 4, 2, ball);
  for (const double share : {-0.1, 1.5, std::nan("")}) {
    ActiveInterfaceOptions options;
    options.regrow_share_3d = share;
    EXPECT_THROW(ActiveInterface a(c.problem, seed_mesh(c.seed), options), UsageError) << share;
    options = {};
    options.regrow_share_2d = share;
    EXPECT_THROW(ActiveInterface a(c.problem, seed_mesh(c.seed), options), UsageError) << share;
  }
}

TEST(ActiveInterface, SameResultForOneAndTwoThreads) {
  const Case c = sampled_case(3, 6, 2, ball);
  ActiveInterfaceOptions options;
  options.max_sweeps = 12;
  Reconstruction one, two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = evolve_active_interface(c.problem, seed_mesh(c.seed), options).mesh;
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = evolve_active_interface(c.problem, seed_mesh(c.seed), options).mesh;
  }
  ASSERT_EQ(one.points.size(), two.points.size());
  ASSERT_EQ(one.faces.size(), two.faces.size());
  bool identical = true;
  for (std::size_t i = 0; i < one.points.size(); ++i)
    identical = identical && one.points[i] == two.points[i];
  EXPECT_TRUE(identical);
  options.random_seed = 2;
  const Reconstruction other = evolve_active_interface(c.problem, seed_mesh(c.seed), options).mesh;
  bool differs = other.points.size() != one.points.size();
  for (std::size_t i = 0; !differs && i < one.points.size(); ++i)
    differs = !(one.points[i] == other.points[i]);
  EXPECT_TRUE(differs);
}

// Connected components of the interface faces (those with a material on both sides).
int interface_components(const Reconstruction& r) {
  std::vector<std::uint32_t> parent(r.points.size());
  for (std::uint32_t i = 0; i < parent.size(); ++i) parent[i] = i;
  const auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<char> used(r.points.size(), 0);
  for (const Face& f : r.faces) {
    if (f.front < 0 || f.back < 0) continue;
    const int n = r.dimension == 3 ? 3 : 2;
    for (int k = 0; k < n; ++k) used[f.vertex[k]] = 1;
    for (int k = 1; k < n; ++k) parent[find(f.vertex[k])] = find(f.vertex[0]);
  }
  int components = 0;
  for (std::uint32_t i = 0; i < parent.size(); ++i) components += used[i] && find(i) == i;
  return components;
}

// The paper's 2D results (section 6): the letter A in a 20^2 grid to 0.3924% with its hole and
// thin serifs, the four-material junction to 0.0043%.
TEST(ActiveInterfaceCases, LetterAKeepsItsHoleAndReachesThePapersError) {
  const Problem problem = generate_case("letter-a", {.resolution = 20});
  const Reconstruction start = seed_mesh(seed(problem));
  const ActiveInterfaceResult r = evolve_active_interface(problem, start);
  const Score s = score(problem, r.mesh);
  EXPECT_LT(s.e_mixed, 0.003924);
  EXPECT_EQ(s.open_edges, 0);
  EXPECT_EQ(interface_components(start), 2);  // the outline and the counter
  EXPECT_EQ(interface_components(r.mesh), 2);
  EXPECT_LT(mean_normal_angle(r.mesh), 0.5 * mean_normal_angle(start));
}

TEST(ActiveInterfaceCases, JunctionReachesThePapersError) {
  const Problem problem = generate_case("junction", {.resolution = 20});
  const Reconstruction start = seed_mesh(seed(problem));
  const ActiveInterfaceResult r = evolve_active_interface(problem, start);
  const Score s = score(problem, r.mesh);
  EXPECT_LT(s.e_mixed, 0.0001);
  EXPECT_EQ(s.open_edges, 0);
  EXPECT_LT(s.partition_defect, 1e-9);
  EXPECT_LT(mean_normal_angle(r.mesh), 0.5 * mean_normal_angle(start));
}

TEST(Subdivision, SplitsLongEdgesAndKeepsVolumes) {
  const Case c = sampled_case(3, 4, 2, ball);
  Reconstruction mesh = seed_mesh(c.seed);
  const RegionVolumes before = region_volumes(c.problem.grid, mesh);
  const std::size_t faces = mesh.faces.size();
  SubdivisionOptions options;
  options.max_face_size = 0.3 * 0.05 * 0.05 * 0.5;  // 0.3 of a subcell half-square
  EXPECT_GT(subdivide(mesh, options), 0);
  EXPECT_GE(mesh.faces.size(), 4 * faces);
  const RegionVolumes after = region_volumes(c.problem.grid, mesh);
  for (CellIndex cell = 0; cell < c.problem.grid.cell_count(); ++cell)
    for (MaterialId m = 0; m < 2; ++m) EXPECT_NEAR(before.of(cell, m), after.of(cell, m), 1e-15);
  EXPECT_EQ(score(c.problem, mesh).open_edges, 0);
}

TEST(InterfaceMesh, HoldsBoundaryVerticesAndSmoothsCurvesWithinThemselves) {
  // A 2x1 square domain split by the vertical segment x = 1: materials 0 | 1.
  Reconstruction m;
  m.dimension = 2;
  m.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {0, 1, 0}, {1, 0.5, 0}};
  const auto segment = [](std::uint32_t a, std::uint32_t b, MaterialId front, MaterialId back) {
    return Face{{a, b, b}, front, back};
  };
  // The boundary runs counter-clockwise, so its normals point out of the domain.
  m.faces = {segment(0, 1, -1, 0), segment(1, 2, -1, 1), segment(2, 3, -1, 1), segment(3, 4, -1, 1),
             segment(4, 5, -1, 0), segment(5, 0, -1, 0), segment(1, 6, 1, 0),  segment(6, 4, 1, 0)};
  const InterfaceMesh t = interface_mesh(m, Box{{0, 0, 0}, {2, 1, 1}});
  EXPECT_EQ(t.held_axes[0], 1 | 2 | 4);  // a corner
  EXPECT_EQ(t.held_axes[1], 2 | 4);      // on y = 0, free along x
  EXPECT_EQ(t.held_axes[6], 4);
  EXPECT_EQ(t.role[1], VertexRole::junction);
  EXPECT_EQ(t.role[6], VertexRole::interface);
  // Vertex 1 (interface meets the bottom edge) smooths along the bottom edge only.
  const auto s1 = t.smoothing[1];
  EXPECT_EQ(std::vector<std::uint32_t>(s1.begin(), s1.end()), (std::vector<std::uint32_t>{0, 2}));
  const auto s6 = t.smoothing[6];
  EXPECT_EQ(std::vector<std::uint32_t>(s6.begin(), s6.end()), (std::vector<std::uint32_t>{1, 4}));
}

}  // namespace
}  // namespace vamir::mesh
