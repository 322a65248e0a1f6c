// The truths of the cases built of planes, spheres, circles and cylinders (truth/case_truth.h):
// their areas and enclosed volumes against closed forms and the generators' own totals, the
// tessellation bound, their independence of the grid, and the distance of reconstructions to
// them.
#include "vamir/truth/case_truth.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "vamir/api/reconstruct.h"
#include "vamir/cases/cases.h"
#include "vamir/cases/models.h"
#include "vamir/error.h"
#include "vamir/metric/score.h"
#include "vamir/truth/interface_distance.h"

namespace vamir {
namespace {

constexpr double pi = std::numbers::pi;

// The tessellation bound of a truth built on `problem`'s uniform grid, world units.
double tolerance(const Problem& problem) {
  return truth_tolerance_cells * (problem.grid.nodes[0][1] - problem.grid.nodes[0][0]);
}

// Each material's volume (area in 2D) in the generated fractions.
std::vector<double> given_volumes(const Problem& p) {
  std::vector<double> v(p.material_count(), 0.0);
  for (CellIndex c = 0; c < p.grid.cell_count(); ++c)
    for (const MaterialFraction& f : p.fractions.cell(c))
      v[f.material] += f.fraction * p.grid.cell_volume(c);
  return v;
}

// The divergence theorem over the faces bounding `m` (their normals point to the front): the
// volume (area in 2D) the faces enclose, plus nothing for faces on the planes x = 0, y = 0,
// z = 0, which contribute zero.
double enclosed(const Reconstruction& r, MaterialId m) {
  double sum = 0;
  for (const Face& f : r.faces) {
    const int sign = (f.back == m) - (f.front == m);
    if (sign == 0) continue;
    const Vec3 &a = r.points[f.vertex[0]], &b = r.points[f.vertex[1]], &c = r.points[f.vertex[2]];
    sum += sign * (r.dimension == 2 ? (a.x * b.y - a.y * b.x) / 2 : dot(a, cross(b, c)) / 6);
  }
  return sum;
}

// The distance from `p` to the nearest point of the triangle (or segment, c == b) abc.
double distance_to_face(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const auto to_segment = [&](const Vec3& u, const Vec3& v) {
    const double t = std::clamp(dot(p - u, v - u) / dot(v - u, v - u), 0.0, 1.0);
    return norm(p - (u + t * (v - u)));
  };
  double best = std::min({to_segment(a, b), to_segment(b, c), to_segment(c, a)});
  if (b == c) return best;
  const Vec3 n = cross(b - a, c - a);
  const Vec3 foot = p - (dot(p - a, n) / dot(n, n)) * n;
  const bool inside = dot(cross(b - a, foot - a), n) >= 0 && dot(cross(c - b, foot - b), n) >= 0 &&
                      dot(cross(a - c, foot - c), n) >= 0;
  return inside ? std::min(best, norm(p - foot)) : best;
}

double true_area(const InterfaceDistance& d, MaterialId a, MaterialId b) {
  for (const PairDistance& p : d.pairs)
    if (p.pair.first == a && p.pair.second == b) return p.true_area;
  return 0;
}

// Scores the truth mesh itself: its distance to itself is zero, and it yields true_area.
InterfaceDistance self_distance(const Problem& p, const TruthSurface& t) {
  return interface_distance(p.grid, t.mesh, t);
}

TEST(SphereDistance, IsTheNearestPointOfTheOctantByBruteForce) {
  const TruthSphere s{{0.6, 0.6, 0.6}, 0.2, 2, 0, {1, -1, 1}};
  // The piece's points on a fine grid of directions in its octant.
  std::vector<Vec3> piece;
  constexpr int n = 400;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double theta = pi / 2 * i / n, phi = pi / 2 * j / n;
      piece.push_back(s.centre + s.radius * Vec3{std::sin(theta) * std::cos(phi),
                                                 -std::sin(theta) * std::sin(phi),
                                                 std::cos(theta)});
    }
  const double grid_step = s.radius * pi / 2 / n;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(0.2, 1.0);
  for (int k = 0; k < 200; ++k) {
    const Vec3 p{coordinate(random), coordinate(random), coordinate(random)};
    double brute = 1e300;
    for (const Vec3& q : piece) brute = std::min(brute, norm(p - q));
    const double exact = sphere_distance(s, p);
    EXPECT_LE(exact, brute + 1e-12);
    EXPECT_GE(exact, brute - grid_step);
  }
  EXPECT_NEAR(sphere_distance(s, s.centre), s.radius, 1e-15);
}

TEST(SphereBoxTruth, AreasAreTheModelsWithinTheBound) {
  using namespace cases::models;
  const Problem p = generate_case("sphere-box", {.resolution = 16});
  const TruthSurface t = case_truth("sphere-box", p);
  const double r = sphere_box_radius, tol = tolerance(p);
  ASSERT_EQ(t.spheres.size(), 8u);
  const InterfaceDistance d = self_distance(p, t);
  const double sphere = 4 * pi * r * r, quarter_disk = pi * r * r / 4;
  // The octants' samples are whole cells of the equal-area map: their areas are exact.
  EXPECT_NEAR(true_area(d, 1, 2), sphere / 8, 1e-14);
  EXPECT_NEAR(true_area(d, 0, 2), 7 * sphere / 8, 1e-14);
  // The three faces through the centre lose a quarter disk each, the chords within the bound.
  EXPECT_NEAR(true_area(d, 0, 1), 6 * 0.16 - 3 * quarter_disk, tol * 3 * pi / 2 * r);
  EXPECT_LT(d.all.two_sided.max, 1e-12);
  // The box's faces and its octant of the sphere enclose the generator's box volume. The
  // octant's divergence term, its normal -u towards the centre c: the integral of
  // -(c + r u) . u over it, r^2 pi / 4 (c.x + c.y + c.z) - pi r^3 / 2.
  const Vec3& c = sphere_box_centre;
  const double octant = r * r * pi / 4 * (c.x + c.y + c.z) - pi * r * r * r / 2;
  EXPECT_NEAR(enclosed(t.mesh, 1) + octant / 3, given_volumes(p)[1], tol);
}

TEST(JunctionTruth, ClosesEveryMaterialAndEnclosesTheGeneratorsAreas) {
  const Problem p = generate_case("junction");
  const TruthSurface t = case_truth("junction", p);
  EXPECT_EQ(t.dimension, 2);
  const auto disks = cases::models::junction_disks();
  const double tol = tolerance(p);
  // Circle k's arcs: the materials with bit k set inside.
  for (int k = 0; k < 2; ++k) {
    double worst = 0;
    for (const Face& f : t.mesh.faces) {
      if (f.front == outside_material || !(f.back & (1 << k)) || (f.front & (1 << k))) continue;
      const Vec3 &a = t.mesh.points[f.vertex[0]], &b = t.mesh.points[f.vertex[1]];
      const Vec3 c{disks[k].x, disks[k].y, 0};
      worst = std::max({worst, disks[k].radius - distance_to_face(c, a, b, b),
                        norm(a - c) - disks[k].radius, norm(b - c) - disks[k].radius});
    }
    EXPECT_LE(worst, tol) << k;
  }
  const std::vector<double> given = given_volumes(p);
  double perimeter = 0;
  for (const Face& f : t.mesh.faces)
    perimeter += norm(t.mesh.points[f.vertex[1]] - t.mesh.points[f.vertex[0]]);
  for (MaterialId m = 0; m < 4; ++m) EXPECT_NEAR(enclosed(t.mesh, m), given[m], tol * perimeter);
  // The four materials meet at the junction point: every pair but outside | both is there.
  const InterfaceDistance d = self_distance(p, t);
  EXPECT_EQ(d.pairs.size(), 4u);
  EXPECT_EQ(true_area(d, 0, 3), 0);
}

TEST(VoronoiTruth, IsAReconstructionOfTheFractionsToRounding) {
  const Problem p = generate_case("voronoi", {.resolution = 12, .materials = 8, .random_seed = 3});
  const TruthSurface t = case_truth("voronoi", p, {.random_seed = 3});
  const std::vector<double> given = given_volumes(p);
  for (MaterialId m = 0; m < 8; ++m) EXPECT_NEAR(enclosed(t.mesh, m), given[m], 1e-12) << m;
  // The faces, with the cube's faces outside, are an exact partition: the metric finds every
  // cell's volume.
  EXPECT_LT(score(p, t.mesh).e_max, 1e-9);
  EXPECT_LT(self_distance(p, t).all.two_sided.max, 1e-14);
  EXPECT_THROW(case_truth("voronoi", p), InputError);  // seed 1's sites
}

TEST(SwirlerTruth, EnclosesTheGeneratorsSolid) {
  const auto& m = cases::models::swirler_model;
  const Problem p = generate_case("swirler", {.resolution = 16});
  const TruthSurface t = case_truth("swirler", p);
  const double tol = tolerance(p);
  // The shell's top on the domain's face z = 1 is no interface; it closes the solid with its
  // divergence term, area / 3 (the faces on x = 0 and y = 0 contribute zero).
  const double top = pi / 4 * (m.shell_outer * m.shell_outer - m.shell_inner * m.shell_inner);
  double area = 0;
  for (const Face& f : t.mesh.faces) {
    const Vec3 &a = t.mesh.points[f.vertex[0]], &b = t.mesh.points[f.vertex[1]],
               &c = t.mesh.points[f.vertex[2]];
    area += norm(cross(b - a, c - a)) / 2;
  }
  EXPECT_NEAR(enclosed(t.mesh, 1) + top / 3, given_volumes(p)[1], tol * area);
  // The curved pieces (the cylinders about the axis and the holes') lie within the bound: every
  // face's nearest and farthest points from the axis of the cylinder it lies on.
  double worst = 0;
  const std::vector<cases::Disk> holes = cases::models::swirler_holes(m);
  for (const Face& f : t.mesh.faces) {
    const Vec3 &a = t.mesh.points[f.vertex[0]], &b = t.mesh.points[f.vertex[1]],
               &c = t.mesh.points[f.vertex[2]];
    if (std::abs(cross(b - a, c - a).z) > 1e-9 * norm(cross(b - a, c - a)))
      continue;  // not vertical: annuli, the screen, the blades' slabs
    const Vec3 centroid = (a + b + c) * (1.0 / 3);
    for (const double r : {m.shell_inner, m.shell_outer, m.ring_inner, m.ring_outer}) {
      // A cylinder's faces have their corners outside it; the blades end on polygons inscribed
      // in the shell (corners on it, sides within 7.6e-6 inside: the model's own gap) and
      // circumscribed about the ring.
      const double rho = std::hypot(centroid.x, centroid.y);
      const double corners =
          std::min({std::hypot(a.x, a.y), std::hypot(b.x, b.y), std::hypot(c.x, c.y)});
      if (std::abs(rho - r) > 1e-3 || corners < r + 1e-9) continue;
      for (const Vec3& v : {a, b, c}) worst = std::max(worst, std::hypot(v.x, v.y) - r);
      worst = std::max(worst, r - std::hypot(centroid.x, centroid.y));
    }
  }
  EXPECT_LE(worst, tol);
  EXPECT_GT(holes.size(), 80u);
}

// The truths of a case built on two grids lie within the sum of their bounds of each other: the
// truth does not depend on the resolution the fractions were generated at, but for the bound.
TEST(CaseTruths, DoNotDependOnTheGridButForTheBound) {
  for (const char* name : {"junction", "sphere-box"}) {
    const Problem coarse = generate_case(name, {.resolution = 16});
    const Problem fine = generate_case(name, {.resolution = 24});
    const TruthSurface a = case_truth(name, coarse), b = case_truth(name, fine);
    EXPECT_NE(a.mesh.faces.size(), b.mesh.faces.size()) << name;
    const InterfaceDistance d = interface_distance(fine.grid, a.mesh, b);
    EXPECT_LE(d.all.two_sided.max, tolerance(coarse) + tolerance(fine)) << name;
    EXPECT_GT(d.all.two_sided.max, 0) << name;
  }
}

// The explicit strategy's interfaces lie within a few hundredths of a cell of the truths, pair
// by pair, at small resolutions.
TEST(CaseTruths, ExplicitReconstructionsLieWithinAFewHundredthsOfACell) {
  for (const auto& [name, resolution] : std::vector<std::pair<const char*, int>>{
           {"junction", 20}, {"voronoi", 12}, {"sphere-box", 16}}) {
    const Problem p = generate_case(name, {.resolution = resolution});
    const Reconstruction mesh = reconstruct(p, {}).reconstruction;
    const InterfaceDistance d = interface_distance(p.grid, mesh, case_truth(name, p));
    EXPECT_LT(d.all.two_sided.mean, 0.05 * d.cell_width) << name;
    // Where voronoi's regions meet at near-degenerate edges a sliver of a pair may be on one
    // side only (7e-5 at 12^3, a hundredth of a cell face).
    EXPECT_LT(d.unmatched_true_area + d.unmatched_reconstructed_area, 1e-3 * d.all.true_area)
        << name;
  }
}

}  // namespace
}  // namespace vamir
