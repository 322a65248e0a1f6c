// Exact clipping of tetrahedra and triangles against grid cells, checked against closed forms.
#include "vamir/geometry/clip.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>

#include "vamir/geometry/detail/axis_split.h"

using namespace vamir;

namespace {

using CellVolumes = std::map<CellIndex, double>;

CellVolumes clip(const Grid& grid, const std::array<Vec3, 4>& tet) {
  CellVolumes out;
  clip_tetrahedron(grid, tet, [&](CellIndex c, double v) {
    EXPECT_EQ(out.count(c), 0u) << "cell " << c << " visited twice";
    EXPECT_GE(c, 0);
    EXPECT_LT(c, grid.cell_count());
    out[c] = v;
  });
  return out;
}

CellVolumes clip2(const Grid& grid, const std::array<Vec3, 3>& tri) {
  CellVolumes out;
  clip_triangle(grid, tri, [&](CellIndex c, double v) {
    EXPECT_EQ(out.count(c), 0u) << "cell " << c << " visited twice";
    out[c] = v;
  });
  return out;
}

// Sums in extended precision, so that the check sees the clipping's rounding, not the sum's.
double total(const CellVolumes& v) {
  long double sum = 0;
  for (const auto& [c, x] : v) sum += x;
  return double(sum);
}

double signed_volume(const std::array<Vec3, 4>& t) {
  return dot(t[1] - t[0], cross(t[2] - t[0], t[3] - t[0])) / 6;
}

double pos(double x) { return x > 0 ? x : 0; }

// Volume of {x, y, z >= 0, x + y + z <= 1} inside [0, u] x [0, v] x [0, w] (u, v, w >= 0), by
// inclusion-exclusion over the box's upper faces.
double corner_simplex_below(double u, double v, double w) {
  const double c[3] = {u, v, w};
  double sum = 0;
  for (int mask = 0; mask < 8; ++mask) {
    double s = 1;
    int bits = 0;
    for (int a = 0; a < 3; ++a)
      if (mask & (1 << a)) s -= c[a], ++bits;
    sum += (bits % 2 ? -1 : 1) * std::pow(pos(s), 3) / 6;
  }
  return sum;
}

// The tetrahedron o, o + A e_x, o + B e_y, o + C e_z (A, B, C > 0) inside the box [lo, hi]: the
// unit corner simplex scaled, by an 8-term difference of corner_simplex_below.
double corner_tet_in_box(const Vec3& o, const Vec3& size, const Box& box) {
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = pos((box.lo[a] - o[a]) / size[a]);
    hi[a] = pos((box.hi[a] - o[a]) / size[a]);
  }
  double sum = 0;
  for (int mask = 0; mask < 8; ++mask) {
    double c[3];
    int lows = 0;
    for (int a = 0; a < 3; ++a) {
      const bool low = mask & (1 << a);
      c[a] = low ? lo[a] : hi[a];
      lows += low;
    }
    sum += (lows % 2 ? -1 : 1) * corner_simplex_below(c[0], c[1], c[2]);
  }
  return sum * size.x * size.y * size.z;
}

// The 2D analogue: {x, y >= 0, x + y <= 1} inside [0, u] x [0, v].
double corner_triangle_below(double u, double v) {
  return (pos(1) * pos(1) - pos(1 - u) * pos(1 - u) - pos(1 - v) * pos(1 - v) +
          pos(1 - u - v) * pos(1 - u - v)) /
         2;
}

double corner_triangle_in_box(const Vec3& o, double a, double b, const Box& box) {
  const double u0 = pos((box.lo.x - o.x) / a), u1 = pos((box.hi.x - o.x) / a);
  const double v0 = pos((box.lo.y - o.y) / b), v1 = pos((box.hi.y - o.y) / b);
  return (corner_triangle_below(u1, v1) - corner_triangle_below(u0, v1) -
          corner_triangle_below(u1, v0) + corner_triangle_below(u0, v0)) *
         a * b;
}

