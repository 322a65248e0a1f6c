// The seed interface mesh and the per-material region surfaces, on hand-built Seeds.
#include "vamir/topology/seed_mesh.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <random>
#include <set>
#include <tuple>
#include <vector>

#include "vamir/error.h"
#include "vamir/analysis/region_surfaces.h"
#include "vamir/metric/score.h"

using namespace vamir;
using namespace vamir::analysis;

namespace {

using Labeler = std::function<MaterialId(int gx, int gy, int gz)>;

// A Seed whose subcell at global subcell coordinates (gx, gy, gz) has the label `label` gives;
// a cell whose subcells all agree is stored pure.
Seed make_seed(const Grid& grid, int d, const Labeler& label) {
  Seed s;
  s.grid = grid;
  s.subdivisions = d;
  const int dz = grid.dimension == 3 ? d : 1;
  for (CellIndex c = 0; c < grid.cell_count(); ++c) {
    const CellCoord x = grid.coord(c);
    std::vector<MaterialId> labels;
    for (int sz = 0; sz < dz; ++sz)
      for (int sy = 0; sy < d; ++sy)
        for (int sx = 0; sx < d; ++sx)
          labels.push_back(label(x[0] * d + sx, x[1] * d + sy, x[2] * dz + sz));
    const bool pure =
        std::all_of(labels.begin(), labels.end(), [&](MaterialId m) { return m == labels[0]; });
    s.cell_material.push_back(pure ? labels[0] : -1);
    s.subcell_offset.push_back(pure ? -1 : std::int64_t(s.subcell_labels.size()));
    s.stage.push_back(pure ? SeedStage::pure : SeedStage::discrete);
    if (!pure) s.subcell_labels.insert(s.subcell_labels.end(), labels.begin(), labels.end());
  }
  return s;
}

Grid cube_grid(int n, int dimension = 3) {
  return make_uniform_grid(dimension, {n, n, dimension == 3 ? n : 1}, {0, 0, 0}, {1, 1, 1});
}

// Cells (given in cell coordinates) of material 1 in a background of material 0, D = 1.
Seed cells_seed(const Grid& grid, const std::set<CellCoord>& ones) {
  return make_seed(grid, 1, [&](int x, int y, int z) { return ones.count({x, y, z}) ? 1 : 0; });
}

// Lattice node coordinates of the test grids (the header's formula), per axis.
std::vector<double> lattice_axis(const std::vector<double>& x, int depth) {
  std::vector<double> node;
  for (std::size_t i = 0; i + 1 < x.size(); ++i)
    for (int s = 0; s < depth; ++s) node.push_back(x[i] + (x[i + 1] - x[i]) * s / depth);
  node.push_back(x.back());
  return node;
}

int nearest_node(const std::vector<double>& node, double x) {
  const auto it = std::lower_bound(node.begin(), node.end(), x);
  int i = int(it - node.begin());
  if (i == int(node.size()) || (i > 0 && x - node[i - 1] < node[i] - x)) --i;
  return i;
}

// The axes across a row of subcells along `axis` (in 2D the second is z, one subcell thick).
std::pair<int, int> row_axes(int axis, int dim) {
  if (dim == 2) return {1 - axis, 2};
  return {(axis + 1) % 3, (axis + 2) % 3};
}

// Walks every row of subcells along each axis from outside the domain, crossing the mesh's
// faces in order: the labels between crossings must be the Seed's labels, every crossing must
// leave the label it finds, and each row must end outside. This checks that the mesh partitions
// the domain exactly into the Seed's subcells, independently of any volume computation.
void expect_rays_recover_labels(const Seed& seed, const Reconstruction& r) {
  const int dim = seed.grid.dimension, d = seed.subdivisions;
  const CellCoord depth{d, d, dim == 3 ? d : 1};
  std::array<std::vector<double>, 3> node;
  CellCoord n{};
  for (int a = 0; a < 3; ++a) {
    node[a] = lattice_axis(seed.grid.nodes[a], depth[a]);
    n[a] = int(node[a].size()) - 1;
  }
  const auto label = [&](const CellCoord& g) {
    CellCoord cell{}, sub{};
    for (int a = 0; a < 3; ++a) {
      cell[a] = g[a] / depth[a];
      sub[a] = g[a] % depth[a];
    }
    return seed.label(seed.grid.index(cell), sub[0], sub[1], sub[2]);
  };
  // (axis, row b, row c) -> plane -> (from, to) crossing in the +axis direction.
  std::map<std::tuple<int, int, int>, std::map<int, std::pair<MaterialId, MaterialId>>> rows;
  const int corners = dim == 3 ? 3 : 2;
  for (const Face& f : r.faces) {
    CellCoord lo{1 << 30, 1 << 30, 1 << 30}, hi{-1, -1, -1};
    for (int i = 0; i < corners; ++i) {
      const Vec3& p = r.points[f.vertex[i]];
      for (int a = 0; a < dim; ++a) {
        const int g = nearest_node(node[a], p[a]);
        ASSERT_EQ(node[a][g], p[a]) << "a vertex off the lattice";
        lo[a] = std::min(lo[a], g);
        hi[a] = std::max(hi[a], g);
      }
    }
    int axis = -1;
    for (int a = 0; a < dim; ++a)
      if (lo[a] == hi[a]) axis = a;
    ASSERT_GE(axis, 0) << "a face not perpendicular to an axis";
    const auto [b, c] = row_axes(axis, dim);
    for (int a : {b, c}) {
      if (a < dim) {
        ASSERT_EQ(hi[a] - lo[a], 1) << "a face larger than a subcell face";
      }
    }
    Vec3 normal;
    const Vec3 p = r.points[f.vertex[0]], q = r.points[f.vertex[1]];
    if (dim == 3)
      normal = cross(q - p, r.points[f.vertex[2]] - p);
    else
      normal = {q.y - p.y, p.x - q.x, 0};
    const auto crossing =
        normal[axis] > 0 ? std::make_pair(f.back, f.front) : std::make_pair(f.front, f.back);
    auto& row = rows[{axis, lo[b], c < dim ? lo[c] : 0}];
    const auto [it, inserted] = row.insert({lo[axis], crossing});
    if (!inserted) {
      ASSERT_EQ(it->second, crossing) << "two faces disagree at one place";
    }
  }
  for (int axis = 0; axis < dim; ++axis) {
    const auto [b, c] = row_axes(axis, dim);
    for (int rb = 0; rb < n[b]; ++rb) {
      for (int rc = 0; rc < n[c]; ++rc) {
        const auto found = rows.find({axis, rb, rc});
        const std::map<int, std::pair<MaterialId, MaterialId>> none;
        const auto& row = found == rows.end() ? none : found->second;
        MaterialId current = outside_material;
        for (int g = 0; g <= n[axis]; ++g) {
          const auto x = row.find(g);
          if (x != row.end()) {
            ASSERT_EQ(x->second.first, current) << "axis " << axis << " plane " << g;
            current = x->second.second;
          }
          CellCoord at{};
          at[axis] = g;
          at[b] = rb;
          at[c] = rc;
          const MaterialId expected = g < n[axis] ? label(at) : outside_material;
          ASSERT_EQ(current, expected) << "axis " << axis << " subcell " << g;
        }
      }
    }
  }
}

// For every material, each edge (3D) or vertex (2D) of its outward-oriented faces is entered
// as often as it is left: no cracks, no T-junctions, consistent orientation.
void expect_closed(const Reconstruction& r, int materials) {
  for (MaterialId m = 0; m < materials; ++m) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> balance;
    for (const Face& f : r.faces) {
      ASSERT_NE(f.front, f.back);
      if (f.front != m && f.back != m) continue;
      const int sign = f.back == m ? 1 : -1;
      if (r.dimension == 3) {
        for (int i = 0; i < 3; ++i) {
          const std::uint32_t u = f.vertex[i], v = f.vertex[(i + 1) % 3];
          balance[{std::min(u, v), std::max(u, v)}] += u < v ? sign : -sign;
        }
      } else {
        balance[{f.vertex[0], 0}] += sign;
        balance[{f.vertex[1], 0}] -= sign;
      }
    }
    for (const auto& [edge, b] : balance)
      ASSERT_EQ(b, 0) << "material " << m << " edge " << edge.first << "-" << edge.second;
  }
}

