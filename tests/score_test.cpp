// The metric: exact region volumes from faces alone, and the figures derived from them, checked
// against closed forms and against the independent path of clipped tetrahedra.
#include "vamir/metric/score.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <random>

#include "vamir/geometry/clip.h"
#include "vamir/error.h"

using namespace vamir;

namespace {

double pos(double x) { return x > 0 ? x : 0; }

double box_overlap(const Box& a, const Box& b, int dimension = 3) {
  double v = 1;
  for (int axis = 0; axis < dimension; ++axis)
    v *= pos(std::min(a.hi[axis], b.hi[axis]) - std::max(a.lo[axis], b.lo[axis]));
  return v;
}

Face face(std::uint32_t a, std::uint32_t b, std::uint32_t c, MaterialId back, MaterialId front) {
  return {{a, b, c}, front, back};
}

// The surface of the box [lo, hi] as 12 outward triangles (the box on their back side), its
// corners mapped through `place` (identity by default).
template <class Place>
void add_box(Reconstruction& r, const Vec3& lo, const Vec3& hi, MaterialId inside,
             MaterialId outside, Place&& place) {
  const auto base = std::uint32_t(r.points.size());
  for (int i = 0; i < 8; ++i)
    r.points.push_back(place(Vec3{i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z}));
  const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& q : quads) {
    r.faces.push_back(face(base + q[0], base + q[1], base + q[2], inside, outside));
    r.faces.push_back(face(base + q[0], base + q[2], base + q[3], inside, outside));
  }
}

void add_box(Reconstruction& r, const Vec3& lo, const Vec3& hi, MaterialId inside,
             MaterialId outside) {
  add_box(r, lo, hi, inside, outside, [](const Vec3& p) { return p; });
}

// A UV sphere with `rings` latitude bands and 2 * rings longitudes, outward oriented.
void add_sphere(Reconstruction& r, const Vec3& center, double radius, int rings, MaterialId inside,
                MaterialId outside) {
  const int slices = 2 * rings;
  const auto base = std::uint32_t(r.points.size());
  r.points.push_back(center + Vec3{0, 0, -radius});
  for (int i = 1; i < rings; ++i) {
    const double theta = std::numbers::pi * i / rings;
    for (int j = 0; j < slices; ++j) {
      const double phi = 2 * std::numbers::pi * j / slices;
      r.points.push_back(center + Vec3{std::sin(theta) * std::cos(phi),
                                       std::sin(theta) * std::sin(phi), -std::cos(theta)} *
                                      radius);
    }
  }
  r.points.push_back(center + Vec3{0, 0, radius});
  const std::uint32_t top = std::uint32_t(r.points.size()) - 1;
  auto ring = [&](int i, int j) {
    return base + 1 + std::uint32_t((i - 1) * slices + (j % slices));
  };
  for (int j = 0; j < slices; ++j) {
    r.faces.push_back(face(base, ring(1, j + 1), ring(1, j), inside, outside));
    r.faces.push_back(face(top, ring(rings - 1, j), ring(rings - 1, j + 1), inside, outside));
    for (int i = 1; i + 1 < rings; ++i) {
      r.faces.push_back(face(ring(i, j), ring(i, j + 1), ring(i + 1, j + 1), inside, outside));
      r.faces.push_back(face(ring(i, j), ring(i + 1, j + 1), ring(i + 1, j), inside, outside));
    }
  }
}

// Exact reference: every face of a closed surface with the center forms a signed tetrahedron;
// clipped against the cells (clip_tetrahedron), they sum to the enclosed volume per cell.
std::vector<double> star_volumes(const Grid& grid, const Reconstruction& r, const Vec3& center,
                                 MaterialId material) {
  std::vector<double> v(grid.cell_count(), 0.0);
  for (const Face& f : r.faces) {
    const double sign = f.back == material ? 1 : (f.front == material ? -1 : 0);
    if (sign == 0) continue;
    clip_tetrahedron(grid,
                     {center, r.points[f.vertex[0]], r.points[f.vertex[1]], r.points[f.vertex[2]]},
                     [&](CellIndex c, double x) { v[c] += sign * x; });
  }
  return v;
}

double enclosed_volume(const Reconstruction& r, const Vec3& center) {
  long double v = 0;
  for (const Face& f : r.faces)
    v += dot(r.points[f.vertex[0]] - center,
             cross(r.points[f.vertex[1]] - center, r.points[f.vertex[2]] - center)) /
         6;
  return double(v);
}