std::array<Vec3, 4> corner_tet(const Vec3& o, const Vec3& s) {
  return {o, o + Vec3{s.x, 0, 0}, o + Vec3{0, s.y, 0}, o + Vec3{0, 0, s.z}};
}

double overlap(double a0, double a1, double b0, double b1) {
  return pos(std::min(a1, b1) - std::max(a0, b0));
}

double box_overlap(const Box& a, const Box& b, int dimension = 3) {
  double v = 1;
  for (int axis = 0; axis < dimension; ++axis)
    v *= overlap(a.lo[axis], a.hi[axis], b.lo[axis], b.hi[axis]);
  return v;
}

// The six tetrahedra of the box [lo, lo + d] along its main diagonal (each positively oriented).
std::vector<std::array<Vec3, 4>> box_tets(const Vec3& lo, const Vec3& d) {
  std::vector<std::array<Vec3, 4>> tets;
  int perm[3] = {0, 1, 2};
  do {
    Vec3 p1 = lo, p2;
    p1[perm[0]] += d[perm[0]];
    p2 = p1;
    p2[perm[1]] += d[perm[1]];
    std::array<Vec3, 4> t{lo, p1, p2, lo + d};
    if (signed_volume(t) < 0) std::swap(t[1], t[2]);
    tets.push_back(t);
  } while (std::next_permutation(perm, perm + 3));
  return tets;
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

}  // namespace

TEST(ClipTetrahedron, UnitCornerTetSplitIntoKnownPieces) {
  // Grid 2x2x2 of half-unit cells over the unit cube: the corner cell holds 1/8 - 1/48, the three
  // cells along the axes hold 1/48 each, and the others only touch the tetrahedron.
  const Grid g = make_uniform_grid(3, {2, 2, 2}, {0, 0, 0}, {0.5, 0.5, 0.5});
  const auto v = clip(g, corner_tet({0, 0, 0}, {1, 1, 1}));
  EXPECT_NEAR(v.at(g.index({0, 0, 0})), 5.0 / 48, 1e-16);
  EXPECT_NEAR(v.at(g.index({1, 0, 0})), 1.0 / 48, 1e-16);
  EXPECT_NEAR(v.at(g.index({0, 1, 0})), 1.0 / 48, 1e-16);
  EXPECT_NEAR(v.at(g.index({0, 0, 1})), 1.0 / 48, 1e-16);
  EXPECT_EQ(v.size(), 4u);  // the cells the tetrahedron only touches are not visited
  EXPECT_NEAR(total(v), 1.0 / 6, 1e-16);
}

TEST(ClipTetrahedron, SignFollowsOrientation) {
  const Grid g = make_uniform_grid(3, {3, 3, 3}, {0, 0, 0}, {0.4, 0.4, 0.4});
  auto t = corner_tet({0.1, 0.05, 0.2}, {0.9, 0.8, 0.7});
  const auto plus = clip(g, t);
  std::swap(t[1], t[3]);
  const auto minus = clip(g, t);
  ASSERT_EQ(plus.size(), minus.size());
  for (const auto& [c, x] : plus) {
    EXPECT_GT(x, 0);
    EXPECT_NEAR(minus.at(c), -x, 1e-16);
  }
  EXPECT_NEAR(total(minus), signed_volume(t), 1e-16);
}

TEST(ClipTetrahedron, InsideOneCellVisitsItOnce) {
  const Grid g = make_uniform_grid(3, {4, 4, 4}, {0, 0, 0}, {1, 1, 1});
  // Touching the cell's planes from inside still counts as one cell.
  const std::array<Vec3, 4> t{Vec3{1, 1, 1}, Vec3{2, 1, 1}, Vec3{1, 2, 1}, Vec3{1.5, 1.5, 2}};
  const auto v = clip(g, t);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v.begin()->first, g.index({1, 1, 1}));
  EXPECT_DOUBLE_EQ(v.begin()->second, signed_volume(t));
}