// The exact volume (area in 2D) of material m's subcells.
double subcell_volume(const Seed& seed, MaterialId m) {
  const int dim = seed.grid.dimension, d = seed.subdivisions;
  const CellCoord depth{d, d, dim == 3 ? d : 1};
  std::array<std::vector<double>, 3> node;
  for (int a = 0; a < 3; ++a) node[a] = lattice_axis(seed.grid.nodes[a], depth[a]);
  long double v = 0;
  for (CellIndex c = 0; c < seed.grid.cell_count(); ++c) {
    const CellCoord x = seed.grid.coord(c);
    for (int sz = 0; sz < depth[2]; ++sz)
      for (int sy = 0; sy < d; ++sy)
        for (int sx = 0; sx < d; ++sx) {
          if (seed.label(c, sx, sy, sz) != m) continue;
          const int gx = x[0] * d + sx, gy = x[1] * d + sy, gz = x[2] * depth[2] + sz;
          const double h = dim == 3 ? node[2][gz + 1] - node[2][gz] : 1.0;
          v += (node[0][gx + 1] - node[0][gx]) * (node[1][gy + 1] - node[1][gy]) * h;
        }
  }
  return double(v);
}

// The problem whose fractions are the Seed's: subcell counts / D^dim in every cell.
Problem seed_problem(const Seed& seed, int materials) {
  Problem p;
  p.grid = seed.grid;
  for (int m = 0; m < materials; ++m) p.materials.push_back("m" + std::to_string(m));
  const int dz = seed.grid.dimension == 3 ? seed.subdivisions : 1;
  const double per_cell = seed.subcells_per_cell();
  p.fractions = Fractions::from_dense(seed.grid.cell_count(), materials, [&](CellIndex c, int m) {
    int count = 0;
    for (int z = 0; z < dz; ++z)
      for (int y = 0; y < seed.subdivisions; ++y)
        for (int x = 0; x < seed.subdivisions; ++x) count += seed.label(c, x, y, z) == m;
    return count / per_cell;
  });
  return p;
}