double total(const RegionVolumes& v, MaterialId m) {
  long double sum = 0;
  for (CellIndex c = 0; c < v.cell_count(); ++c) sum += v.of(c, m);
  return double(sum);
}

Grid random_grid(int dimension, std::mt19937& rng, int n, double lo, double hi) {
  std::array<std::vector<double>, 3> nodes;
  std::uniform_real_distribution<double> u(0.2, 1.0);
  for (int axis = 0; axis < dimension; ++axis) {
    std::vector<double> w(n);
    for (double& x : w) x = u(rng);
    const double sum = std::accumulate(w.begin(), w.end(), 0.0);
    nodes[axis].push_back(lo);
    for (int i = 0; i + 1 < n; ++i)
      nodes[axis].push_back(nodes[axis].back() + (hi - lo) * w[i] / sum);
    nodes[axis].push_back(hi);
  }
  return make_grid(dimension, nodes, "random grid");
}

Vec3 rotate(const Vec3& p, const Vec3& axis_unit, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return p * c + cross(axis_unit, p) * s + axis_unit * (dot(axis_unit, p) * (1 - c));
}

// 2D: a closed polygon (counter-clockwise) as segments with the polygon on their back.
void add_polygon(Reconstruction& r, const std::vector<Vec3>& corners, MaterialId inside,
                 MaterialId outside) {
  const auto base = std::uint32_t(r.points.size());
  for (const Vec3& p : corners) r.points.push_back({p.x, p.y, 0});
  const auto n = std::uint32_t(corners.size());
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t a = base + i, b = base + (i + 1) % n;
    r.faces.push_back({{a, b, b}, outside, inside});
  }
}

std::vector<Vec3> rectangle(const Vec3& lo, const Vec3& hi) {
  return {lo, {hi.x, lo.y, 0}, hi, {lo.x, hi.y, 0}};
}

// Fractions of a box of material 0 in a domain of material 1, from the closed-form overlaps.
Problem box_problem(const Grid& grid, const Box& box) {
  Problem p;
  p.grid = grid;
  p.materials = {"box", "rest"};
  p.fractions = Fractions::from_dense(grid.cell_count(), 2, [&](CellIndex c, int m) {
    const double f =
        box_overlap(box, grid.cell_box(grid.coord(c)), grid.dimension) / grid.cell_volume(c);
    return m == 0 ? f : 1 - f;
  });
  return p;
}

// The box (material 0) inside the domain (material 1), the domain's boundary facing the outside.
Reconstruction box_in_domain(const Grid& grid, const Box& box) {
  Reconstruction r;
  r.dimension = grid.dimension;
  if (grid.dimension == 2) {
    add_polygon(r, rectangle(box.lo, box.hi), 0, 1);
    add_polygon(r, rectangle(grid.bounds().lo, grid.bounds().hi), 1, outside_material);
  } else {
    add_box(r, box.lo, box.hi, 0, 1);
    add_box(r, grid.bounds().lo, grid.bounds().hi, 1, outside_material);
  }
  return r;
}

}  // namespace

TEST(RegionVolumes, AxisAlignedBoxGivesCellOverlaps) {
  std::mt19937 rng(1);
  const Grid uniform = make_uniform_grid(3, {7, 6, 5}, {0, 0, 0}, {1.0 / 7, 1.0 / 6, 1.0 / 5});
  const Grid nonuniform = random_grid(3, rng, 9, 0, 1);
  const Box boxes[] = {{{0.13, 0.2, 0.05}, {0.71, 0.9, 0.55}},
                       {{0, 0, 0}, {1, 1, 1}},
                       {{-0.4, 0.3, -0.2}, {0.6, 1.7, 1.9}}};  // beyond the grid on five sides
  for (const Grid* g : {&uniform, &nonuniform}) {
    for (const Box& box : boxes) {
      Reconstruction r;
      add_box(r, box.lo, box.hi, 0, outside_material);
      const RegionVolumes v = region_volumes(*g, r);
      ASSERT_EQ(v.cell_count(), g->cell_count());
      for (CellIndex c = 0; c < g->cell_count(); ++c) {
        const double cell = g->cell_volume(c);
        EXPECT_NEAR(v.of(c, 0), box_overlap(box, g->cell_box(g->coord(c))), 1e-14 * cell)
            << "cell " << c;
        for (const auto& e : v.cell(c)) EXPECT_EQ(e.material, 0);
      }
    }
  }
}