TEST(ClipTetrahedron, DegenerateTetVisitsNothing) {
  const Grid g = make_uniform_grid(3, {4, 4, 4}, {0, 0, 0}, {1, 1, 1});
  const std::array<Vec3, 4> flat{Vec3{0.5, 0.5, 1}, Vec3{3.5, 0.5, 1}, Vec3{0.5, 3.5, 1},
                                 Vec3{2, 2, 1}};
  EXPECT_TRUE(clip(g, flat).empty());
}

TEST(ClipTetrahedron, CornerTetsMatchInclusionExclusionOnUniformGrids) {
  // Vertices, edges and faces on grid nodes, lines and planes, and slanted faces through nodes.
  const Grid g = make_uniform_grid(3, {8, 8, 8}, {-0.5, -0.5, -0.5}, {0.25, 0.25, 0.25});
  const std::pair<Vec3, Vec3> cases[] = {{{0, 0, 0}, {1, 1, 1}},
                                         {{-0.5, -0.5, -0.5}, {2, 2, 2}},
                                         {{0, 0.25, -0.25}, {1, 0.5, 0.75}},
                                         {{0.1, -0.3, 0.05}, {1.1, 0.77, 0.6}},
                                         {{-0.25, -0.25, -0.25}, {0.5, 1.25, 0.25}}};
  for (const auto& [o, s] : cases) {
    const auto v = clip(g, corner_tet(o, s));
    long double sum = 0;
    for (CellIndex c = 0; c < g.cell_count(); ++c) {
      const double exact = corner_tet_in_box(o, s, g.cell_box(g.coord(c)));
      const double got = v.count(c) ? v.at(c) : 0.0;
      EXPECT_NEAR(got, exact, 1e-15) << "cell " << c;
      sum += got;
    }
    const double volume = s.x * s.y * s.z / 6;
    const double inside = corner_tet_in_box(o, s, g.bounds());
    EXPECT_NEAR(sum, inside, 1e-15 * volume);
    if (o.x + s.x <= 1.5 && o.y + s.y <= 1.5 && o.z + s.z <= 1.5) {
      EXPECT_NEAR(sum, volume, 1e-15 * volume);
    }
  }
}

TEST(ClipTetrahedron, CornerTetsMatchInclusionExclusionOnNonUniformGrids) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 20; ++trial) {
    const Grid g = random_grid(3, rng, 6 + trial % 5, -1, 2);
    const Vec3 o{-1 + 1.5 * u(rng), -1 + 1.5 * u(rng), -1 + 1.5 * u(rng)};
    const Vec3 s{0.2 + 2 * u(rng), 0.2 + 2 * u(rng), 0.2 + 2 * u(rng)};
    const auto v = clip(g, corner_tet(o, s));
    const double volume = s.x * s.y * s.z / 6;
    long double sum = 0;
    for (CellIndex c = 0; c < g.cell_count(); ++c) {
      const double got = v.count(c) ? v.at(c) : 0.0;
      EXPECT_NEAR(got, corner_tet_in_box(o, s, g.cell_box(g.coord(c))), 1e-14 * volume)
          << "cell " << c;
      sum += got;
    }
    EXPECT_NEAR(sum, corner_tet_in_box(o, s, g.bounds()), 1e-14 * volume);
  }
}

TEST(ClipTetrahedron, PartsOutsideTheGridAreDropped) {
  const Grid g = make_uniform_grid(3, {4, 4, 4}, {0, 0, 0}, {0.25, 0.25, 0.25});
  const Vec3 o{-0.6, 0.3, -0.2}, s{2.5, 1.9, 1.7};
  const auto v = clip(g, corner_tet(o, s));
  EXPECT_NEAR(total(v), corner_tet_in_box(o, s, g.bounds()), 1e-15);
  // Entirely outside, or only touching the domain from outside.
  EXPECT_TRUE(clip(g, corner_tet({1, 0, 0}, {1, 1, 1})).empty());
  EXPECT_TRUE(clip(g, corner_tet({-3, -3, -3}, {1, 1, 1})).empty());
}