// The metric on the seed mesh: in every cell each material's volume is its subcell count / D^dim
// times the cell volume, the regions are closed and partition every cell.
void expect_metric_exact(const Seed& seed, const Reconstruction& r, int materials) {
  const Problem p = seed_problem(seed, materials);
  const RegionVolumes volumes = region_volumes(p.grid, r);
  for (CellIndex c = 0; c < p.grid.cell_count(); ++c) {
    const double v = p.grid.cell_volume(c);
    for (MaterialId m = 0; m < materials; ++m)
      ASSERT_NEAR(volumes.of(c, m), p.fractions.of(c, m) * v, 1e-12 * v)
          << "cell " << c << " material " << m;
  }
  const Score sc = score(p, r, volumes);
  EXPECT_EQ(sc.open_edges, 0);
  EXPECT_LT(sc.partition_defect, 1e-12);
  EXPECT_LT(sc.e_max, 1e-12);
}

int open_halfedges(const SurfaceMesh& mesh) {
  int open = 0;
  for (auto h : mesh.halfedges())
    if (mesh.is_boundary(h)) ++open;
  return open;
}

int mesh_components(const SurfaceMesh& mesh) {
  std::vector<int> seen(mesh.n_faces(), 0);
  int components = 0;
  for (auto start : mesh.faces()) {
    if (seen[start.idx()]) continue;
    ++components;
    std::vector<SurfaceMesh::FaceHandle> stack{start};
    seen[start.idx()] = 1;
    while (!stack.empty()) {
      const auto f = stack.back();
      stack.pop_back();
      for (auto g : mesh.ff_range(f))
        if (!seen[g.idx()]) {
          seen[g.idx()] = 1;
          stack.push_back(g);
        }
    }
  }
  return components;
}

double mesh_volume(const SurfaceMesh& mesh) {
  double v = 0;
  for (auto f : mesh.faces()) {
    std::vector<OpenMesh::Vec3d> p;
    for (auto x : mesh.fv_range(f)) p.push_back(mesh.point(x));
    v += OpenMesh::dot(p[0], OpenMesh::cross(p[1], p[2])) / 6.0;
  }
  return v;
}

