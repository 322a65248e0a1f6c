// Interface statistics on meshes of known area, volume and curvature: planes between blocks,
// finely triangulated spheres and regular polygons.
#include "vamir/analysis/interface_stats.h"

#include <gtest/gtest.h>

#include <cmath>

#include "block_meshes.h"
#include "vamir/error.h"

using namespace vamir;
using namespace vamir::analysis;

namespace {

constexpr double pi = 3.14159265358979323846;

std::array<std::vector<double>, 3> lattice(int n) {
  std::array<std::vector<double>, 3> nodes;
  for (auto& axis : nodes)
    for (int i = 0; i <= n; ++i) axis.push_back(double(i) / n);
  return nodes;
}

const InterfacePairStats* find_pair(const InterfaceStats& s, MaterialId a, MaterialId b) {
  for (const auto& p : s.interfaces)
    if (p.a == a && p.b == b) return &p;
  return nullptr;
}

TEST(InterfaceStats, PlaneBetweenTwoHalvesOfTheCube) {
  const Reconstruction r = vamir::testing::block_reconstruction(
      lattice(4), [](int, int, int k) { return k < 2 ? 0 : 1; });
  const InterfaceStats s = interface_stats(r);
  ASSERT_EQ(s.interfaces.size(), 1u);
  const InterfacePairStats& plane = s.interfaces[0];
  EXPECT_EQ(plane.a, 0);
  EXPECT_EQ(plane.b, 1);
  EXPECT_EQ(plane.faces, 32);
  EXPECT_DOUBLE_EQ(plane.area, 1.0);
  EXPECT_EQ(plane.components, 1);
  // The 3 x 3 vertices inside the plane; the 16 on its rim touch the domain boundary.
  EXPECT_EQ(plane.mean_curvature.count, 9);
  EXPECT_NEAR(plane.mean_curvature.min, 0, 1e-12);
  EXPECT_NEAR(plane.mean_curvature.max, 0, 1e-12);
  EXPECT_NEAR(plane.gaussian_curvature.max, 0, 1e-9);
  EXPECT_NEAR(plane.gaussian_curvature.min, 0, 1e-9);

  ASSERT_EQ(s.material_stats.size(), 2u);
  for (const MaterialStats& m : s.material_stats) {
    EXPECT_NEAR(m.volume, 0.5, 1e-15);
    EXPECT_DOUBLE_EQ(m.surface_area, 4.0);  // bottom or top, four half sides, the plane
    EXPECT_DOUBLE_EQ(m.boundary_area, 3.0);
    EXPECT_EQ(m.surface_components, 1);
    EXPECT_EQ(m.solid_components, 1);
    EXPECT_EQ(m.open_sides, 0);
  }
  // Right isosceles triangles: 45 degrees, circumradius over twice the inradius (1 + sqrt 2) / 2.
  const MeshQuality& q = s.quality;
  EXPECT_EQ(q.degenerate_faces, 0);
  EXPECT_NEAR(q.min_angle.min, 45, 1e-9);
  EXPECT_NEAR(q.min_angle.max, 45, 1e-9);
  EXPECT_NEAR(q.aspect_ratio.median(), (1 + std::sqrt(2.0)) / 2, 1e-12);
  EXPECT_NEAR(q.edge_length.min, 0.25, 1e-15);
  EXPECT_NEAR(q.edge_length.max, 0.25 * std::sqrt(2.0), 1e-15);
  EXPECT_EQ(q.valence.count, q.vertices);
  EXPECT_EQ(q.min_angle.histogram.counts.size(), 20u);
}

TEST(InterfaceStats, SeparateBlocksAreSeparateComponents) {
  // Two 1 x 1 x 1 blocks of material 1 in a 5^3 box of material 0, and one of material 2 that
  // touches the second block face to face.
  const Reconstruction r =
      vamir::testing::block_reconstruction(lattice(5), [](int i, int j, int k) {
        if (j == 2 && k == 2 && (i == 1 || i == 3)) return 1;
        if (j == 3 && k == 2 && i == 3) return 2;
        return 0;
      });
  const InterfaceStats s = interface_stats(r);
  const InterfacePairStats* p01 = find_pair(s, 0, 1);
  const InterfacePairStats* p12 = find_pair(s, 1, 2);
  ASSERT_TRUE(p01 && p12);
  EXPECT_EQ(p01->components, 2);
  EXPECT_NEAR(p01->area, 11 * 0.04, 1e-15);
  EXPECT_EQ(p12->components, 1);
  EXPECT_NEAR(p12->area, 0.04, 1e-15);
  EXPECT_EQ(s.material_stats[1].solid_components, 2);
  EXPECT_NEAR(s.material_stats[1].volume, 2 * 0.008, 1e-15);
  EXPECT_NEAR(s.material_stats[0].volume, 1 - 3 * 0.008, 1e-14);
}

TEST(InterfaceStats, SphereAreaAndCurvature) {
  const double radius = 0.3;
  const Reconstruction r = vamir::testing::icosphere({0.5, 0.5, 0.5}, radius, 5, 0, 1);
  const InterfaceStats s = interface_stats(r);
  ASSERT_EQ(s.interfaces.size(), 1u);
  const InterfacePairStats& sphere = s.interfaces[0];
  const double area = 4 * pi * radius * radius;
  EXPECT_NEAR(sphere.area / area, 1, 0.005);
  EXPECT_EQ(sphere.components, 1);
  EXPECT_EQ(sphere.mean_curvature.count, std::int64_t(r.points.size()));
  EXPECT_NEAR(sphere.mean_curvature.median() * radius, 1, 0.02);
  EXPECT_NEAR(sphere.mean_curvature.mean * radius, 1, 0.02);
  EXPECT_NEAR(sphere.gaussian_curvature.median() * radius * radius, 1, 0.02);
  // The angle deficits sum to 4 pi (Gauss-Bonnet) whatever the triangulation, and the mixed
  // areas to the surface area, so the area-weighted mean is 4 pi / area.
  EXPECT_NEAR(sphere.gaussian_curvature.mean * sphere.area, 4 * pi, 1e-9);
  EXPECT_NEAR(s.material_stats[0].volume / (4 * pi * radius * radius * radius / 3), 1, 0.005);

  // Seen from the other side (the ball is material 1 inside 0), the curvature is negative.
  const InterfaceStats flipped =
      interface_stats(vamir::testing::icosphere({0, 0, 0}, radius, 4, 1, 0));
  EXPECT_NEAR(flipped.interfaces[0].mean_curvature.median() * radius, -1, 0.02);
}

TEST(InterfaceStats, RegularPolygonCurvatureIsExact) {
  Reconstruction r;
  r.dimension = 2;
  const int n = 256;
  const double radius = 0.25;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * pi * i / n;
    r.points.push_back({0.5 + radius * std::cos(t), 0.5 + radius * std::sin(t), 0});
  }
  // Counterclockwise segments have their normal (dy, -dx) pointing outwards: disk 2 inside 0.
  for (int i = 0; i < n; ++i) {
    const std::uint32_t p = std::uint32_t(i), q = std::uint32_t((i + 1) % n);
    r.faces.push_back({{p, q, q}, 0, 2});
  }
  const InterfaceStats s = interface_stats(r);
  ASSERT_EQ(s.interfaces.size(), 1u);
  const InterfacePairStats& circle = s.interfaces[0];
  EXPECT_EQ(circle.a, 0);
  EXPECT_EQ(circle.b, 2);
  EXPECT_NEAR(circle.area, 2 * n * radius * std::sin(pi / n), 1e-12);
  EXPECT_EQ(circle.mean_curvature.count, n);
  // Material 0 is outside: seen from the lower id the disk is concave.
  EXPECT_NEAR(circle.mean_curvature.min, -1 / radius, 1e-9);
  EXPECT_NEAR(circle.mean_curvature.max, -1 / radius, 1e-9);
  EXPECT_EQ(circle.gaussian_curvature.count, 0);
  EXPECT_NEAR(s.material_stats[2].volume, n / 2.0 * radius * radius * std::sin(2 * pi / n), 1e-12);
  EXPECT_EQ(s.quality.valence.min, 2);
}

TEST(InterfaceStats, DistributionsAndBadInput) {
  const Distribution d = distribution({4, 1, 3, 2, 100}, {1, 1, 1, 1, 0}, 4);
  EXPECT_EQ(d.count, 5);
  EXPECT_DOUBLE_EQ(d.mean, 2.5);
  EXPECT_EQ(d.min, 1);
  EXPECT_EQ(d.max, 100);
  EXPECT_DOUBLE_EQ(d.median(), 3);
  EXPECT_DOUBLE_EQ(d.quantiles[1], 2);
  std::int64_t total = 0;
  for (const auto c : d.histogram.counts) total += c;
  EXPECT_EQ(total, 5);
  EXPECT_EQ(distribution({}).count, 0);
  EXPECT_THROW(distribution({1, 2}, {1}), UsageError);

  Reconstruction bad;
  bad.points = {{0, 0, 0}};
  bad.faces = {{{0, 0, 3}, 0, 1}};
  EXPECT_THROW(interface_stats(bad), InputError);
  InterfaceStatsOptions o;
  o.histogram_bins = 0;
  EXPECT_THROW(interface_stats(Reconstruction{}, o), UsageError);
}

}  // namespace
