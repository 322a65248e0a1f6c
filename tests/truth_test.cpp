// The distance to the truth (truth/interface_distance.h) against closed forms: a plane and its
// offset, spheres and circles of another radius, the spatial index against brute force, the
// sampling's stability and determinism, and the analytic cases' truths.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "block_meshes.h"
#include "vamir/api/reconstruct.h"
#include "vamir/cases/cases.h"
#include "vamir/cases/surface_fractions.h"
#include "vamir/error.h"
#include "vamir/truth/case_truth.h"
#include "vamir/truth/detail/face_tree.h"
#include "vamir/truth/interface_distance.h"

namespace vamir {
namespace {

Grid unit_cube(int cells) {
  return make_uniform_grid(3, {cells, cells, cells}, {0, 0, 0},
                           {1.0 / cells, 1.0 / cells, 1.0 / cells});
}

// The square [0.1, 0.9]^2 at height z, two triangles between materials 0 and 1.
Reconstruction square_at(double z) {
  Reconstruction r;
  r.points = {{0.1, 0.1, z}, {0.9, 0.1, z}, {0.9, 0.9, z}, {0.1, 0.9, z}};
  r.faces = {{{0, 1, 2}, 0, 1}, {{0, 2, 3}, 0, 1}};
  return r;
}

// The largest distance from a face of `r` to the sphere its vertices lie on: the sagitta of the
// face's circumscribed circle.
double largest_sagitta(const Reconstruction& r, double radius) {
  double sagitta = 0;
  for (const Face& f : r.faces) {
    const Vec3 a = r.points[f.vertex[0]], b = r.points[f.vertex[1]], c = r.points[f.vertex[2]];
    const double la = norm(b - c), lb = norm(c - a), lc = norm(a - b);
    const double circum = la * lb * lc / (2 * norm(cross(b - a, c - a)));
    sagitta = std::max(sagitta, radius - std::sqrt(radius * radius - circum * circum));
  }
  return sagitta;
}

void expect_within(const DistanceFigures& f, double lo, double hi) {
  for (const double d : {f.mean, f.p95, f.max}) {
    EXPECT_GE(d, lo - 1e-15);
    EXPECT_LE(d, hi + 1e-15);
  }
  EXPECT_LE(f.mean, f.max);
  EXPECT_LE(f.p95, f.max);
}

TEST(InterfaceDistance, PlaneAgainstItsOffsetIsTheOffsetEverywhere) {
  constexpr double offset = 0.0137;
  TruthSurface truth;
  truth.mesh = square_at(0.5 + offset);
  const InterfaceDistance d = interface_distance(unit_cube(10), square_at(0.5), truth);
  ASSERT_EQ(d.pairs.size(), 1u);
  const PairDistance& p = d.pairs[0];
  EXPECT_TRUE(p.matched);
  EXPECT_NEAR(p.reconstructed_area, 0.64, 1e-14);
  EXPECT_NEAR(p.true_area, 0.64, 1e-14);
  for (const DistanceFigures* f : {&p.to_truth, &p.from_truth, &p.two_sided}) {
    EXPECT_NEAR(f->mean, offset, 1e-14);
    EXPECT_NEAR(f->p95, offset, 1e-14);
    EXPECT_NEAR(f->max, offset, 1e-14);
  }
  EXPECT_DOUBLE_EQ(d.cell_width, 0.1);
  EXPECT_DOUBLE_EQ(d.spacing, 0.1 / DistanceOptions{}.samples_per_cell);
}

TEST(InterfaceDistance, SphereAgainstALargerSphereIsTheRadiiDifference) {
  constexpr double r1 = 0.3, r2 = 0.33;
  const Vec3 centre{0.5, 0.5, 0.5};
  const Reconstruction sphere = testing::icosphere(centre, r1, 4, 1, 0);
  TruthSurface truth;
  truth.spheres.push_back({centre, r2, 1, 0});
  const InterfaceDistance d = interface_distance(unit_cube(32), sphere, truth);
  ASSERT_EQ(d.pairs.size(), 1u);
  const double gap = r2 - r1, sagitta = largest_sagitta(sphere, r1);
  expect_within(d.pairs[0].to_truth, gap, gap + sagitta);
  expect_within(d.pairs[0].from_truth, gap, gap + sagitta);
  // The vertices lie on the smaller sphere: the nearest samples are at exactly the gap.
  EXPECT_NEAR(d.pairs[0].true_area, 4 * std::numbers::pi * r2 * r2, 1e-12);
  EXPECT_LT(d.pairs[0].reconstructed_area, 4 * std::numbers::pi * r1 * r1);
  EXPECT_DOUBLE_EQ(d.all.two_sided.max, d.pairs[0].two_sided.max);
}

TEST(InterfaceDistance, CircleAgainstASmallerCircleIsTheRadiiDifference) {
  constexpr double r1 = 0.4, r2 = 0.35;
  constexpr int sides = 400;
  const Vec3 centre{0.5, 0.5, 0};
  Reconstruction polygon;
  polygon.dimension = 2;
  for (int k = 0; k < sides; ++k) {
    const double phi = 2 * std::numbers::pi * k / sides;
    polygon.points.push_back(centre + Vec3{r1 * std::cos(phi), r1 * std::sin(phi), 0});
    const auto a = std::uint32_t(k), b = std::uint32_t((k + 1) % sides);
    polygon.faces.push_back({{a, b, b}, 0, 1});
  }
  TruthSurface truth;
  truth.dimension = 2;
  truth.spheres.push_back({centre, r2, 1, 0});
  const Grid grid = make_uniform_grid(2, {20, 20, 1}, {0, 0, 0}, {0.05, 0.05, 1});
  const InterfaceDistance d = interface_distance(grid, polygon, truth);
  ASSERT_EQ(d.pairs.size(), 1u);
  const double gap = r1 - r2, sagitta = r1 * (1 - std::cos(std::numbers::pi / sides));
  expect_within(d.pairs[0].to_truth, gap - sagitta, gap);
  expect_within(d.pairs[0].from_truth, gap - sagitta, gap);
  EXPECT_NEAR(d.pairs[0].true_area, 2 * std::numbers::pi * r2, 1e-12);
  EXPECT_DOUBLE_EQ(d.cell_width, 0.05);
}

TEST(InterfaceDistance, PairsAreMatchedByTheirMaterialsAndTheDomainBoundaryIsSkipped) {
  Reconstruction r = square_at(0.5);
  r.faces.push_back({{0, 1, 2}, 2, 1});                 // a pair the truth does not have
  r.faces.push_back({{0, 2, 3}, outside_material, 1});  // the domain boundary
  TruthSurface truth;
  truth.mesh = square_at(0.5);
  truth.mesh.faces[1].front = 1, truth.mesh.faces[1].back = 0;  // orientation does not matter
  const InterfaceDistance d = interface_distance(unit_cube(4), r, truth);
  ASSERT_EQ(d.pairs.size(), 2u);
  EXPECT_TRUE(d.pairs[0].matched);
  EXPECT_LT(d.pairs[0].two_sided.max, 1e-15);
  EXPECT_FALSE(d.pairs[1].matched);
  EXPECT_EQ(d.pairs[1].pair, (MaterialPair{1, 2}));
  EXPECT_NEAR(d.unmatched_reconstructed_area, 0.32, 1e-14);
  EXPECT_EQ(d.unmatched_true_area, 0);
  EXPECT_EQ(d.all.samples, d.pairs[0].samples);
}

TEST(InterfaceDistance, RefusesMixedDimensionsAndNoSamples) {
  TruthSurface truth;
  truth.mesh = square_at(0.5);
  const Grid plane = make_uniform_grid(2, {4, 4, 1}, {0, 0, 0}, {0.25, 0.25, 1});
  EXPECT_THROW(interface_distance(plane, square_at(0.5), truth), UsageError);
  EXPECT_THROW(interface_distance(unit_cube(4), square_at(0.5), truth, {.samples_per_cell = 0}),
               UsageError);
}

TEST(FaceTree, NearestFaceAgreesWithBruteForce) {
  const Reconstruction sphere = testing::icosphere({0.4, 0.5, 0.6}, 0.3, 3, 1, 0);
  std::vector<truth::detail::TreeFace> faces;
  for (const Face& f : sphere.faces)
    faces.push_back(
        {sphere.points[f.vertex[0]], sphere.points[f.vertex[1]], sphere.points[f.vertex[2]]});
  const truth::detail::FaceTree tree(faces);
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> u(-0.2, 1.2);
  for (int k = 0; k < 300; ++k) {
    const Vec3 p{u(random), u(random), u(random)};
    double brute = std::numeric_limits<double>::infinity();
    for (const auto& f : faces) brute = std::min(brute, truth::detail::face_distance(p, f));
    EXPECT_DOUBLE_EQ(tree.distance(p), brute);
  }
  EXPECT_EQ(truth::detail::FaceTree({}).distance({0, 0, 0}),
            std::numeric_limits<double>::infinity());
}

ReconstructOptions plic() {
  ReconstructOptions options;
  options.strategy = "plic";
  return options;
}

// The icosphere of 20480 triangles through its exact fractions and PLIC at 16^3: the figures at
// twice the sampling density move by less than 1%, and do not depend on the thread count.
class IcosphereReconstruction : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    truth_mesh_ = testing::icosphere({0, 0, 0}, 1, 5, 1, 0);
    problem_ = surface_fractions({{"sphere", "icosphere", truth_mesh_}}, {.resolution = 16});
    plic_ = reconstruct(problem_, plic()).reconstruction;
    truth_.mesh = truth_mesh_;  // between the sphere (1, inside) and the background (0)
  }
  static Reconstruction truth_mesh_, plic_;
  static Problem problem_;
  static TruthSurface truth_;
};
Reconstruction IcosphereReconstruction::truth_mesh_, IcosphereReconstruction::plic_;
Problem IcosphereReconstruction::problem_;
TruthSurface IcosphereReconstruction::truth_;