int euler_characteristic(const SurfaceMesh& mesh) {
  return int(mesh.n_vertices()) - int(mesh.n_edges()) + int(mesh.n_faces());
}

bool all_vertices_manifold(const SurfaceMesh& mesh) {
  for (auto v : mesh.vertices())
    if (!mesh.is_manifold(v)) return false;
  return true;
}

struct Expected {
  int surfaces;
  int solids;
  int euler;
};

// region_surface and region_components of material m against closed-form figures.
void expect_region(const Seed& seed, const Reconstruction& r, MaterialId m, Expected e) {
  const double volume = subcell_volume(seed, m);
  const RegionComponents c = region_components(r, m);
  EXPECT_EQ(c.open_sides, 0);
  EXPECT_EQ(c.surface_components, e.surfaces) << "material " << m;
  EXPECT_EQ(c.solid_components, e.solids) << "material " << m;
  EXPECT_NEAR(c.volume, volume, 1e-12 * std::max(1.0, volume));
  if (r.dimension != 3) return;
  const SurfaceMesh s = region_surface(r, m);
  EXPECT_EQ(open_halfedges(s), 0) << "material " << m;
  EXPECT_TRUE(all_vertices_manifold(s));
  EXPECT_EQ(mesh_components(s), e.surfaces) << "material " << m;
  EXPECT_EQ(euler_characteristic(s), e.euler) << "material " << m;
  EXPECT_NEAR(mesh_volume(s), volume, 1e-12 * std::max(1.0, volume));
}

// Labels of the subcells of a sphere of radius `radius` (subcell units) centred in the domain.
Labeler sphere(int subcells, double radius) {
  return [=](int x, int y, int z) {
    const double c = 0.5 * subcells;
    const double dx = x + 0.5 - c, dy = y + 0.5 - c, dz = z + 0.5 - c;
    return MaterialId(dx * dx + dy * dy + dz * dz < radius * radius ? 1 : 0);
  };
}

std::map<std::pair<MaterialId, MaterialId>, int> face_pairs(const Reconstruction& r) {
  std::map<std::pair<MaterialId, MaterialId>, int> count;
  for (const Face& f : r.faces) ++count[{std::min(f.front, f.back), std::max(f.front, f.back)}];
  return count;
}

}  // namespace

class PureBlock : public testing::TestWithParam<int> {};

// A 3 x 3 x 3 grid of material 0 with the centre cell of material 1: the domain boundary's
// 6 (3D)^2 squares and the block's 6 D^2 squares, two triangles each; the vertices are the lattice
// nodes on the two cube surfaces, (n+1)^3 - (n-1)^3 for n = 3D and n = D.
TEST_P(PureBlock, FaceAndVertexCountsInClosedForm) {
  const int d = GetParam();
  const Seed s = cells_seed(cube_grid(3), {{1, 1, 1}});
  Seed refined = make_seed(s.grid, d, [&](int x, int y, int z) {
    return s.cell_material[s.grid.index({x / d, y / d, z / d})];
  });
  const Reconstruction r = seed_mesh(refined);
  const auto surface_nodes = [](int n) {
    return (n + 1) * (n + 1) * (n + 1) - (n - 1) * (n - 1) * (n - 1);
  };
  EXPECT_EQ(r.dimension, 3);
  EXPECT_EQ(r.faces.size(), std::size_t(12 * 9 * d * d + 12 * d * d));
  EXPECT_EQ(r.points.size(), std::size_t(surface_nodes(3 * d) + surface_nodes(d)));
  const auto pairs = face_pairs(r);
  EXPECT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs.at({-1, 0}), 12 * 9 * d * d);
  EXPECT_EQ(pairs.at({0, 1}), 12 * d * d);
  expect_rays_recover_labels(refined, r);
  expect_closed(r, 2);
  expect_metric_exact(refined, r, 2);
  expect_region(refined, r, 0, {2, 1, 4});
  expect_region(refined, r, 1, {1, 1, 2});
}

INSTANTIATE_TEST_SUITE_P(SeedMesh, PureBlock, testing::Values(1, 2, 3, 5));