TEST(RegionVolumes, BoxOnGridPlanesFillsWholeCells) {
  const Grid g = make_uniform_grid(3, {8, 8, 8}, {0, 0, 0}, {0.125, 0.125, 0.125});
  Reconstruction r;
  add_box(r, {0.25, 0.125, 0.5}, {0.75, 0.625, 0.875}, 3, outside_material);
  const RegionVolumes v = region_volumes(g, r);
  for (CellIndex c = 0; c < g.cell_count(); ++c) {
    const CellCoord q = g.coord(c);
    const bool in = q[0] >= 2 && q[0] < 6 && q[1] >= 1 && q[1] < 5 && q[2] >= 4 && q[2] < 7;
    EXPECT_NEAR(v.of(c, 3), in ? g.cell_volume(c) : 0.0, 1e-17) << "cell " << c;
  }
}

TEST(RegionVolumes, RotatedBoxMatchesClippedTetrahedra) {
  std::mt19937 rng(2);
  const Grid uniform = make_uniform_grid(3, {10, 10, 10}, {-1, -1, -1}, {0.2, 0.2, 0.2});
  const Grid nonuniform = random_grid(3, rng, 11, -1, 1);
  const Vec3 axis = Vec3{0.3, -0.5, 0.81} * (1 / norm(Vec3{0.3, -0.5, 0.81}));
  const auto place = [&](const Vec3& p) { return rotate(p, axis, 0.9) + Vec3{0.05, -0.03, 0.02}; };
  for (const Grid* g : {&uniform, &nonuniform}) {
    Reconstruction r;
    add_box(r, {-0.5, -0.4, -0.3}, {0.45, 0.5, 0.35}, 0, outside_material, place);
    const RegionVolumes v = region_volumes(*g, r);
    const std::vector<double> reference = star_volumes(*g, r, place({0, 0, 0}), 0);
    for (CellIndex c = 0; c < g->cell_count(); ++c)
      EXPECT_NEAR(v.of(c, 0), reference[c], 1e-14 * g->cell_volume(c)) << "cell " << c;
    EXPECT_NEAR(total(v, 0), 0.95 * 0.9 * 0.65, 1e-15);
  }
}

TEST(RegionVolumes, TetrahedronMatchesClipTetrahedron) {
  const Grid g = make_uniform_grid(3, {9, 9, 9}, {0, 0, 0}, {1.0 / 9, 1.0 / 9, 1.0 / 9});
  const std::array<Vec3, 4> t{Vec3{0.1, 0.15, 0.2}, Vec3{0.93, 0.3, 0.1}, Vec3{0.4, 0.88, 0.25},
                              Vec3{0.45, 0.4, 0.97}};
  Reconstruction r;
  r.points.assign(t.begin(), t.end());
  // Outward faces of the positively oriented tetrahedron, region 2 inside, region 5 outside.
  r.faces = {face(0, 2, 1, 2, 5), face(0, 1, 3, 2, 5), face(0, 3, 2, 2, 5), face(1, 2, 3, 2, 5)};
  std::vector<double> reference(g.cell_count(), 0.0);
  clip_tetrahedron(g, t, [&](CellIndex c, double x) { reference[c] += x; });
  const RegionVolumes v = region_volumes(g, r);
  for (CellIndex c = 0; c < g.cell_count(); ++c) {
    EXPECT_NEAR(v.of(c, 2), reference[c], 1e-16) << "cell " << c;
    EXPECT_NEAR(v.of(c, 5), -reference[c], 1e-16) << "cell " << c;  // an inverted hole in 5
  }
}

TEST(RegionVolumes, TessellatedSphereIsExactPerCell) {
  const Grid g = make_uniform_grid(3, {20, 20, 20}, {0, 0, 0}, {0.05, 0.05, 0.05});
  const Vec3 center{0.503, 0.49, 0.511};
  Reconstruction r;
  add_sphere(r, center, 0.37, 100, 0, outside_material);
  ASSERT_EQ(r.faces.size(), 2u * 200 * 99);
  const RegionVolumes v = region_volumes(g, r);
  const double exact = enclosed_volume(r, center);
  EXPECT_NEAR(exact, 4.0 / 3 * std::numbers::pi * std::pow(0.37, 3),
              1e-3);  // the inscribed polyhedron
  EXPECT_NEAR(total(v, 0), exact, 1e-13 * exact);
  const std::vector<double> reference = star_volumes(g, r, center, 0);
  for (CellIndex c = 0; c < g.cell_count(); ++c)
    EXPECT_NEAR(v.of(c, 0), reference[c], 1e-12 * g.cell_volume(c)) << "cell " << c;
}

