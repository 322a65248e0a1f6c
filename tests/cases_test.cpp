// The analytic cases and their exact building blocks: totals against closed forms computed here
// independently of the generators, validity, sizes, names, determinism and refusals.
#include "vamir/cases/cases.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <set>

#include "vamir/cases/measure.h"
#include "vamir/cases/models.h"
#include "vamir/cases/polytope.h"
#include "vamir/error.h"
#include "vamir/limits.h"
#include "vamir/validate.h"

using namespace vamir;

namespace {

constexpr double pi = std::numbers::pi;

double ball_volume(double r) { return 4.0 / 3.0 * pi * r * r * r; }

// Material volumes summed in extended precision: a plain double sum over 10^5 cells carries
// rounding bias of about 1e-13, more than the fractions' own errors.
std::vector<double> material_volumes(const Problem& p) {
  std::vector<long double> sum(p.materials.size(), 0.0L);
  for (CellIndex c = 0; c < p.grid.cell_count(); ++c)
    for (const MaterialFraction& e : p.fractions.cell(c))
      sum[e.material] += (long double)e.fraction * p.grid.cell_volume(c);
  return {sum.begin(), sum.end()};
}

// Area of the disk of radius^2 = r2 about the origin beyond x >= a and y >= b (any signs), by the
// closed form of its quadrant pieces: an independent formula from the Green's-theorem one.
long double disk_quadrant(long double a, long double b, long double r2) {
  if (r2 <= 0) return 0;
  if (a < 0) return 2 * disk_quadrant(0, b, r2) - disk_quadrant(-a, b, r2);
  if (b < 0) return 2 * disk_quadrant(a, 0, r2) - disk_quadrant(a, -b, r2);
  if (a * a + b * b >= r2) return 0;
  const long double x = std::sqrt(r2 - b * b), y = std::sqrt(r2 - a * a);
  return 0.5L * r2 * (std::atan2(x, b) - std::atan2(a, y)) - 0.5L * (b * x + a * y) + a * b;
}

long double disk_rect_reference(const Rect& r, const Disk& d, long double r2) {
  const long double x0 = r.x0 - d.x, x1 = r.x1 - d.x, y0 = r.y0 - d.y, y1 = r.y1 - d.y;
  return disk_quadrant(x0, y0, r2) - disk_quadrant(x1, y0, r2) - disk_quadrant(x0, y1, r2) +
         disk_quadrant(x1, y1, r2);
}

// Adaptive Simpson quadrature in long double.
template <class F>
long double simpson(const F& f, long double a, long double b, long double fa, long double fm,
                    long double fb, long double whole, long double tolerance, int depth) {
  const long double m = (a + b) / 2, lm = (a + m) / 2, rm = (m + b) / 2;
  const long double flm = f(lm), frm = f(rm);
  const long double left = (m - a) / 6 * (fa + 4 * flm + fm),
                    right = (b - m) / 6 * (fm + 4 * frm + fb);
  if (depth <= 0 || std::abs(left + right - whole) < 15 * tolerance)
    return left + right + (left + right - whole) / 15;
  return simpson(f, a, m, fa, flm, fm, left, tolerance / 2, depth - 1) +
         simpson(f, m, b, fm, frm, fb, right, tolerance / 2, depth - 1);
}

template <class F>
long double integrate(const F& f, long double a, long double b, long double tolerance) {
  const long double fa = f(a), fb = f(b), fm = f((a + b) / 2);
  return simpson(f, a, b, fa, fm, fb, (b - a) / 6 * (fa + 4 * fm + fb), tolerance, 50);
}

// Ball-box volume as the integral over z of the disk-rectangle area of each slice.
double ball_box_reference(const Vec3& c, double radius, const Box& box) {
  const long double z0 = std::max<long double>(box.lo.z, c.z - radius);
  const long double z1 = std::min<long double>(box.hi.z, c.z + radius);
  if (z1 <= z0) return 0;
  const Rect rect{box.lo.x, box.lo.y, box.hi.x, box.hi.y};
  const auto slice = [&](long double z) {
    const long double dz = z - c.z;
    return disk_rect_reference(rect, {c.x, c.y, radius}, (long double)radius * radius - dz * dz);
  };
  return double(integrate(slice, z0, z1, 1e-19L * (z1 - z0)));
}

// Area of a circular segment cut by a chord of a circle of radius r between points p and q.
double segment_area(const Disk& d, double px, double py, double qx, double qy) {
  const double angle = std::abs(std::atan2((px - d.x) * (qy - d.y) - (py - d.y) * (qx - d.x),
                                           (px - d.x) * (qx - d.x) + (py - d.y) * (qy - d.y)));
  return d.radius * d.radius / 2 * (angle - std::sin(angle));
}

double polygon_area(const std::vector<std::array<double, 2>>& p) {
  double twice = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % p.size()];
    twice += a[0] * b[1] - b[0] * a[1];
  }
  return std::abs(twice) / 2;
}