TEST(SeedMesh, PureDomainHasOnlyItsBoundary) {
  const Seed s = make_seed(cube_grid(4), 2, [](int, int, int) { return 3; });
  const Reconstruction r = seed_mesh(s);
  EXPECT_EQ(r.faces.size(), std::size_t(6 * 8 * 8 * 2));
  for (const Face& f : r.faces) EXPECT_EQ(std::min(f.front, f.back), outside_material);
  expect_closed(r, 4);
}

TEST(SeedMesh, Pure2DBlockSegmentsInClosedForm) {
  const int d = 2;
  const Seed s = make_seed(cube_grid(3, 2), d, [&](int x, int y, int) {
    return MaterialId(x / d == 1 && y / d == 1 ? 1 : 0);
  });
  const Reconstruction r = seed_mesh(s);
  EXPECT_EQ(r.dimension, 2);
  EXPECT_EQ(r.faces.size(), std::size_t(4 * 3 * d + 4 * d));
  EXPECT_EQ(r.points.size(), std::size_t(4 * 3 * d + 4 * d));
  for (const Face& f : r.faces) EXPECT_EQ(f.vertex[2], f.vertex[1]);
  for (const Vec3& p : r.points) EXPECT_EQ(p.z, 0.0);
  expect_rays_recover_labels(s, r);
  expect_closed(r, 2);
  expect_metric_exact(s, r, 2);
  expect_region(s, r, 0, {2, 1, 0});
  expect_region(s, r, 1, {1, 1, 0});
}

// Lower faces point their normal along +axis at the subcell above: front is the upper label.
TEST(SeedMesh, OrientationFollowsTheAxes) {
  const Seed s = make_seed(make_uniform_grid(3, {1, 1, 2}, {0, 0, 0}, {1, 1, 1}), 1,
                           [](int, int, int z) { return MaterialId(z); });
  const Reconstruction r = seed_mesh(s);
  int between = 0;
  for (const Face& f : r.faces) {
    const Vec3 p = r.points[f.vertex[0]];
    const Vec3 n = cross(r.points[f.vertex[1]] - p, r.points[f.vertex[2]] - p);
    if (f.front == 1 && f.back == 0) {
      ++between;
      EXPECT_EQ(p.z, 1.0);
      EXPECT_GT(n.z, 0.0);
    }
  }
  EXPECT_EQ(between, 2);
}

// A subcell checkerboard (two squares of material 1 touching at a corner) and a point where four
// materials meet, in 2D.
TEST(SeedMesh, Checkerboard2DAndFourMaterialPoint) {
  const int d = 2;
  const Seed s = make_seed(cube_grid(3, 2), d, [](int x, int y, int) {
    if (x / 2 == 1 && y / 2 == 1) return MaterialId(x % 2 == y % 2 ? 1 : 0);     // checkerboard
    if (x / 2 == 2 && y / 2 == 0) return MaterialId(1 + (x % 2) + 2 * (y % 2));  // 4 materials
    return MaterialId(0);
  });
  const Reconstruction r = seed_mesh(s);
  expect_rays_recover_labels(s, r);
  expect_closed(r, 5);
  expect_metric_exact(s, r, 5);
  // Material 1: the checkerboard's two squares (apart after the split) and the corner square.
  expect_region(s, r, 1, {3, 3, 0});
  // Material 0: the domain's outline and one loop around both checkerboard squares.
  expect_region(s, r, 0, {2, 1, 0});
  for (MaterialId m : {2, 3, 4}) expect_region(s, r, m, {1, 1, 0});
}