TEST(ClipTetrahedron, BoxTetsSumToCellOverlaps) {
  // Axis-aligned boxes cut into six tetrahedra whose faces cross the cells diagonally; the cell
  // sums are products of interval overlaps. The second box lies exactly on grid planes.
  std::mt19937 rng(3);
  const Grid uniform = make_uniform_grid(3, {10, 10, 10}, {0, 0, 0}, {0.1, 0.1, 0.1});
  const Grid nonuniform = random_grid(3, rng, 9, 0, 1);
  const std::pair<Vec3, Vec3> boxes[] = {{{0.13, 0.27, 0.05}, {0.61, 0.5, 0.83}},
                                         {{0.2, 0.1, 0.3}, {0.5, 0.8, 0.4}},
                                         {{0, 0, 0}, {1, 1, 1}}};
  for (const Grid* g : {&uniform, &nonuniform}) {
    for (const auto& [lo, d] : boxes) {
      std::vector<double> cells(g->cell_count(), 0.0);
      for (const auto& t : box_tets(lo, d))
        clip_tetrahedron(*g, t, [&](CellIndex c, double v) { cells[c] += v; });
      const Box box{lo, lo + d};
      for (CellIndex c = 0; c < g->cell_count(); ++c)
        EXPECT_NEAR(cells[c], box_overlap(box, g->cell_box(g->coord(c))), 1e-15) << "cell " << c;
    }
  }
}

TEST(ClipTetrahedron, RotatedTetsSumToTheirVolumeAndSubdivideConsistently) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const Grid uniform = make_uniform_grid(3, {12, 12, 12}, {-1.5, -1.5, -1.5}, {0.25, 0.25, 0.25});
  const Grid nonuniform = random_grid(3, rng, 13, -1.5, 1.5);
  for (const Grid* g : {&uniform, &nonuniform}) {
    for (int trial = 0; trial < 50; ++trial) {
      std::array<Vec3, 4> t;
      for (auto& p : t) p = {u(rng), u(rng), u(rng)};
      const double volume = signed_volume(t);
      const auto v = clip(*g, t);
      EXPECT_NEAR(total(v), volume, 1e-15 * std::abs(volume) + 1e-17);
      for (const auto& [c, x] : v) {
        EXPECT_GE(x * (volume > 0 ? 1 : -1), -1e-17);
        EXPECT_LE(std::abs(x), g->cell_volume(c) * (1 + 1e-12));
      }
      // The same tetrahedron as four around an interior point: the same cell volumes.
      const Vec3 m = (t[0] + t[1] + t[2] + t[3]) * 0.25 + Vec3{0.01, -0.02, 0.015};
      std::map<CellIndex, double> parts;
      const std::array<std::array<Vec3, 4>, 4> four{{{m, t[1], t[2], t[3]},
                                                     {t[0], m, t[2], t[3]},
                                                     {t[0], t[1], m, t[3]},
                                                     {t[0], t[1], t[2], m}}};
      for (const auto& s : four)
        clip_tetrahedron(*g, s, [&](CellIndex c, double x) { parts[c] += x; });
      for (const auto& [c, x] : parts)
        EXPECT_NEAR(x, v.count(c) ? v.at(c) : 0.0, 1e-15) << "cell " << c;
    }
  }
}

TEST(ClipTetrahedron, QuarterTurnsPermuteTheCells) {
  // A quarter turn about z maps the symmetric grid onto itself: the cell volumes must follow.
  const Grid g = make_uniform_grid(3, {6, 6, 6}, {-1.5, -1.5, -1.5}, {0.5, 0.5, 0.5});
  const std::array<Vec3, 4> t{Vec3{0.1, -0.7, 0.3}, Vec3{1.2, 0.4, -0.9}, Vec3{-0.8, 1.1, 0.2},
                              Vec3{0.3, 0.2, 1.4}};
  std::array<Vec3, 4> turned;
  for (int i = 0; i < 4; ++i) turned[i] = {-t[i].y, t[i].x, t[i].z};
  const auto a = clip(g, t);
  const auto b = clip(g, turned);
  for (const auto& [c, x] : a) {
    const CellCoord q = g.coord(c);
    const CellIndex image = g.index({5 - q[1], q[0], q[2]});
    EXPECT_NEAR(b.count(image) ? b.at(image) : 0.0, x, 1e-16);
  }
}