TEST(RegionVolumes, SharedFacesPartitionTheDomain) {
  // Three materials: a sphere (0) inside a rotated box (1) inside the domain (2); every interface
  // face carries both of its materials.
  const Grid g = make_uniform_grid(3, {12, 12, 12}, {0, 0, 0}, {1.0 / 12, 1.0 / 12, 1.0 / 12});
  const Vec3 axis = Vec3{1, 1, 0} * (1 / std::sqrt(2.0));
  Reconstruction r;
  add_box(r, {-0.25, -0.25, -0.25}, {0.25, 0.25, 0.25}, 1, 2, [&](const Vec3& p) {
    return rotate(p, axis, 0.4) + Vec3{0.5, 0.5, 0.5};
  });
  add_sphere(r, {0.5, 0.52, 0.49}, 0.2, 24, 0, 1);
  add_box(r, {0, 0, 0}, {1, 1, 1}, 2, outside_material);
  const RegionVolumes v = region_volumes(g, r);
  double worst = 0;
  for (CellIndex c = 0; c < g.cell_count(); ++c) {
    double sum = 0;
    for (const auto& e : v.cell(c)) sum += e.fraction;
    worst = std::max(worst, std::abs(sum / g.cell_volume(c) - 1));
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_NEAR(total(v, 1) + total(v, 0), 0.125, 1e-15);
}

TEST(RegionVolumes, OutsideAndSelfFacesAddNothing) {
  const Grid g = make_uniform_grid(3, {4, 4, 4}, {0, 0, 0}, {0.25, 0.25, 0.25});
  Reconstruction r;
  add_box(r, {0.1, 0.2, 0.3}, {0.6, 0.7, 0.8}, 1, outside_material);
  const RegionVolumes before = region_volumes(g, r);
  add_box(r, {0.3, 0.3, 0.3}, {0.9, 0.9, 0.9}, outside_material, outside_material);
  add_box(r, {0.2, 0.1, 0.0}, {0.5, 0.8, 0.9}, 1, 1);
  const RegionVolumes after = region_volumes(g, r);
  EXPECT_EQ(before.offsets_, after.offsets_);
  EXPECT_EQ(before.entries_, after.entries_);
  EXPECT_NEAR(total(after, 1), 0.5 * 0.5 * 0.5, 1e-15);
}

TEST(RegionVolumes, SameResultForOneAndTwoThreads) {
  const Grid g = make_uniform_grid(3, {16, 16, 16}, {0, 0, 0}, {1.0 / 16, 1.0 / 16, 1.0 / 16});
  Reconstruction r;
  add_sphere(r, {0.5, 0.5, 0.5}, 0.4, 60, 0, 1);  // about 3.5 chunks of faces
  add_box(r, {0, 0, 0}, {1, 1, 1}, 1, outside_material);
  RegionVolumes one, two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = region_volumes(g, r);
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = region_volumes(g, r);
  }
  EXPECT_EQ(one.offsets_, two.offsets_);
  EXPECT_EQ(one.entries_, two.entries_);
}

TEST(RegionVolumes, TwoDimensionalPolygons) {
  std::mt19937 rng(4);
  const Grid uniform = make_uniform_grid(2, {8, 7, 1}, {0, 0, 0}, {0.125, 1.0 / 7, 1});
  const Grid nonuniform = random_grid(2, rng, 10, 0, 1);
  for (const Grid* g : {&uniform, &nonuniform}) {
    // A rectangle, partly outside the grid: cell overlaps.
    const Box box{{0.13, -0.2, 0}, {0.77, 0.61, 0}};
    Reconstruction square;
    square.dimension = 2;
    add_polygon(square, rectangle(box.lo, box.hi), 0, outside_material);
    const RegionVolumes v = region_volumes(*g, square);
    for (CellIndex c = 0; c < g->cell_count(); ++c)
      EXPECT_NEAR(v.of(c, 0), box_overlap(box, g->cell_box(g->coord(c)), 2), 1e-15) << "cell " << c;
    // A rotated regular 13-gon: per cell, its triangle fan clipped; in total its closed-form area.
    const Vec3 center{0.52, 0.47, 0};
    std::vector<Vec3> corners;
    for (int i = 0; i < 13; ++i) {
      const double a = 0.3 + 2 * std::numbers::pi * i / 13;
      corners.push_back(center + Vec3{std::cos(a), std::sin(a), 0} * 0.4);
    }
    Reconstruction gon;
    gon.dimension = 2;
    add_polygon(gon, corners, 4, outside_material);
    std::vector<double> reference(g->cell_count(), 0.0);
    for (int i = 0; i < 13; ++i)
      clip_triangle(*g, {center, corners[i], corners[(i + 1) % 13]},
                    [&](CellIndex c, double x) { reference[c] += x; });
    const RegionVolumes w = region_volumes(*g, gon);
    for (CellIndex c = 0; c < g->cell_count(); ++c)
      EXPECT_NEAR(w.of(c, 4), reference[c], 1e-15) << "cell " << c;
    EXPECT_NEAR(total(w, 4), 13.0 / 2 * 0.16 * std::sin(2 * std::numbers::pi / 13), 1e-15);
  }
}