// Three materials along the edges of a cell: x < 1/2 material 1, x > 1/2 split in y between 2
// and the background 0; plus a 3D checkerboard of subcells in another cell.
TEST(SeedMesh, ThreeMaterialEdgesAndCheckerboard3D) {
  const int d = 2;
  const Seed s = make_seed(cube_grid(3), d, [](int x, int y, int z) {
    if (x / 2 == 1 && y / 2 == 1 && z / 2 == 1)
      return MaterialId(x % 2 == 0 ? 1 : (y % 2 == 0 ? 2 : 0));
    if (x / 2 == 0 && y / 2 == 0 && z / 2 == 0) return MaterialId(((x + y + z) % 2 == 0) ? 3 : 0);
    return MaterialId(0);
  });
  const Reconstruction r = seed_mesh(s);
  expect_rays_recover_labels(s, r);
  expect_closed(r, 4);
  expect_metric_exact(s, r, 4);
  expect_region(s, r, 1, {1, 1, 2});
  expect_region(s, r, 2, {1, 1, 2});
  // Four subcubes touching only at edges and a corner: four separate cubes.
  expect_region(s, r, 3, {4, 4, 8});
  const auto pairs = face_pairs(r);
  EXPECT_EQ(pairs.at({1, 2}), 4);  // the two subcell squares between 1 and 2
}

TEST(RegionSurface, TwoSeparateBlocks) {
  const Seed s = cells_seed(cube_grid(5), {{1, 1, 1}, {3, 3, 3}});
  const Reconstruction r = seed_mesh(s);
  expect_region(s, r, 1, {2, 2, 4});
  expect_region(s, r, 0, {3, 1, 6});
}

// A cube of material 0 with a cavity of material 1: 2 surfaces, 1 solid for material 0.
TEST(RegionSurface, CubeWithCavity) {
  const Seed s = cells_seed(cube_grid(3), {{1, 1, 1}});
  const Reconstruction r = seed_mesh(s);
  expect_region(s, r, 0, {2, 1, 4});
  expect_region(s, r, 1, {1, 1, 2});
}

// Two blocks sharing only an edge: split into two cubes. The background's two sheets along that
// edge share both end vertices (midpoints split them), its inner surface is one sphere.
TEST(RegionSurface, BlocksTouchingAlongAnEdge) {
  const Seed s = cells_seed(cube_grid(4), {{1, 1, 1}, {2, 2, 1}});
  const Reconstruction r = seed_mesh(s);
  expect_closed(r, 2);
  expect_region(s, r, 1, {2, 2, 4});
  expect_region(s, r, 0, {2, 1, 4});
  const auto pairs = face_pairs(r);
  EXPECT_EQ(region_surface(r, 1).n_faces(), std::size_t(pairs.at({0, 1})));
  EXPECT_EQ(region_surface(r, 0).n_faces(), std::size_t(pairs.at({0, 1}) + pairs.at({-1, 0}) + 4));
}

// Two blocks sharing only a corner: the corner vertex is split for both materials, so the
// background's inner surface is two spheres, each around one block.
TEST(RegionSurface, BlocksTouchingAtACorner) {
  const Seed s = cells_seed(cube_grid(4), {{1, 1, 1}, {2, 2, 2}});
  const Reconstruction r = seed_mesh(s);
  expect_closed(r, 2);
  expect_region(s, r, 1, {2, 2, 4});
  expect_region(s, r, 0, {3, 1, 6});
}

// Two slabs joined by two diagonal columns that touch along an edge: for material 1 a solid torus
// whose two sheets along that edge share both end vertices, so the edge is split at a midpoint
// per sheet. Each material is resolved on its own: the background's sheets there are apart at
// both ends, so for it the columns are joined and its inner surface is a sphere.
TEST(RegionSurface, PinchedEdgeJoinedAtBothEnds) {
  std::set<CellCoord> ones;
  for (int x = 1; x <= 2; ++x)
    for (int y = 1; y <= 2; ++y) {
      ones.insert({x, y, 1});
      ones.insert({x, y, 3});
    }
  ones.insert({1, 1, 2});
  ones.insert({2, 2, 2});
  const Seed s = cells_seed(make_uniform_grid(3, {4, 4, 5}, {0, 0, 0}, {1, 1, 1}), ones);
  const Reconstruction r = seed_mesh(s);
  expect_closed(r, 2);
  expect_region(s, r, 1, {1, 1, 0});
  expect_region(s, r, 0, {2, 1, 4});
  // The four triangles on the pinched edge are split in two for material 1, not for 0.
  const auto pairs = face_pairs(r);
  EXPECT_EQ(region_surface(r, 1).n_faces(), std::size_t(pairs.at({0, 1}) + 4));
  EXPECT_EQ(region_surface(r, 0).n_faces(), std::size_t(pairs.at({0, 1}) + pairs.at({-1, 0})));
}