TEST(ClipTetrahedron, LargeTetOverManyCells) {
  const Grid g = make_uniform_grid(3, {64, 64, 64}, {-0.3, -0.3, -0.3}, {0.025, 0.025, 0.025});
  const Vec3 axis = Vec3{1, 2, 3} * (1 / std::sqrt(14.0));
  std::array<Vec3, 4> t;
  const auto base = corner_tet({-0.35, -0.35, -0.35}, {0.9, 0.8, 0.85});
  for (int i = 0; i < 4; ++i) t[i] = rotate(base[i], axis, 0.7) + Vec3{0.5, 0.5, 0.5};
  const auto v = clip(g, t);
  EXPECT_GT(v.size(), 1000u);
  EXPECT_NEAR(total(v), signed_volume(t), 1e-15 * signed_volume(t));
}

TEST(ClipTriangle, UnitCornerTriangleSplitIntoKnownPieces) {
  const Grid g = make_uniform_grid(2, {2, 2, 1}, {0, 0, 0}, {0.5, 0.5, 1});
  const auto v = clip2(g, {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}});
  EXPECT_NEAR(v.at(g.index({0, 0, 0})), 0.25, 1e-16);
  EXPECT_NEAR(v.at(g.index({1, 0, 0})), 0.125, 1e-16);
  EXPECT_NEAR(v.at(g.index({0, 1, 0})), 0.125, 1e-16);
  EXPECT_EQ(v.count(g.index({1, 1, 0})), 0u);
  EXPECT_NEAR(total(v), 0.5, 1e-16);
}

TEST(ClipTriangle, SignZIgnoredAndSingleCell) {
  const Grid g = make_uniform_grid(2, {4, 4, 1}, {0, 0, 0}, {1, 1, 1});
  const auto ccw = clip2(g, {Vec3{0.5, 0.5, 3}, Vec3{3.5, 0.7, -2}, Vec3{1.2, 3.1, 7}});
  const auto cw = clip2(g, {Vec3{0.5, 0.5, 0}, Vec3{1.2, 3.1, 0}, Vec3{3.5, 0.7, 0}});
  const double area = ((3.0 * 2.6) - (0.2 * 0.7)) / 2;
  EXPECT_NEAR(total(ccw), area, 1e-15);
  EXPECT_NEAR(total(cw), -area, 1e-15);
  for (const auto& [c, x] : ccw) EXPECT_NEAR(cw.at(c), -x, 1e-15);
  const auto one = clip2(g, {Vec3{1, 1, 0}, Vec3{2, 1, 0}, Vec3{2, 2, 0}});
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one.begin()->first, g.index({1, 1, 0}));
  EXPECT_DOUBLE_EQ(one.begin()->second, 0.5);
  EXPECT_TRUE(clip2(g, {Vec3{0, 0, 0}, Vec3{1, 1, 0}, Vec3{3, 3, 0}}).empty());
}

TEST(ClipTriangle, CornerTrianglesMatchInclusionExclusion) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  const Grid uniform = make_uniform_grid(2, {8, 8, 1}, {-0.5, -0.5, 0}, {0.25, 0.25, 1});
  for (int trial = 0; trial < 30; ++trial) {
    const Grid g = trial < 10 ? uniform : random_grid(2, rng, 5 + trial % 7, -0.5, 1.5);
    // Early trials put vertices and edges on grid nodes and lines.
    const Vec3 o = trial < 5 ? Vec3{-0.25 * (trial % 3), 0.25 * (trial % 2), 0}
                             : Vec3{-0.5 + u(rng), -0.5 + u(rng), 0};
    const double a = trial < 5 ? 0.5 + 0.25 * trial : 0.1 + 1.5 * u(rng);
    const double b = trial < 5 ? 1.0 : 0.1 + 1.5 * u(rng);
    const auto v = clip2(g, {o, o + Vec3{a, 0, 0}, o + Vec3{0, b, 0}});
    long double sum = 0;
    for (CellIndex c = 0; c < g.cell_count(); ++c) {
      const double got = v.count(c) ? v.at(c) : 0.0;
      EXPECT_NEAR(got, corner_triangle_in_box(o, a, b, g.cell_box(g.coord(c))), 1e-15)
          << "cell " << c;
      sum += got;
    }
    EXPECT_NEAR(sum, corner_triangle_in_box(o, a, b, g.bounds()), 1e-15);
  }
}