TEST(RegionVolumes, RejectsBadReconstructions) {
  const Grid g = make_uniform_grid(3, {2, 2, 2}, {0, 0, 0}, {1, 1, 1});
  Reconstruction r;
  add_box(r, {0, 0, 0}, {1, 1, 1}, 0, outside_material);
  r.dimension = 2;
  EXPECT_THROW(region_volumes(g, r), UsageError);
  r.dimension = 3;
  r.faces[0].vertex[1] = 99;
  EXPECT_THROW(region_volumes(g, r), UsageError);
  r.faces[0].vertex[1] = 1;
  r.faces[0].front = -2;
  EXPECT_THROW(region_volumes(g, r), UsageError);
}

TEST(Score, ExactBoxScoresZero) {
  for (int dimension : {2, 3}) {
    const Grid g = make_uniform_grid(dimension, {10, 10, 10}, {0, 0, 0}, {0.1, 0.1, 0.1});
    const Box box{{0.23, 0.31, 0.17}, {0.68, 0.77, 0.52}};
    const Problem p = box_problem(g, box);
    const Reconstruction r = box_in_domain(g, box);
    const Score s = score(p, r);
    EXPECT_LT(s.e_mixed, 1e-12);
    EXPECT_LT(s.e_max, 1e-12);
    EXPECT_LT(s.e_all, 1e-12);
    EXPECT_LT(s.partition_defect, 1e-12);
    EXPECT_EQ(s.open_edges, 0);
    EXPECT_EQ(s.crack_measure, 0);
    // Mixed cells: those the box's boundary passes through.
    const CellIndex mixed = dimension == 2 ? 5 * 5 - 3 * 3 : 5 * 5 * 5 - 3 * 3 * 3;
    EXPECT_EQ(s.mixed_cells, mixed);
    EXPECT_EQ(s.faces, std::int64_t(r.faces.size()));
    EXPECT_EQ(s.vertices, std::int64_t(r.points.size()));
    ASSERT_EQ(s.materials.size(), 2u);
    const double box_volume = box_overlap(box, g.bounds(), dimension);
    EXPECT_NEAR(s.materials[0].reconstructed, box_volume, 1e-15);
    EXPECT_NEAR(s.materials[0].given, box_volume, 1e-15);
    EXPECT_NEAR(s.materials[1].reconstructed, 1 - box_volume, 1e-15);
    ASSERT_EQ(s.cell_error.size(), std::size_t(g.cell_count()));
  }
}

TEST(Score, ShiftedBoxGivesTheClosedFormError) {
  for (int dimension : {2, 3}) {
    const Grid g = make_uniform_grid(dimension, {10, 10, 10}, {0, 0, 0}, {0.1, 0.1, 0.1});
    const Box box{{0.23, 0.31, 0.17}, {0.68, 0.77, 0.52}};
    const Vec3 shift{0.031, -0.012, dimension == 3 ? 0.007 : 0.0};
    const Box moved{box.lo + shift, box.hi + shift};
    const Problem p = box_problem(g, box);
    const Score s = score(p, box_in_domain(g, moved));
    // With two materials, both errors of a cell are +-(moved - given overlap) / cell volume.
    double sum_mixed = 0, sum_all = 0, worst = 0;
    CellIndex mixed = 0;
    for (CellIndex c = 0; c < g.cell_count(); ++c) {
      const Box cell = g.cell_box(g.coord(c));
      const double e =
          std::abs(box_overlap(moved, cell, dimension) - box_overlap(box, cell, dimension)) /
          g.cell_volume(c);
      EXPECT_NEAR(s.cell_error[c], e, 1e-13) << "cell " << c;
      sum_all += e;
      worst = std::max(worst, e);
      if (is_mixed(p.fractions.cell(c))) sum_mixed += e, ++mixed;
    }
    EXPECT_EQ(s.mixed_cells, mixed);
    EXPECT_NEAR(s.e_mixed, sum_mixed / double(mixed), 1e-13);
    EXPECT_NEAR(s.e_all, sum_all / double(g.cell_count()), 1e-13);
    EXPECT_NEAR(s.e_max, worst, 1e-13);
    EXPECT_GT(s.e_mixed, 0.01);
    EXPECT_LT(s.partition_defect, 1e-12);
  }
}