// Where a circle crosses the line x = const (upper or lower branch) or y = const.
double circle_y_at(const Disk& d, double x, int branch) {
  return d.y + branch * std::sqrt(d.radius * d.radius - (x - d.x) * (x - d.x));
}
double circle_x_at(const Disk& d, double y, int branch) {
  return d.x + branch * std::sqrt(d.radius * d.radius - (y - d.y) * (y - d.y));
}

}  // namespace

// --- building blocks ---------------------------------------------------------------------------

TEST(BallBoxVolume, KnownTotals) {
  const Box unit{{0, 0, 0}, {1, 1, 1}};
  EXPECT_NEAR(ball_box_volume({0.5, 0.5, 0.5}, 0.3, unit), ball_volume(0.3), 1e-16);
  EXPECT_NEAR(ball_box_volume({0, 0, 0}, 1, unit), ball_volume(1) / 8, 1e-15);
  EXPECT_NEAR(ball_box_volume({0, 0.5, 0.5}, 0.25, unit), ball_volume(0.25) / 2, 1e-16);
  // A cap of height h: pi h^2 (3r - h) / 3.
  EXPECT_NEAR(ball_box_volume({0.5, 0.5, 1.2}, 0.5, unit), pi * 0.09 * (1.5 - 0.3) / 3, 1e-16);
  EXPECT_EQ(ball_box_volume({3, 3, 3}, 1, unit), 0.0);
  EXPECT_EQ(ball_box_volume({0.5, 0.5, 0.5}, 2, unit), 1.0);
  EXPECT_EQ(ball_box_volume({0.5, 0.5, 0.5}, 0, unit), 0.0);
}