// Random labels: every material's surface is a closed 2-manifold enclosing its subcells.
TEST(RegionSurface, RandomLabelsGiveClosedManifolds) {
  for (unsigned trial = 0; trial < 24; ++trial) {
    std::mt19937 random(trial);
    const int d = 1 + trial % 4, n = 3, materials = 2 + trial % 3;
    std::vector<MaterialId> pure(n * n * n);
    for (auto& m : pure) m = random() % 2 ? MaterialId(random() % materials) : -1;
    std::vector<MaterialId> labels(std::size_t(n * d) * n * d * n * d);
    for (auto& m : labels) m = MaterialId(random() % materials);
    const Seed s = make_seed(cube_grid(n), d, [&](int x, int y, int z) {
      const MaterialId p = pure[x / d + n * (y / d + n * (z / d))];
      return p >= 0 ? p : labels[x + n * d * (y + n * d * z)];
    });
    const Reconstruction r = seed_mesh(s);
    expect_rays_recover_labels(s, r);
    expect_closed(r, materials);
    expect_metric_exact(s, r, materials);
    for (MaterialId m = 0; m < materials; ++m) {
      const RegionComponents c = region_components(r, m);
      const SurfaceMesh surface = region_surface(r, m);
      EXPECT_EQ(c.open_sides, 0);
      EXPECT_EQ(open_halfedges(surface), 0);
      EXPECT_TRUE(all_vertices_manifold(surface));
      EXPECT_EQ(mesh_components(surface), c.surface_components);
      EXPECT_EQ(euler_characteristic(surface) % 2, 0);
      EXPECT_NEAR(mesh_volume(surface), subcell_volume(s, m), 1e-12 * 27);
      EXPECT_NEAR(c.volume, subcell_volume(s, m), 1e-12 * 27);
    }
  }
}

TEST(SeedMesh, NonUniformGrids) {
  const Grid g3 =
      make_grid(3, {{{0, 0.1, 0.35, 1}, {-2, -1.5, 0.25}, {3, 3.5, 4.75, 5, 7}}}, "test");
  const Seed s3 = make_seed(g3, 3, [](int x, int y, int z) {
    return MaterialId((x * 7 + y * 3 + z) % 5 < 2 ? 1 : (x + z) % 3 == 0 ? 2 : 0);
  });
  const Reconstruction r3 = seed_mesh(s3);
  expect_rays_recover_labels(s3, r3);
  expect_closed(r3, 3);
  expect_metric_exact(s3, r3, 3);
  for (MaterialId m = 0; m < 3; ++m) {
    EXPECT_NEAR(region_components(r3, m).volume, subcell_volume(s3, m), 1e-12 * 20);
    EXPECT_NEAR(mesh_volume(region_surface(r3, m)), subcell_volume(s3, m), 1e-12 * 20);
  }
  // A lattice node inside a cell: x_1 + 2/3 (x_2 - x_1) on x, the grid's node on y and z.
  const double x = 0.1 + (0.35 - 0.1) * 2 / 3;
  EXPECT_TRUE(std::any_of(r3.points.begin(), r3.points.end(), [&](const Vec3& p) {
    return p == Vec3{x, -1.5, 3.5};
  }));

  const Grid g2 = make_grid(2, {{{0, 1, 1.5, 4}, {0, 0.25, 2}, {}}}, "test");
  const Seed s2 =
      make_seed(g2, 4, [](int x, int y, int) { return MaterialId((x + 2 * y) % 3 == 0 ? 1 : 0); });
  const Reconstruction r2 = seed_mesh(s2);
  expect_rays_recover_labels(s2, r2);
  expect_closed(r2, 2);
  expect_metric_exact(s2, r2, 2);
  for (MaterialId m = 0; m < 2; ++m)
    EXPECT_NEAR(region_components(r2, m).volume, subcell_volume(s2, m), 1e-12 * 8);
}