TEST(Score, OpenEdgesOfAMeshWithAMissingFace) {
  const Grid g = make_uniform_grid(3, {2, 2, 2}, {0, 0, 0}, {0.5, 0.5, 0.5});
  const Box box{{0.1, 0.1, 0.1}, {0.9, 0.9, 0.9}};
  const Problem p = box_problem(g, box);
  Reconstruction r = box_in_domain(g, box);
  EXPECT_EQ(score(p, r).open_edges, 0);
  r.faces.erase(r.faces.begin());  // one triangle of the inner box: two box edges and a diagonal
  const Score s = score(p, r);
  EXPECT_EQ(s.open_edges, 3);
  EXPECT_NEAR(s.crack_measure, 0.8 * (2 + std::sqrt(2.0)), 1e-15);
  // Vertices are matched by index: a triangle soup leaves every edge open.
  Reconstruction soup;
  add_box(soup, {0, 0, 0}, {1, 1, 1}, 0, outside_material);
  Reconstruction split;
  for (const Face& f : soup.faces) {
    const auto base = std::uint32_t(split.points.size());
    for (int i = 0; i < 3; ++i) split.points.push_back(soup.points[f.vertex[i]]);
    split.faces.push_back({{base, base + 1, base + 2}, f.front, f.back});
  }
  EXPECT_EQ(score(p, split).open_edges, 36);
}

TEST(Score, OpenEndpointsIn2D) {
  const Grid g = make_uniform_grid(2, {4, 4, 1}, {0, 0, 0}, {0.25, 0.25, 1});
  const Box box{{0.1, 0.2, 0}, {0.7, 0.6, 0}};
  const Problem p = box_problem(g, box);
  Reconstruction r = box_in_domain(g, box);
  EXPECT_EQ(score(p, r).open_edges, 0);
  r.faces.erase(r.faces.begin() + 1);
  const Score s = score(p, r);
  EXPECT_EQ(s.open_edges, 2);
  EXPECT_EQ(s.crack_measure, 2);
}

TEST(Score, RejectsMismatches) {
  const Grid g = make_uniform_grid(3, {2, 2, 2}, {0, 0, 0}, {0.5, 0.5, 0.5});
  const Box box{{0.1, 0.1, 0.1}, {0.9, 0.9, 0.9}};
  const Problem p = box_problem(g, box);
  Reconstruction r = box_in_domain(g, box);
  r.faces[3].back = 2;  // the problem has materials 0 and 1
  EXPECT_THROW(score(p, r), UsageError);
  const Reconstruction flat =
      box_in_domain(make_uniform_grid(2, {2, 2, 1}, {0, 0, 0}, {0.5, 0.5, 1}), box);
  EXPECT_THROW(score(p, flat), UsageError);
}

TEST(MeanNormalAngle, PlanesCubesAndPolygons) {
  Reconstruction plane;
  plane.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  plane.faces = {face(0, 1, 2, 0, 1), face(0, 2, 3, 0, 1)};
  EXPECT_EQ(mean_normal_angle(plane), 0);
  // A cube: 12 edges at a right angle, 6 face diagonals flat. Flipping a face's vertex order
  // together with its materials changes nothing.
  Reconstruction cube;
  add_box(cube, {0, 0, 0}, {1, 1, 1}, 0, 1);
  std::swap(cube.faces[5].vertex[1], cube.faces[5].vertex[2]);
  std::swap(cube.faces[5].front, cube.faces[5].back);
  EXPECT_NEAR(mean_normal_angle(cube), std::numbers::pi / 3, 1e-15);
  Reconstruction gon;
  gon.dimension = 2;
  std::vector<Vec3> corners;
  for (int i = 0; i < 9; ++i)
    corners.push_back(
        Vec3{std::cos(2 * std::numbers::pi * i / 9), std::sin(2 * std::numbers::pi * i / 9), 0});
  add_polygon(gon, corners, 0, 1);
  EXPECT_NEAR(mean_normal_angle(gon), 2 * std::numbers::pi / 9, 1e-14);
}