TEST(BallBoxVolume, MatchesSliceQuadratureOnRandomBoxes) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> where(-1.2, 1.2), size(0.02, 0.4);
  double worst = 0;
  for (int t = 0; t < 80; ++t) {
    Vec3 lo{where(rng), where(rng), where(rng)};
    if (t % 2 == 0) lo = lo * (1 / norm(lo));  // a corner on the sphere: the ill-conditioned case
    const double h = size(rng);
    const Box box{lo, lo + Vec3{h, h * 0.7, h * 1.3}};
    const double exact = ball_box_volume({0, 0, 0}, 1, box);
    worst = std::max(worst, std::abs(exact - ball_box_reference({0, 0, 0}, 1, box)) / (h * h * h));
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(BallBoxVolume, CellsOfTheSpheresCaseSumToTheBall) {
  // Every cell of a 40^3 grid: small boxes, where the closed form's cancellation is largest.
  const double r = 6 / 13.0;
  long double sum = 0;
  for (int k = 0; k < 40; ++k)
    for (int j = 0; j < 40; ++j)
      for (int i = 0; i < 40; ++i)
        sum += ball_box_volume(
            {0.5, 0.5, 0.5}, r,
            {{i / 40.0, j / 40.0, k / 40.0}, {(i + 1) / 40.0, (j + 1) / 40.0, (k + 1) / 40.0}});
  EXPECT_NEAR(double(sum), ball_volume(r), 1e-15);
}

TEST(DiskRectangleArea, MatchesQuadrantFormula) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> where(-1, 1), size(0.01, 0.5), radius(0.05, 1.5);
  double worst = 0;
  for (int t = 0; t < 2000; ++t) {
    const Disk d{where(rng), where(rng), radius(rng)};
    const double x = where(rng), y = where(rng), w = size(rng), h = size(rng);
    const Rect rect{x, y, x + w, y + h};
    const double reference = double(disk_rect_reference(rect, d, (long double)d.radius * d.radius));
    worst = std::max(worst, std::abs(disk_rectangle_area(rect, d) - reference) / (w * h));
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(DiskRectangleArea, LensOfTwoDisks) {
  const std::array<Disk, 2> disks = {Disk{0, 0, 1}, Disk{1, 0, 1}};
  const double lens = 2 * (pi / 3 - std::sqrt(3.0) / 4);
  EXPECT_NEAR(disks_rectangle_area({-2, -2, 2, 2}, disks), lens, 1e-15);
  // Additivity over a split of the rectangle, cutting through the lens and its corners.
  double parts = 0;
  const double xs[] = {-2, 0.1, 0.5, 0.77, 2}, ys[] = {-2, -0.6, 0, 0.3, 2};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      parts += disks_rectangle_area({xs[i], ys[j], xs[i + 1], ys[j + 1]}, disks);
  EXPECT_NEAR(parts, lens, 1e-14);
  EXPECT_NEAR(disks_rectangle_area({0.4, -0.1, 0.6, 0.1}, disks), 0.2 * 0.2, 1e-16);
  EXPECT_EQ(disks_rectangle_area({5, 5, 6, 6}, disks), 0.0);
}

TEST(DiskRectangleArea, RandomLensesSplitIntoCells) {
  // The lens of two random overlapping disks in closed form, against the sum over a random
  // 4 x 4 split of a rectangle holding it: every arc and chord case of the cells' boundaries.
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(0, 1);
  for (int t = 0; t < 300; ++t) {
    const Disk a{u(rng), u(rng), 0.2 + u(rng)}, b{u(rng), u(rng), 0.2 + u(rng)};
    const double d = std::hypot(a.x - b.x, a.y - b.y);
    if (d >= a.radius + b.radius || d <= std::abs(a.radius - b.radius)) continue;
    const double r1 = a.radius, r2 = b.radius;
    const double lens =
        r1 * r1 * std::acos((d * d + r1 * r1 - r2 * r2) / (2 * d * r1)) +
        r2 * r2 * std::acos((d * d + r2 * r2 - r1 * r1) / (2 * d * r2)) -
        0.5 * std::sqrt((-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2));
    std::array<double, 5> xs{-2, u(rng), u(rng), u(rng), 3}, ys{-2, u(rng), u(rng), u(rng), 3};
    std::sort(xs.begin(), xs.end());
    std::sort(ys.begin(), ys.end());
    const std::array<Disk, 2> disks{a, b};
    double parts = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        parts += disks_rectangle_area({xs[i], ys[j], xs[i + 1], ys[j + 1]}, disks);
    ASSERT_NEAR(parts, lens, 1e-13) << "trial " << t;
  }
}

TEST(ConvexPolytope, ExactVolumes) {
  const Box unit{{0, 0, 0}, {1, 1, 1}};
  EXPECT_DOUBLE_EQ(clipped_box_volume({{0, 0, 0}, {1, 2, 3}}, {}), 6.0);
  const HalfSpace corner[] = {{{1, 1, 1}, 1}};
  EXPECT_NEAR(clipped_box_volume(unit, corner), 1.0 / 6, 1e-16);
  // |x| + |y| + |z| <= 1: the octahedron, 4/3.
  std::vector<HalfSpace> octahedron;
  for (int s = 0; s < 8; ++s)
    octahedron.push_back({{s & 1 ? -1.0 : 1.0, s & 2 ? -1.0 : 1.0, s & 4 ? -1.0 : 1.0}, 1});
  EXPECT_NEAR(clipped_box_volume({{-1, -1, -1}, {1, 1, 1}}, octahedron), 4.0 / 3, 1e-15);
  // Any plane through the centre halves the cube; a half-space and its complement add up.
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g;
  for (int t = 0; t < 100; ++t) {
    const Vec3 n{g(rng), g(rng), g(rng)};
    const HalfSpace half[] = {{n, dot(n, {0.5, 0.5, 0.5})}};
    EXPECT_NEAR(clipped_box_volume(unit, half), 0.5, 1e-15);
    const double offset = 0.3 * g(rng) + dot(n, {0.5, 0.5, 0.5});
    const HalfSpace a[] = {{n, offset}}, b[] = {{-n, -offset}};
    EXPECT_NEAR(clipped_box_volume(unit, a) + clipped_box_volume(unit, b), 1.0, 1e-15);
  }
  // A plane through a vertex and along faces leaves the counts consistent.
  const HalfSpace on_faces[] = {{{1, 0, 0}, 1}, {{1, 0, 0}, 0.5}, {{1, 1, 0}, 1}, {{0, 0, 1}, 1}};
  EXPECT_NEAR(clipped_box_volume(unit, on_faces), 0.375, 1e-16);
  const HalfSpace outside[] = {{{1, 0, 0}, -1}};
  EXPECT_EQ(clipped_box_volume(unit, outside), 0.0);
}

// --- the registry ------------------------------------------------------------------------------

TEST(Cases, NamesAndDescriptions) {
  const std::vector<std::string> names = case_names();
  const std::vector<std::string> expected = {"sphere-box",  "spheres", "letter-a", "junction",
                                             "heightfield", "swirler", "bubble",   "voronoi"};
  EXPECT_EQ(names, expected);
  for (const auto& name : names) EXPECT_FALSE(case_description(name).empty()) << name;
  EXPECT_NE(case_description("spheres").find("shell5"), std::string::npos);
}

TEST(Cases, UnknownNameListsTheKnownOnes) {
  try {
    generate_case("sphere");
    FAIL();
  } catch (const UsageError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'sphere'"), std::string::npos);
    EXPECT_NE(what.find("sphere-box"), std::string::npos);
    EXPECT_NE(what.find("voronoi"), std::string::npos);
  }
  EXPECT_THROW(case_description("nope"), UsageError);
}

TEST(Cases, RefusesAbsurdSizesBeforeAllocating) {
  EXPECT_THROW(generate_case("spheres", {.resolution = -3}), UsageError);
  EXPECT_THROW(generate_case("spheres", {.resolution = 1 << 20}), UsageError);
  EXPECT_THROW(generate_case("spheres", {.resolution = 1000}), UsageError);  // 10^9 cells
  EXPECT_THROW(generate_case("letter-a", {.resolution = 20000}), UsageError);
  EXPECT_THROW(generate_case("heightfield", {.resolution = 6000}), UsageError);
  EXPECT_THROW(generate_case("voronoi", {.resolution = 4, .materials = -1}), UsageError);
  EXPECT_THROW(generate_case("voronoi", {.resolution = 4, .materials = max_voronoi_sites + 1}),
               UsageError);
  EXPECT_THROW(generate_case("junction", {.materials = 3}), UsageError);
  EXPECT_NO_THROW(generate_case("junction", {.resolution = 4, .materials = 4}));
}

TEST(Cases, EveryCaseIsValidNamedAndSized) {
  struct Expect {
    std::string name;
    int resolution;
    CellCoord cells;
    int materials;
    int dimension;
  };
  const std::vector<Expect> all = {
      {"sphere-box", 8, {8, 8, 8}, 3, 3},      {"spheres", 9, {9, 9, 9}, 6, 3},
      {"letter-a", 0, {20, 20, 1}, 2, 2},      {"junction", 0, {20, 20, 1}, 4, 2},
      {"heightfield", 12, {12, 12, 10}, 2, 3}, {"swirler", 8, {8, 8, 8}, 2, 3},
      {"bubble", 8, {8, 8, 8}, 2, 3},          {"voronoi", 6, {6, 6, 6}, 8, 3},
  };
  for (const Expect& e : all) {
    Problem p = generate_case(e.name, {.resolution = e.resolution});
    EXPECT_EQ(p.grid.cells(), e.cells) << e.name;
    EXPECT_EQ(p.grid.dimension, e.dimension) << e.name;
    ASSERT_EQ(p.material_count(), e.materials) << e.name;
    EXPECT_EQ(std::set<std::string>(p.materials.begin(), p.materials.end()).size(),
              p.materials.size())
        << e.name;
    for (const auto& m : p.materials) EXPECT_FALSE(m.empty()) << e.name;
    const ValidationReport report = validate(p, e.name);
    EXPECT_LT(report.max_sum_deviation, 1e-14) << e.name;
    EXPECT_GT(summarize(p).mixed_cells, 0) << e.name;
  }
}

TEST(Cases, DeterministicWhateverTheThreadCount) {
  for (const std::string name : {"spheres", "swirler", "voronoi"}) {
    const CaseOptions options{.resolution = 12, .materials = 0, .random_seed = 3};
    const Problem parallel = generate_case(name, options);
    Problem serial;
    {
      tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
      serial = generate_case(name, options);
    }
    for (CellIndex c = 0; c < parallel.grid.cell_count(); ++c) {
      const auto a = parallel.fractions.cell(c);
      const auto b = serial.fractions.cell(c);
      ASSERT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end())) << name << " cell " << c;
    }
  }
}

