// Region files: the region readers on hand-written cubes in every format, strips, degenerate
// faces, 2D polylines, malformed and truncated input, and merging regions into one mesh.
#include <gtest/gtest.h>

#include "mesh_file_fixtures.h"
#include "reconstruction_samples.h"
#include "vamir/error.h"
#include "vamir/meshio/reconstruction_io.h"

using namespace vamir;
using namespace vamir::samples;

namespace {

void expect_unit_cube_region(const Reconstruction& r, MaterialId material) {
  EXPECT_EQ(r.dimension, 3);
  EXPECT_EQ(r.points.size(), 8u);
  ASSERT_EQ(r.faces.size(), 12u);
  for (const Face& f : r.faces) {
    EXPECT_EQ(f.back, material);
    EXPECT_EQ(f.front, outside_material);
  }
  const auto volumes = divergence_volumes(r);
  EXPECT_NEAR(volumes.at(material), 1.0, 1e-15);
  EXPECT_NEAR(volumes.at(outside_material), -1.0, 1e-15);
}

}  // namespace

TEST(Region, ReadsCubesInEveryFormat) {
  const TempDir dir;
  const std::vector<std::pair<std::string, std::string>> files = {
      {"cube.obj", cube_obj()},          {"cube.off", cube_off()}, {"ascii.stl", cube_ascii_stl()},
      {"binary.stl", cube_binary_stl()}, {"cube.vtk", cube_vtk()}, {"cube.vtp", cube_vtp()},
  };
  for (const auto& [name, bytes] : files) {
    SCOPED_TRACE(name);
    expect_unit_cube_region(read_region(write_text(dir.file(name), bytes), 4, 3), 4);
  }
  // A reconstruction file is a region file too; its material arrays are ignored.
  const std::string ply = dir.file("cube.ply");
  Reconstruction cube;
  cube.points = cube_corners();
  for (const auto& t : cube_triangles())
    cube.faces.push_back({{std::uint32_t(t[0]), std::uint32_t(t[1]), std::uint32_t(t[2])}, 7, 8});
  write_reconstruction(cube, ply);
  expect_unit_cube_region(read_region(ply, 1, 3), 1);
}

TEST(Region, WeldsStripsAndDropsDegenerateFaces) {
  const TempDir dir;
  // Two components: the cube as two triangle strips of duplicated points, and a small
  // tetrahedron; plus a degenerate triangle that welding collapses.
  std::string text = "# vtk DataFile Version 4.2\nt\nBINARY\nDATASET POLYDATA\n";
  std::string binary_points;
  const auto big = [](auto value) {
    std::string b(reinterpret_cast<const char*>(&value), sizeof value);
    return std::string(b.rbegin(), b.rend());
  };
  const std::vector<Vec3> corners = cube_corners();
  // Strip 1: bottom and side faces around; strip 2: top via the remaining faces.
  const std::vector<int> strip_a = {1, 0, 2, 3, 6, 7, 5, 4, 1, 0};  // z=0, y=1, z=1, y=0
  const std::vector<int> strip_b = {0, 4, 3, 7};                    // x=0
  const std::vector<int> strip_c = {1, 2, 5, 6};                    // x=1
  std::vector<Vec3> points;
  std::vector<std::vector<int>> strips;
  for (const auto* strip : {&strip_a, &strip_b, &strip_c}) {
    std::vector<int> ids;
    for (const int c : *strip) {
      ids.push_back(int(points.size()));
      points.push_back(corners[std::size_t(c)]);
    }
    strips.push_back(ids);
  }
  const Vec3 tet[4] = {{5, 5, 5}, {6, 5, 5}, {5, 6, 5}, {5, 5, 6}};
  for (const Vec3& p : tet) points.push_back(p);
  text += "POINTS " + std::to_string(points.size()) + " double\n";
  for (const Vec3& p : points) text += big(p.x) + big(p.y) + big(p.z);
  const int t0 = int(points.size()) - 4;
  const std::vector<std::vector<int>> triangles = {{t0, t0 + 2, t0 + 1},
                                                   {t0, t0 + 1, t0 + 3},
                                                   {t0, t0 + 3, t0 + 2},
                                                   {t0 + 1, t0 + 2, t0 + 3},
                                                   {t0, t0, t0 + 1}};
  text += "\nPOLYGONS 5 20\n";
  for (const auto& t : triangles) {
    text += big(std::int32_t(3));
    for (const int v : t) text += big(std::int32_t(v));
  }
  std::size_t strip_size = 0;
  for (const auto& s : strips) strip_size += 1 + s.size();
  text += "\nTRIANGLE_STRIPS 3 " + std::to_string(strip_size) + "\n";
  for (const auto& s : strips) {
    text += big(std::int32_t(s.size()));
    for (const int v : s) text += big(std::int32_t(v));
  }
  text += "\n";
  const Reconstruction r = read_region(write_text(dir.file("strips.vtk"), text), 0, 3);
  EXPECT_EQ(r.points.size(), 12u);
  EXPECT_EQ(r.faces.size(), 4u + 8u + 2u + 2u);
  const auto volumes = divergence_volumes(r);
  EXPECT_NEAR(volumes.at(0), 1.0 + 1.0 / 6.0, 1e-14);
}