TEST(ClipTriangle, RotatedSquaresSumToCellOverlapsAndArea) {
  std::mt19937 rng(9);
  const Grid g = random_grid(2, rng, 11, 0, 1);
  // An axis-aligned rectangle as two triangles: cell sums are overlap products.
  const Vec3 lo{0.17, 0.3, 0}, hi{0.8, 0.65, 0};
  std::vector<double> cells(g.cell_count(), 0.0);
  auto add = [&](CellIndex c, double v) { cells[c] += v; };
  clip_triangle(g, {lo, Vec3{hi.x, lo.y, 0}, hi}, add);
  clip_triangle(g, {lo, hi, Vec3{lo.x, hi.y, 0}}, add);
  for (CellIndex c = 0; c < g.cell_count(); ++c)
    EXPECT_NEAR(cells[c], box_overlap({lo, hi}, g.cell_box(g.coord(c)), 2), 1e-15);
  // Rotated: the area is kept to rounding.
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 50; ++trial) {
    const std::array<Vec3, 3> t{Vec3{u(rng), u(rng), 0}, Vec3{u(rng), u(rng), 0},
                                Vec3{u(rng), u(rng), 0}};
    const Vec3 ab = t[1] - t[0], ac = t[2] - t[0];
    const double area = (ab.x * ac.y - ab.y * ac.x) / 2;
    EXPECT_NEAR(total(clip2(g, t)), area, 1e-15);
  }
}

TEST(ClipTetrahedron, LatticeTetsOnGridPlanesAreConsistent) {
  // Vertices mostly on grid nodes and cell midpoints, so that vertices, edges and faces lie on
  // cell planes in every combination; checked against the same tetrahedron cut in four at its
  // centroid, and against its volume when it lies inside the grid.
  const Grid g = make_uniform_grid(3, {8, 8, 8}, {0, 0, 0}, {0.125, 0.125, 0.125});
  std::mt19937 rng(13);
  std::uniform_int_distribution<int> lattice(-2, 18);
  std::uniform_real_distribution<double> u(-0.1, 1.1);
  for (int trial = 0; trial < 4000; ++trial) {
    std::array<Vec3, 4> t;
    for (auto& p : t)
      for (int axis = 0; axis < 3; ++axis)
        p[axis] = trial % 3 == 0 || u(rng) < 0.6 ? lattice(rng) * 0.0625 : u(rng);
    const double volume = signed_volume(t);
    if (volume == 0) continue;
    double longest = 0;
    for (const auto& p : t)
      for (const auto& q : t) longest = std::max(longest, norm(p - q));
    const double scale = std::pow(longest, 3) / 6;
    const auto v = clip(g, t);
    const Vec3 m = (t[0] + t[1] + t[2] + t[3]) * 0.25;
    CellVolumes parts;
    for (int i = 0; i < 4; ++i) {
      auto s = t;
      s[i] = m;
      clip_tetrahedron(g, s, [&](CellIndex c, double x) { parts[c] += x; });
    }
    for (const auto& [c, x] : v) {
      EXPECT_NEAR(x, parts.count(c) ? parts.at(c) : 0.0, 1e-15 * scale) << "trial " << trial;
      EXPECT_GE(x * (volume > 0 ? 1 : -1), -1e-16 * scale) << "trial " << trial;
    }
    for (const auto& [c, x] : parts)
      EXPECT_TRUE(v.count(c) || std::abs(x) <= 1e-15 * scale) << "trial " << trial;
    const bool inside = std::all_of(t.begin(), t.end(), [](const Vec3& p) {
      return p.x >= 0 && p.x <= 1 && p.y >= 0 && p.y <= 1 && p.z >= 0 && p.z <= 1;
    });
    if (inside) {
      EXPECT_NEAR(total(v), volume, 1e-15 * scale) << "trial " << trial;
    }
  }
}