// --- totals against closed forms ---------------------------------------------------------------

TEST(SphereBox, TotalsAtTheDefaultResolution) {
  const Problem p = generate_case("sphere-box");
  EXPECT_EQ(p.grid.cells(), (CellCoord{64, 64, 64}));
  const auto v = material_volumes(p);
  const double sphere = ball_volume(0.2);
  EXPECT_NEAR(v[2], sphere, 1e-13);
  EXPECT_NEAR(v[1], 0.064 - sphere / 8, 1e-13);
  EXPECT_NEAR(v[0], 1 - 0.064 - sphere + sphere / 8, 1e-13);
  EXPECT_EQ(summarize(p).max_materials_per_cell, 3);
}

TEST(Spheres, ShellVolumesAtTheDefaultResolution) {
  const Problem p = generate_case("spheres");
  EXPECT_EQ(p.grid.cells(), (CellCoord{64, 64, 64}));
  const auto v = material_volumes(p);
  double inner = 0;
  for (int i = 0; i < 5; ++i) {
    const double ball = ball_volume(models::spheres_radii[i]);
    EXPECT_NEAR(v[i + 1], ball - inner, 1e-13) << "shell " << i + 1;
    inner = ball;
  }
  EXPECT_NEAR(v[0], 1 - inner, 1e-13);
}