TEST_F(IcosphereReconstruction, FiguresAreStableToOnePercentWhenTheDensityDoubles) {
  const InterfaceDistance base = interface_distance(problem_.grid, plic_, truth_);
  const InterfaceDistance twice = interface_distance(
      problem_.grid, plic_, truth_, {.samples_per_cell = 2 * DistanceOptions{}.samples_per_cell});
  ASSERT_EQ(base.pairs.size(), 1u);
  ASSERT_TRUE(base.pairs[0].matched);
  EXPECT_GT(twice.all.samples, 2 * base.all.samples);
  for (const auto member :
       {&PairDistance::to_truth, &PairDistance::from_truth, &PairDistance::two_sided}) {
    const DistanceFigures& a = base.pairs[0].*member;
    const DistanceFigures& b = twice.pairs[0].*member;
    EXPECT_NEAR(b.mean, a.mean, 0.01 * a.mean);
    EXPECT_NEAR(b.p95, a.p95, 0.01 * a.p95);
    EXPECT_NEAR(b.max, a.max, 0.01 * a.max);
  }
  // PLIC places its planes within a cell of the surface, well within one cell width.
  EXPECT_GT(base.all.two_sided.mean, 0);
  EXPECT_LT(base.all.two_sided.max, base.cell_width);
}