TEST(ClipTriangle, LatticeTrianglesOnGridLinesAreConsistent) {
  const Grid g = make_uniform_grid(2, {8, 8, 1}, {0, 0, 0}, {0.125, 0.125, 1});
  std::mt19937 rng(17);
  std::uniform_int_distribution<int> lattice(-2, 18);
  std::uniform_real_distribution<double> u(-0.1, 1.1);
  for (int trial = 0; trial < 4000; ++trial) {
    std::array<Vec3, 3> t;
    for (auto& p : t)
      for (int axis = 0; axis < 2; ++axis)
        p[axis] = trial % 3 == 0 || u(rng) < 0.6 ? lattice(rng) * 0.0625 : u(rng);
    const Vec3 ab = t[1] - t[0], ac = t[2] - t[0];
    const double area = (ab.x * ac.y - ab.y * ac.x) / 2;
    if (area == 0) continue;
    const double longest = std::max({norm(ab), norm(ac), norm(t[2] - t[1])});
    const double scale = longest * longest / 2;
    const auto v = clip2(g, t);
    const Vec3 m = (t[0] + t[1] + t[2]) * (1.0 / 3);
    CellVolumes parts;
    for (int i = 0; i < 3; ++i) {
      auto s = t;
      s[i] = m;
      clip_triangle(g, s, [&](CellIndex c, double x) { parts[c] += x; });
    }
    for (const auto& [c, x] : v) {
      EXPECT_NEAR(x, parts.count(c) ? parts.at(c) : 0.0, 1e-15 * scale) << "trial " << trial;
      EXPECT_GE(x * (area > 0 ? 1 : -1), -1e-16 * scale) << "trial " << trial;
    }
    const bool inside = std::all_of(t.begin(), t.end(), [](const Vec3& p) {
      return p.x >= 0 && p.x <= 1 && p.y >= 0 && p.y <= 1;
    });
    if (inside) {
      EXPECT_NEAR(total(v), area, 1e-15 * scale) << "trial " << trial;
    }
  }
}

// Grid::locate guesses from the mean spacing and walks; it must answer as the binary search does.
int locate_by_search(const Grid& g, int axis, double x) {
  const auto& n = g.nodes[axis];
  const int i = int(std::upper_bound(n.begin(), n.end(), x) - n.begin()) - 1;
  return std::clamp(i, 0, int(n.size()) - 2);
}

TEST(GridLocate, MatchesTheBinarySearch) {
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> u(-0.3, 1.3);
  for (int trial = 0; trial < 20; ++trial) {
    Grid g = random_grid(3, rng, 3 + trial * 3, 0, 1);
    if (trial % 4 == 0) {  // strongly graded: the guess is far off
      for (double& x : g.nodes[0]) x = x * x * x;
    }
    for (int axis = 0; axis < 3; ++axis) {
      for (double x : g.nodes[axis]) {
        EXPECT_EQ(g.locate(axis, x), locate_by_search(g, axis, x));
        EXPECT_EQ(g.locate(axis, std::nextafter(x, -1.0)),
                  locate_by_search(g, axis, std::nextafter(x, -1.0)));
        EXPECT_EQ(g.locate(axis, std::nextafter(x, 2.0)),
                  locate_by_search(g, axis, std::nextafter(x, 2.0)));
      }
      for (int k = 0; k < 200; ++k) {
        const double x = u(rng);
        EXPECT_EQ(g.locate(axis, x), locate_by_search(g, axis, x));
      }
      for (const double x : {-INFINITY, INFINITY, NAN})
        EXPECT_EQ(g.locate(axis, x), locate_by_search(g, axis, x));
    }
  }
}