TEST(Bubble, LiquidBelowTheSurfaceMinusTheBubble) {
  const Problem p = generate_case("bubble", {.resolution = 50});
  const auto v = material_volumes(p);
  const double liquid = models::bubble_surface_z - ball_volume(models::bubble_radius);
  EXPECT_NEAR(v[1], liquid, 1e-14);
  EXPECT_NEAR(v[0], 1 - liquid, 1e-14);
  // The film between the bubble's top (z = 0.70) and the surface (0.72) is one layer of cells
  // here: the column through the centre goes bubble, liquid, gas.
  const auto at = [&](int k, MaterialId m) { return p.fractions.of(p.grid.index({25, 25, k}), m); };
  EXPECT_GT(at(34, 0), 0.9);
  EXPECT_EQ(at(35, 1), 1.0);
  EXPECT_EQ(at(36, 0), 1.0);
}

TEST(Junction, RegionAreasInClosedForm) {
  const std::array<Disk, 2> d = models::junction_disks();
  // Boundary points on the square's sides: the first circle leaves through the bottom and top,
  // the second through the left and right.
  const double first_bottom = circle_x_at(d[0], 0, 1), first_top = circle_x_at(d[0], 1, 1);
  const double second_left = circle_y_at(d[1], 0, 1), second_right = circle_y_at(d[1], 1, 1);
  const double first = polygon_area({{0, 0}, {first_bottom, 0}, {first_top, 1}, {0, 1}}) +
                       segment_area(d[0], first_bottom, 0, first_top, 1);
  const double second = polygon_area({{0, 0}, {1, 0}, {1, second_right}, {0, second_left}}) +
                        segment_area(d[1], 1, second_right, 0, second_left);
  // The lens in the square: corner (0, 0), the first arc up to the junction, the second arc back
  // to the left side.
  const Vec3 j = models::junction_point;
  const double both = polygon_area({{0, 0}, {first_bottom, 0}, {j.x, j.y}, {0, second_left}}) +
                      segment_area(d[0], first_bottom, 0, j.x, j.y) +
                      segment_area(d[1], j.x, j.y, 0, second_left);
  for (const int n : {20, 37}) {
    const auto v = material_volumes(generate_case("junction", {.resolution = n}));
    EXPECT_NEAR(v[3], both, 1e-14) << n;
    EXPECT_NEAR(v[1], first - both, 1e-14) << n;
    EXPECT_NEAR(v[2], second - both, 1e-14) << n;
    EXPECT_NEAR(v[0], 1 - first - second + both, 1e-14) << n;
  }
  // As in the paper, the junction is inside a cell of the default grid: four materials meet there.
  const Problem p = generate_case("junction");
  EXPECT_EQ(material_count(p.fractions.cell(p.grid.index({10, 10, 0}))), 4);
  EXPECT_EQ(summarize(p).max_materials_per_cell, 4);
}