TEST(Region, ReadsTwoDimensionalPolylines) {
  const TempDir dir;
  // The square [0, 1]^2 counter-clockwise (outward normals), z ignored.
  const std::string obj =
      write_text(dir.file("square.obj"), "v 0 0 7\nv 1 0 7\nv 1 1 7\nv 0 1 7\nl 1 2 3 4 1\n");
  const std::string lines =
      "# vtk DataFile Version 5.1\nt\nASCII\nDATASET POLYDATA\nPOINTS 5 float\n"
      "0 0 0 1 0 0 1 1 5 0 1 0 0 0 0\nLINES 3 6\nOFFSETS vtktypeint64\n0 2 6\n"
      "CONNECTIVITY vtktypeint64\n0 1 1 2 3 4\n";
  const std::string vtk = write_text(dir.file("square.vtk"), lines);
  for (const std::string& path : {obj, vtk}) {
    const Reconstruction r = read_region(path, 2, 2);
    EXPECT_EQ(r.dimension, 2);
    EXPECT_EQ(r.points.size(), 4u);
    ASSERT_EQ(r.faces.size(), 4u);
    for (const Face& f : r.faces) {
      EXPECT_EQ(f.vertex[2], f.vertex[1]);
      EXPECT_EQ(f.back, 2);
      EXPECT_EQ(r.points[f.vertex[0]].z, 0.0);
    }
    EXPECT_DOUBLE_EQ(divergence_volumes(r).at(2), 1.0);
  }
  const std::string twice = write_text(dir.file("twice.vtk"), lines + "LINES 0 0\n");
  expect_input_error_naming(
      twice, [&] { read_region(twice, 2, 2); }, "LINES given twice");
  expect_input_error_naming(
      obj, [&] { read_region(obj, 2, 3); }, "no polygons");
  const std::string cube = write_text(dir.file("cube.off"), cube_off());
  expect_input_error_naming(
      cube, [&] { read_region(cube, 2, 2); }, "no line segments");
}

TEST(Region, RejectsMalformedFilesWithOneLine) {
  const TempDir dir;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"a.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n"},
      {"b.obj", "v 0 0 0\nf 1 2 3\n"},
      {"c.obj", "v 0 0\n"},
      {"d.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n"},
      {"a.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n"},
      {"b.off", "OFF\n100000000 1 0\n0 0 0\n"},
      {"c.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n"},
      {"d.off", "OFF BINARY\n"},
      {"a.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"},
      {"b.stl", std::string(80, 'x') + std::string("\x10\0\0\0", 4) + std::string(50, '\0')},
      {"c.stl", "not an stl"},
      {"a.vtk",
       "# vtk DataFile Version 4.2\nt\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 "
       "inf\n"
       "POLYGONS 1 4\n3 0 1 2\n"},
      {"b.vtk",
       "# vtk DataFile Version 4.2\nt\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 "
       "0\n"},
  };
  for (const auto& [name, bytes] : cases) {
    SCOPED_TRACE(name);
    const std::string path = write_text(dir.file(name), bytes);
    expect_input_error_naming(path, [&] { read_region(path, 0, 3); });
  }
  // OBJ and OFF need no final line break.
  const std::string unterminated =
      write_text(dir.file("e.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3");
  EXPECT_EQ(read_region(unterminated, 0, 3).faces.size(), 1u);
  const std::string unterminated_off =
      write_text(dir.file("e.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2");
  EXPECT_EQ(read_region(unterminated_off, 0, 3).faces.size(), 1u);
  EXPECT_THROW(read_region(dir.file("a.obj"), 0, 4), UsageError);
  EXPECT_THROW(read_region(dir.file("a.obj"), -1, 3), UsageError);
  EXPECT_THROW(read_region(dir.file("a.txt"), 0, 3), UsageError);
}

TEST(Region, TruncatedFilesFailCleanly) {
  const TempDir dir;
  const std::vector<std::pair<std::string, std::string>> files = {
      {"cube.off", cube_off()}, {"ascii.stl", cube_ascii_stl()}, {"binary.stl", cube_binary_stl()},
      {"cube.vtk", cube_vtk()}, {"cube.vtp", cube_vtp()},
  };
  for (const auto& [name, bytes] : files) {
    SCOPED_TRACE(name);
    const std::string cut = dir.file("cut_" + name);
    for (std::size_t length = 0; length < bytes.size(); ++length) {
      write_text(cut, bytes.substr(0, length));
      try {
        expect_unit_cube_region(read_region(cut, 0, 3), 0);
      } catch (const InputError& e) {
        ASSERT_EQ(std::string(e.what()).rfind(cut, 0), 0u) << e.what();
      }
    }
  }
}

TEST(Merge, ConcatenatesAndShiftsIndices) {
  const TempDir dir;
  const Reconstruction a = read_region(write_text(dir.file("a.off"), cube_off()), 0, 3);
  Reconstruction b = read_region(write_text(dir.file("b.stl"), cube_binary_stl()), 1, 3);
  for (Vec3& p : b.points) p.x += 1;
  b.materials = {"", "steel"};
  const Reconstruction m = merge({a, b});
  EXPECT_EQ(m.dimension, 3);
  EXPECT_EQ(m.points.size(), 16u);
  ASSERT_EQ(m.faces.size(), 24u);
  EXPECT_EQ(m.faces[12].vertex[0], b.faces[0].vertex[0] + 8);
  EXPECT_EQ(m.faces[12].back, 1);
  EXPECT_EQ(m.materials, (std::vector<std::string>{"", "steel"}));
  const auto volumes = divergence_volumes(m);
  EXPECT_NEAR(volumes.at(0), 1.0, 1e-15);
  EXPECT_NEAR(volumes.at(1), 1.0, 1e-15);
  EXPECT_EQ(merge({}).faces.size(), 0u);
  Reconstruction renamed = b;
  renamed.materials = {"", "iron"};
  EXPECT_THROW(merge({b, renamed}), UsageError);
  Reconstruction flat;
  flat.dimension = 2;
  EXPECT_THROW(merge({a, flat}), UsageError);
}
