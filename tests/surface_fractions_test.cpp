// Exact fractions of closed meshes (cases/surface_fractions.h): cubes whose cell volumes are known
// in closed form, a rotated cube against an independent clipping, and the meshes refused.
#include "vamir/cases/surface_fractions.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "vamir/error.h"
#include "vamir/geometry/clip.h"
#include "vamir/validate.h"

namespace vamir {
namespace {

// The box lo + [0, size] as 12 outward triangles; corner v has x, y, z bits 0, 1, 2.
Reconstruction box_mesh(const Vec3& lo, const Vec3& size) {
  Reconstruction r;
  for (int v = 0; v < 8; ++v)
    r.points.push_back(
        {lo.x + (v & 1) * size.x, lo.y + (v >> 1 & 1) * size.y, lo.z + (v >> 2 & 1) * size.z});
  const std::array<std::array<std::uint32_t, 4>, 6> quads{
      {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}}};
  for (const auto& q : quads) {
    r.faces.push_back({{q[0], q[1], q[2]}, outside_material, 0});
    r.faces.push_back({{q[0], q[2], q[3]}, outside_material, 0});
  }
  return r;
}

// Rodrigues' rotation about the unit vector `axis` by `angle`, about `centre`.
Reconstruction rotated(Reconstruction r, Vec3 axis, double angle, const Vec3& centre) {
  axis = axis * (1 / norm(axis));
  for (Vec3& p : r.points) {
    const Vec3 d = p - centre;
    p = centre + d * std::cos(angle) + cross(axis, d) * std::sin(angle) +
        axis * (dot(axis, d) * (1 - std::cos(angle)));
  }
  return r;
}

double signed_volume(const Reconstruction& r) {
  double v = 0;
  for (const Face& f : r.faces)
    v += dot(r.points[f.vertex[0]], cross(r.points[f.vertex[1]], r.points[f.vertex[2]])) / 6;
  return v;
}

double overlap(double a0, double a1, double b0, double b1) {
  return std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
}

double material_volume(const Problem& p, MaterialId m) {
  double v = 0;
  for (CellIndex c = 0; c < p.grid.cell_count(); ++c)
    v += p.fractions.of(c, m) * p.grid.cell_volume(c);
  return v;
}

TEST(SurfaceFractions, CuboidOffsetByFractionsOfACellHasItsClosedFormVolumes) {
  // The long axis fits the grid; the short ones are centred in whole cells, so their faces fall
  // at fractions of a cell.
  const Vec3 lo{0.1, -0.3, 0.25}, size{1, 0.73, 0.41};
  Problem p =
      surface_fractions({{"box", "box", box_mesh(lo, size)}}, {.resolution = 10, .padding = 2});
  EXPECT_EQ(validate(p, "box").changed_cells, 0);
  ASSERT_EQ(p.materials, (std::vector<std::string>{"background", "box"}));
  const CellCoord n = p.grid.cells();
  EXPECT_EQ(n[0], 10);
  int fractional_cells = 0;
  for (CellIndex c = 0; c < p.grid.cell_count(); ++c) {
    const Box cell = p.grid.cell_box(p.grid.coord(c));
    double inside = 1;
    for (int a = 0; a < 3; ++a) inside *= overlap(cell.lo[a], cell.hi[a], lo[a], lo[a] + size[a]);
    const double expected = inside / p.grid.cell_volume(c);
    EXPECT_NEAR(p.fractions.of(c, 1), expected, 1e-12) << "cell " << c;
    EXPECT_NEAR(p.fractions.of(c, 0), 1 - expected, 1e-12) << "cell " << c;
    fractional_cells += expected > 0.01 && expected < 0.99;
  }
  EXPECT_GT(fractional_cells, 0);
}

TEST(SurfaceFractions, RotatedUnitCubeMatchesAnIndependentClipping) {
  const Reconstruction cube =
      rotated(box_mesh({0.2, 0.1, -0.4}, {1, 1, 1}), {1, 2, 3}, 0.7, {0.5, 0.4, 0.3});
  ASSERT_NEAR(signed_volume(cube), 1, 1e-14);
  Problem p = surface_fractions({{"cube", "cube", cube}}, {.resolution = 12, .padding = 1});
  EXPECT_EQ(validate(p, "cube").changed_cells, 0);
  EXPECT_NEAR(material_volume(p, 1), signed_volume(cube), 1e-12);

  // Reference: the 12 tetrahedra from the centre to each face, clipped against the cells by
  // geometry::clip_tetrahedron (Powell and Abel's plane cuts, not the metric's column prisms).
  Vec3 centre{0, 0, 0};
  for (const Vec3& q : cube.points) centre += q * (1.0 / 8);
  std::vector<double> reference(p.grid.cell_count(), 0);
  for (const Face& f : cube.faces)
    clip_tetrahedron(
        p.grid,
        {centre, cube.points[f.vertex[0]], cube.points[f.vertex[1]], cube.points[f.vertex[2]]},
        [&](CellIndex c, double v) { reference[c] += v; });
  int mixed = 0;
  for (CellIndex c = 0; c < p.grid.cell_count(); ++c) {
    const double expected = reference[c] / p.grid.cell_volume(c);
    EXPECT_NEAR(p.fractions.of(c, 1), expected, 1e-12) << "cell " << c;
    mixed += expected > 1e-3 && expected < 1 - 1e-3;
  }
  EXPECT_GT(mixed, 100);
}

TEST(SurfaceFractions, LaterSurfacesAreFurtherMaterialsAndDisjointOnesAddUp) {
  const Problem p = surface_fractions({{"a", "a.ply", box_mesh({0, 0, 0}, {1, 1, 1})},
                                       {"b", "b.ply", box_mesh({1.5, 0.2, 0.1}, {0.5, 0.3, 0.7})}},
                                      {.resolution = 16, .padding = 1});
  ASSERT_EQ(p.materials, (std::vector<std::string>{"background", "a", "b"}));
  EXPECT_NEAR(material_volume(p, 1), 1, 1e-12);
  EXPECT_NEAR(material_volume(p, 2), 0.5 * 0.3 * 0.7, 1e-12);
  EXPECT_NEAR(material_volume(p, 0), p.grid.domain_volume() - 1 - 0.105, 1e-12);
}

// The message of surface_fractions' InputError, or "" when it does not throw one.
std::string refusal(const std::vector<NamedSurface>& surfaces) {
  try {
    surface_fractions(surfaces, {.resolution = 8});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SurfaceFractions, RefusesAHoleNamingTheFirstOpenEdge) {
  Reconstruction cube = box_mesh({0, 0, 0}, {1, 1, 1});
  cube.faces.erase(cube.faces.begin());  // (0, 4, 6): its edge 0-4 comes first
  const std::string message = refusal({{"cube", "holed.ply", cube}});
  EXPECT_NE(message.find("holed.ply: "), std::string::npos) << message;
  EXPECT_NE(message.find("edge (0, 0, 0) - (0, 0, 1)"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(SurfaceFractions, RefusesAFlippedFace) {
  Reconstruction cube = box_mesh({0, 0, 0}, {1, 1, 1});
  std::swap(cube.faces[5].vertex[1], cube.faces[5].vertex[2]);
  const std::string message = refusal({{"cube", "flipped.obj", cube}});
  EXPECT_NE(
      message.find("flipped.obj: the surface is not closed and consistently oriented at the edge"),
      std::string::npos)
      << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(SurfaceFractions, RefusesInwardNormalsAndCrossingSurfaces) {
  Reconstruction inward = box_mesh({0, 0, 0}, {1, 1, 1});
  for (Face& f : inward.faces) std::swap(f.vertex[1], f.vertex[2]);
  EXPECT_NE(refusal({{"cube", "in.ply", inward}}).find("outward normals"), std::string::npos);
  const std::string overlap = refusal({{"a", "a.ply", box_mesh({0, 0, 0}, {1, 1, 1})},
                                       {"b", "b.ply", box_mesh({0.5, 0.5, 0.5}, {1, 1, 1})}});
  EXPECT_NE(overlap.find("a.ply and b.ply: the surfaces cross or touch near"), std::string::npos)
      << overlap;
  EXPECT_EQ(overlap.find('\n'), std::string::npos) << overlap;
  EXPECT_THROW(surface_fractions({{"background", "x.ply", box_mesh({0, 0, 0}, {1, 1, 1})}}),
               UsageError);
}

}  // namespace
}  // namespace vamir

namespace vamir {
namespace {

// On a given rectilinear grid, a box that leaves it on two sides: every cell holds the box's part
// inside it, the product of the overlaps along the axes, to rounding; nothing beyond the grid.
TEST(SurfaceFractions, OnAGivenRectilinearGridTheBoxPartInsideIsExact) {
  const std::vector<double> nodes = {0, 0.2, 0.5, 0.55, 1};
  const Grid grid = make_grid(3, {nodes, nodes, nodes}, "test grid");
  const Vec3 lo{0.25, -0.3, 0.1}, size{0.5, 0.9, 1.4};
  const Problem p = surface_fractions({{"box", "box", box_mesh(lo, size)}}, grid);
  ASSERT_EQ(p.grid.nodes, grid.nodes);
  for (CellIndex c = 0; c < grid.cell_count(); ++c) {
    const CellCoord ijk = grid.coord(c);
    double inside = 1;
    for (int a = 0; a < 3; ++a)
      inside *= overlap(nodes[ijk[a]], nodes[ijk[a] + 1], lo[a], lo[a] + size[a]);
    EXPECT_NEAR(p.fractions.of(c, 1), inside / grid.cell_volume(c), 1e-12) << c;
  }
  const Grid plane = make_uniform_grid(2, {4, 4, 1}, {0, 0, 0}, {0.25, 0.25, 1});
  EXPECT_THROW(surface_fractions({{"box", "box", box_mesh(lo, size)}}, plane), UsageError);
}

}  // namespace
}  // namespace vamir

namespace vamir {
namespace {

// Later solids win: a box inside a box takes its volume from it, and an earlier box inside a
// later one is buried; each material's volume in every cell is the closed-form difference of
// the boxes' overlaps with the cell.
TEST(SurfaceFractions, ANestedLaterSolidWinsAndAnEarlierOneIsBuried) {
  const Vec3 outer_lo{0, 0, 0}, outer{1, 1, 1}, inner_lo{0.23, 0.31, 0.17}, inner{0.4, 0.35, 0.5};
  const auto in_cell = [](const Box& cell, const Vec3& lo, const Vec3& size) {
    double v = 1;
    for (int a = 0; a < 3; ++a) v *= overlap(cell.lo[a], cell.hi[a], lo[a], lo[a] + size[a]);
    return v;
  };
  const Problem p = surface_fractions({{"outer", "outer.ply", box_mesh(outer_lo, outer)},
                                       {"inner", "inner.ply", box_mesh(inner_lo, inner)}},
                                      {.resolution = 12, .padding = 1});
  for (CellIndex c = 0; c < p.grid.cell_count(); ++c) {
    const Box cell = p.grid.cell_box(p.grid.coord(c));
    const double volume = p.grid.cell_volume(c);
    const double small = in_cell(cell, inner_lo, inner), big = in_cell(cell, outer_lo, outer);
    EXPECT_NEAR(p.fractions.of(c, 2), small / volume, 1e-12) << c;
    EXPECT_NEAR(p.fractions.of(c, 1), (big - small) / volume, 1e-12) << c;
  }
  EXPECT_NEAR(material_volume(p, 1), 1 - 0.4 * 0.35 * 0.5, 1e-12);
  const Problem buried = surface_fractions({{"inner", "inner.ply", box_mesh(inner_lo, inner)},
                                            {"outer", "outer.ply", box_mesh(outer_lo, outer)}},
                                           {.resolution = 12, .padding = 1});
  EXPECT_EQ(material_volume(buried, 1), 0);
  EXPECT_NEAR(material_volume(buried, 2), 1, 1e-12);
}

}  // namespace
}  // namespace vamir