TEST(SeedMesh, SameResultOnOneThread) {
  const Seed s = make_seed(cube_grid(12), 5, sphere(60, 21.3));
  const Reconstruction many = seed_mesh(s);
  Reconstruction one;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = seed_mesh(s);
  }
  ASSERT_EQ(many.points.size(), one.points.size());
  ASSERT_EQ(many.faces.size(), one.faces.size());
  EXPECT_TRUE(many.points == one.points);
  for (std::size_t f = 0; f < many.faces.size(); ++f) {
    ASSERT_EQ(many.faces[f].vertex, one.faces[f].vertex);
    ASSERT_EQ(many.faces[f].front, one.faces[f].front);
    ASSERT_EQ(many.faces[f].back, one.faces[f].back);
  }
}

TEST(SeedMesh, SphereSeedIsClosedWithExactVolumes) {
  const int n = 16, d = 5;
  const Seed s = make_seed(cube_grid(n), d, sphere(n * d, 0.35 * n * d));
  const Reconstruction r = seed_mesh(s);
  expect_closed(r, 2);
  expect_metric_exact(s, r, 2);
  expect_region(s, r, 1, {1, 1, 2});
  expect_region(s, r, 0, {2, 1, 4});
}

TEST(SeedMesh, RejectsInconsistentSeeds) {
  const Seed good = cells_seed(cube_grid(2), {{0, 0, 0}});
  Seed s = good;
  s.subdivisions = 0;
  EXPECT_THROW(seed_mesh(s), UsageError);
  s = good;
  s.cell_material.pop_back();
  EXPECT_THROW(seed_mesh(s), UsageError);
  s = good;
  s.cell_material[0] = -1;
  EXPECT_THROW(seed_mesh(s), UsageError);
  s = make_seed(cube_grid(2), 2, [](int x, int, int) { return MaterialId(x % 2); });
  s.subcell_labels[3] = -4;
  EXPECT_THROW(seed_mesh(s), UsageError);
  s.subcell_labels.pop_back();
  EXPECT_THROW(seed_mesh(s), UsageError);
}

TEST(RegionSurface, RejectsOpenRegionsAnd2D) {
  const Seed s = cells_seed(cube_grid(3), {{1, 1, 1}});
  Reconstruction r = seed_mesh(s);
  EXPECT_THROW(region_surface(r, -1), UsageError);
  const auto it = std::find_if(r.faces.begin(), r.faces.end(),
                               [](const Face& f) { return f.front == 1 || f.back == 1; });
  r.faces.erase(it);
  EXPECT_THROW(region_surface(r, 1), InputError);
  EXPECT_EQ(region_components(r, 1).open_sides, 3);
  const Seed flat = make_seed(cube_grid(2, 2), 1, [](int, int, int) { return 0; });
  EXPECT_THROW(region_surface(seed_mesh(flat), 0), UsageError);
}

TEST(RegionSurface, WritesPlyObjStl) {
  const Seed s = make_seed(make_grid(3, {{{0, 0.3, 1}, {0, 1}, {0, 0.5, 1}}}, "test"), 2,
                           [](int x, int y, int z) { return MaterialId(x + y + z < 3 ? 1 : 0); });
  const SurfaceMesh surface = region_surface(seed_mesh(s), 1);
  const auto dir = std::filesystem::temp_directory_path() / "vamir_region_surface_test";
  std::filesystem::create_directories(dir);
  for (const char* name : {"a.ply", "b.obj", "c.stl", "d.PLY"}) {
    for (SurfaceEncoding e : {SurfaceEncoding::binary, SurfaceEncoding::ascii}) {
      const std::string path = (dir / name).string();
      write_region_surface(surface, path, {e});
      SurfaceMesh back;
      ASSERT_TRUE(OpenMesh::IO::read_mesh(back, path)) << path;
      EXPECT_EQ(back.n_faces(), surface.n_faces()) << path;
      EXPECT_NEAR(mesh_volume(back), mesh_volume(surface), 1e-6) << path;
      if (std::string(name) != "c.stl") {
        EXPECT_EQ(back.n_vertices(), surface.n_vertices()) << path;
      }
    }
  }
  EXPECT_THROW(write_region_surface(surface, (dir / "e.off").string()), UsageError);
  EXPECT_THROW(write_region_surface(surface, (dir / "missing" / "f.ply").string()), InputError);
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 4u);
  std::filesystem::remove_all(dir);
}