TEST_F(IcosphereReconstruction, FiguresDoNotDependOnTheThreadCount) {
  const InterfaceDistance many = interface_distance(problem_.grid, plic_, truth_);
  const tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  const InterfaceDistance single = interface_distance(problem_.grid, plic_, truth_);
  EXPECT_EQ(many.all.two_sided.mean, single.all.two_sided.mean);
  EXPECT_EQ(many.all.two_sided.p95, single.all.two_sided.p95);
  EXPECT_EQ(many.all.two_sided.max, single.all.two_sided.max);
}

TEST(CaseTruth, SpheresAreMatchedPairByPairWithinACell) {
  const Problem spheres = generate_case("spheres", {.resolution = 16});
  const Reconstruction mesh = reconstruct(spheres, plic()).reconstruction;
  const InterfaceDistance d =
      interface_distance(spheres.grid, mesh, case_truth("spheres", spheres));
  std::size_t matched = 0;
  for (const PairDistance& p : d.pairs) {
    if (!p.matched) continue;
    ++matched;
    EXPECT_LT(p.two_sided.max, d.cell_width) << p.pair.first << "|" << p.pair.second;
  }
  EXPECT_EQ(matched, 5u);  // shell k | shell k + 1 and empty | shell5
}

TEST(CaseTruth, HeightfieldTerrainAndLetterAreTheirOwnZeroDistance) {
  const Problem terrain = generate_case("heightfield", {.resolution = 12});
  const TruthSurface t = case_truth("heightfield", terrain);
  EXPECT_EQ(t.mesh.faces.size(), 2u * 12 * 12);
  EXPECT_LT(interface_distance(terrain.grid, t.mesh, t).all.two_sided.max, 1e-15);
  const Problem letter = generate_case("letter-a", {.resolution = 20});
  const TruthSurface glyph = case_truth("letter-a", letter);
  EXPECT_EQ(glyph.dimension, 2);
  EXPECT_LT(interface_distance(letter.grid, glyph.mesh, glyph).all.two_sided.max, 1e-15);
}

TEST(CaseTruth, RefusesUnknownCasesAndTheWrongDimension) {
  const Problem cube = generate_case("bubble", {.resolution = 4});
  EXPECT_THROW(case_truth("nonsense", cube), UsageError);
  EXPECT_THROW(case_truth("letter-a", cube), UsageError);
  EXPECT_THROW(case_truth("junction", cube), UsageError);
}

}  // namespace
}  // namespace vamir