TEST(LetterA, MissingFontIsAnInputError) {
  try {
    models::letter_a_outline("no/such/DejaVuSerif.ttf");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("fonts-dejavu-core"), std::string::npos);
  }
}

TEST(LetterA, AreaOfTheOutlineWithItsCounterAsAHole) {
  const auto outline = models::letter_a_outline();
  ASSERT_GE(outline.size(), 2u);
  double signed_total = 0, largest = 0;
  for (const auto& contour : outline) {
    double twice = 0;
    for (std::size_t i = 0; i < contour.size(); ++i) {
      const Vec3 a = contour[i], b = contour[(i + 1) % contour.size()];
      twice += a.x * b.y - b.x * a.y;
    }
    signed_total += twice / 2;
    largest = std::max(largest, std::abs(twice / 2));
  }
  const double letter = std::abs(signed_total);
  EXPECT_LT(letter, largest - 0.01);  // the counter is subtracted

  const Problem p = generate_case("letter-a");
  EXPECT_EQ(p.grid.cells(), (CellCoord{20, 20, 1}));
  EXPECT_NEAR(material_volumes(p)[1], letter, 1e-14);
  EXPECT_NEAR(material_volumes(generate_case("letter-a", {.resolution = 53}))[1], letter, 1e-14);

  // The glyph fills most of the square, and the counter holds an empty cell enclosed above and
  // below by letter.
  int lo_i = 20, hi_i = -1, lo_j = 20, hi_j = -1;
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 20; ++i)
      if (p.fractions.of(p.grid.index({i, j, 0}), 1) > 0)
        lo_i = std::min(lo_i, i), hi_i = std::max(hi_i, i), lo_j = std::min(lo_j, j),
        hi_j = std::max(hi_j, j);
  EXPECT_GE(hi_i - lo_i + 1, 18);
  EXPECT_GE(hi_j - lo_j + 1, 18);
  bool found_counter = false;
  for (int i = 0; i < 20 && !found_counter; ++i) {
    for (int j = 1; j < 19 && !found_counter; ++j) {
      if (p.fractions.of(p.grid.index({i, j, 0}), 1) != 0) continue;
      bool below = false, above = false;
      for (int k = 0; k < j; ++k) below = below || p.fractions.of(p.grid.index({i, k, 0}), 1) > 0.5;
      for (int k = j + 1; k < 20; ++k)
        above = above || p.fractions.of(p.grid.index({i, k, 0}), 1) > 0.5;
      bool left = false, right = false;
      for (int k = 0; k < i; ++k) left = left || p.fractions.of(p.grid.index({k, j, 0}), 1) > 0.5;
      for (int k = i + 1; k < 20; ++k)
        right = right || p.fractions.of(p.grid.index({k, j, 0}), 1) > 0.5;
      found_counter = below && above && left && right;
    }
  }
  EXPECT_TRUE(found_counter);
}

TEST(Heightfield, GroundIsTheIntegralOfThePiecewiseLinearTerrain) {
  const Problem p = generate_case("heightfield");
  EXPECT_EQ(p.grid.cells(), (CellCoord{258, 258, 10}));
  EXPECT_FALSE(p.grid.is_uniform());
  EXPECT_DOUBLE_EQ(p.grid.nodes[2].back(), models::heightfield_depth);
  for (const int n : {258, 31}) {
    const Problem q = n == 258 ? std::move(p) : generate_case("heightfield", {.resolution = n});
    // Each footprint triangle holds half the footprint times the mean of its three heights.
    long double ground = 0;
    const auto h = [&](int i, int j) {
      return models::heightfield_terrain(double(i) / n, double(j) / n);
    };
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        ground += 0.5 / (double(n) * n) *
                  ((h(i, j) + h(i + 1, j) + h(i + 1, j + 1)) / 3 +
                   (h(i, j) + h(i + 1, j + 1) + h(i, j + 1)) / 3);
    const auto v = material_volumes(q);
    EXPECT_NEAR(v[1], double(ground), 1e-15) << n;
    EXPECT_NEAR(v[0], models::heightfield_depth - double(ground), 1e-15) << n;
  }
}

TEST(Swirler, PartsAddUpAndAreThinnerThanACell) {
  const models::SwirlerModel& m = models::swirler_model;
  const double quarter = pi / 4;
  const double shell = quarter * (m.shell_outer * m.shell_outer - m.shell_inner * m.shell_inner) *
                       (m.shell_top - m.shell_bottom);
  const double ring = quarter * (m.ring_outer * m.ring_outer - m.ring_inner * m.ring_inner) *
                      (m.ring_top - m.ring_bottom);
  const auto holes = models::swirler_holes(m);
  const double screen = (quarter * m.ring_inner * m.ring_inner -
                         double(holes.size()) * pi * m.hole_radius * m.hole_radius) *
                        (m.screen_top - m.screen_bottom);
  // The blades' parts in the unit cube, each clipped whole (not cell by cell).
  const Box unit{{0, 0, 0}, {1, 1, 1}};
  double blades = 0;
  int blades_inside = 0;
  for (const auto& blade : models::swirler_blades(m)) {
    const double hull = clipped_box_volume(unit, blade.hull);
    std::vector<HalfSpace> inner = blade.hull;
    inner.insert(inner.end(), blade.ring_sides.begin(), blade.ring_sides.end());
    const double volume = hull - clipped_box_volume(unit, inner);
    blades += volume;
    if (volume > 0) {
      ++blades_inside;
      // A flat plate: thickness times height / cos(angle) times its radial length, roughly.
      const double plate = m.blade_thickness * (m.ring_top - m.ring_bottom) /
                           std::cos(m.blade_angle) * (m.shell_inner - m.ring_outer);
      EXPECT_NEAR(volume / plate, 1, 0.05);
    }
  }
  EXPECT_EQ(blades_inside, 3);
  for (const int n : {64, 27}) {
    const Problem p = generate_case("swirler", {.resolution = n});
    const auto v = material_volumes(p);
    EXPECT_NEAR(v[1], shell + ring + screen + blades, 1e-13) << n;
    EXPECT_NEAR(v[0] + v[1], 1, 1e-13) << n;
  }
  // Blades and the screen never fill a cell at 64^3: the cells between ring and shell at the
  // blades' heights, and those of the screen's layer, are all mixed or gas.
  const Problem p = generate_case("swirler");
  double blade_max = 0, screen_max = 0;
  for (int k = 0; k < 64; ++k)
    for (int j = 0; j < 64; ++j)
      for (int i = 0; i < 64; ++i) {
        const Box b = p.grid.cell_box({i, j, k});
        const double r_lo = std::hypot(b.lo.x, b.lo.y), r_hi = std::hypot(b.hi.x, b.hi.y);
        const double f = p.fractions.of(p.grid.index({i, j, k}), 1);
        if (b.lo.z >= m.ring_bottom && b.hi.z <= m.ring_top && r_lo > m.ring_outer &&
            r_hi < m.shell_inner)
          blade_max = std::max(blade_max, f);
        if (b.lo.z < m.screen_top && b.hi.z > m.screen_bottom && r_hi < m.ring_inner - 0.02)
          screen_max = std::max(screen_max, f);
      }
  EXPECT_GT(blade_max, 0.3);
  EXPECT_LT(blade_max, 0.95);
  EXPECT_GT(screen_max, 0.3);
  EXPECT_LT(screen_max, 0.99);
}

TEST(Swirler, CellsAgreeWithPointSampling) {
  // An independent inside test of the same model, sampled on a fine lattice in a few cells
  // crossed by a blade, the ring or the screen.
  const models::SwirlerModel& m = models::swirler_model;
  const auto blades = models::swirler_blades(m);
  const auto holes = models::swirler_holes(m);
  const auto in_half = [](const HalfSpace& h, const Vec3& p) {
    return dot(h.normal, p) <= h.offset;
  };
  const auto inside = [&](const Vec3& p) {
    const double r = std::hypot(p.x, p.y);
    if (p.z >= m.shell_bottom && p.z <= m.shell_top && r >= m.shell_inner && r <= m.shell_outer)
      return true;
    if (p.z >= m.ring_bottom && p.z <= m.ring_top && r >= m.ring_inner && r <= m.ring_outer)
      return true;
    if (p.z >= m.screen_bottom && p.z <= m.screen_top && r <= m.ring_inner) {
      for (const Disk& h : holes)
        if (std::hypot(p.x - h.x, p.y - h.y) <= h.radius) return false;
      return true;
    }
    for (const auto& blade : blades) {
      if (!std::all_of(blade.hull.begin(), blade.hull.end(),
                       [&](auto& h) { return in_half(h, p); }))
        continue;
      if (!std::all_of(blade.ring_sides.begin(), blade.ring_sides.end(),
                       [&](auto& h) { return in_half(h, p); }))
        return true;
    }
    return false;
  };
  // The first mixed cells of each kind: blades (between ring and shell at the ring's heights),
  // the screen's layer, the ring.
  const Problem p = generate_case("swirler", {.resolution = 32});
  std::vector<CellCoord> cells;
  int blade_cells = 0, screen_cells = 0, ring_cells = 0;
  for (CellIndex c = 0; c < p.grid.cell_count(); ++c) {
    if (!is_mixed(p.fractions.cell(c))) continue;
    const Box b = p.grid.cell_box(p.grid.coord(c));
    const double r_lo = std::hypot(b.lo.x, b.lo.y), r_hi = std::hypot(b.hi.x, b.hi.y);
    const bool ring_heights = b.lo.z >= m.ring_bottom && b.hi.z <= m.ring_top;
    int* kind = nullptr;
    if (ring_heights && r_lo > m.ring_outer && r_hi < m.shell_inner) kind = &blade_cells;
    if (b.lo.z < m.screen_top && b.hi.z > m.screen_bottom && r_hi < m.ring_inner - 0.02)
      kind = &screen_cells;
    if (ring_heights && r_lo < m.ring_inner && r_hi > m.ring_outer) kind = &ring_cells;
    if (kind && *kind < 3) {
      ++*kind;
      cells.push_back(p.grid.coord(c));
    }
  }
  EXPECT_EQ(cells.size(), 9u);
  for (const CellCoord& c : cells) {
    const Box b = p.grid.cell_box(c);
    const int n = 60;
    int hits = 0;
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
          hits += inside(b.lo + Vec3{(i + 0.5) / n * (b.hi.x - b.lo.x),
                                     (j + 0.5) / n * (b.hi.y - b.lo.y),
                                     (k + 0.5) / n * (b.hi.z - b.lo.z)});
    EXPECT_NEAR(p.fractions.of(p.grid.index(c), 1), double(hits) / (n * n * n), 0.01)
        << c[0] << "," << c[1] << "," << c[2];
  }
}

TEST(Voronoi, RegionsMatchWholeCubeClipping) {
  for (const int k : {8, 150}) {
    const CaseOptions options{.resolution = k == 8 ? 20 : 12, .materials = k, .random_seed = 42};
    const Problem p = generate_case("voronoi", options);
    ASSERT_EQ(p.material_count(), k);
    EXPECT_EQ(p.materials[0], "region0");
    const auto v = material_volumes(p);
    const std::vector<Vec3> sites = models::voronoi_sites(k, 42);
    double total = 0;
    for (int i = 0; i < k; ++i) {
      std::vector<HalfSpace> bisectors;
      for (int j = 0; j < k; ++j)
        if (j != i)
          bisectors.push_back(
              {sites[j] - sites[i], dot(sites[j] - sites[i], (sites[i] + sites[j]) * 0.5)});
      const double region = clipped_box_volume({{0, 0, 0}, {1, 1, 1}}, bisectors);
      EXPECT_NEAR(v[i], region, 1e-13) << "region " << i << " of " << k;
      total += v[i];
    }
    EXPECT_NEAR(total, 1, 1e-13);
    if (k == 150) {
      EXPECT_GE(summarize(p).max_materials_per_cell, 4);
    }
  }
}

TEST(Voronoi, SeedsChangeTheSitesDeterministically) {
  const auto a = models::voronoi_sites(5, 1), b = models::voronoi_sites(5, 1),
             c = models::voronoi_sites(5, 2);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  for (const Vec3& s : a)
    for (int axis = 0; axis < 3; ++axis) EXPECT_TRUE(s[axis] >= 0 && s[axis] < 1);
  const Problem one = generate_case("voronoi", {.resolution = 5, .materials = 1});
  EXPECT_EQ(summarize(one).mixed_cells, 0);
}
