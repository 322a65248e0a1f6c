// Input and output formats beyond VTK: NumPy .npy and OpenVDB .vdb fraction files (round trips,
// files in the forms other tools write, malformed and truncated files), the same case read from
// every format, cell fields carried onto meshes, and per-material surface files scored back.
#include <gtest/gtest.h>
#include <openvdb/io/Stream.h>
#include <openvdb/openvdb.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "block_meshes.h"
#include "vamir/cases/cases.h"
#include "vamir/error.h"
#include "vamir/meshio/field_interpolation.h"
#include "vamir/io/fraction_io.h"
#include "vamir/levelset/vdb_fractions.h"
#include "vamir/limits.h"
#include "vamir/analysis/split_regions.h"
#include "vamir/io/npy_io.h"
#include "vamir/meshio/reconstruction_io.h"
#include "vamir/metric/score.h"

using namespace vamir;
using namespace vamir::levelset;  // read_vdb_fractions, write_vdb_fractions
using namespace vamir::analysis;
namespace fs = std::filesystem;

namespace {

class Formats : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("vamir_formats_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  std::string write_bytes(const std::string& name, const std::string& bytes) const {
    std::ofstream(path(name), std::ios::binary) << bytes;
    return path(name);
  }
  static std::string read_bytes(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
  }

  fs::path dir_;
};

/// The message of the InputError `read` throws: one line, starting with the file's path.
template <class Read>
std::string input_error(const std::string& file, Read read) {
  try {
    read();
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(file + ": ", 0), 0u) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    return message;
  } catch (const std::exception& e) {
    ADD_FAILURE() << file << ": expected an InputError, got: " << e.what();
    return {};
  }
  ADD_FAILURE() << file << ": read without an error";
  return {};
}

/// A .npy file by hand: the header dict text, padded as numpy pads it, then `data`.
std::string npy_file(const std::string& dict, const std::string& data, int major = 1) {
  const std::size_t preamble = major == 1 ? 10 : 12;
  std::string header = dict;
  while ((preamble + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::string bytes = "\x93NUMPY";
  bytes += char(major);
  bytes += char(0);
  const std::size_t n = header.size();
  bytes += char(n & 0xff);
  bytes += char((n >> 8) & 0xff);
  if (major > 1) bytes += std::string(2, '\0');
  return bytes + header + data;
}

template <class T>
std::string packed(const std::vector<double>& values, bool big_endian) {
  std::string out;
  for (const double v : values) {
    const T x = T(v);
    char b[sizeof(T)];
    std::memcpy(b, &x, sizeof(T));
    if (big_endian) std::reverse(b, b + sizeof(T));
    out.append(b, sizeof(T));
  }
  return out;
}

void expect_same_fractions(const Problem& a, const Problem& b, double tolerance) {
  ASSERT_EQ(a.grid.cell_count(), b.grid.cell_count());
  ASSERT_EQ(a.material_count(), b.material_count());
  double worst = 0;
  for (CellIndex c = 0; c < a.grid.cell_count(); ++c)
    for (MaterialId m = 0; m < a.material_count(); ++m) {
      const double d = std::abs(a.fractions.of(c, m) - b.fractions.of(c, m));
      if (tolerance == 0) {
        ASSERT_EQ(a.fractions.of(c, m), b.fractions.of(c, m)) << "cell " << c << " material " << m;
      }
      worst = std::max(worst, d);
    }
  EXPECT_LE(worst, tolerance);
}

void expect_same_grid(const Grid& a, const Grid& b, double tolerance) {
  ASSERT_EQ(a.dimension, b.dimension);
  for (int axis = 0; axis < a.dimension; ++axis) {
    ASSERT_EQ(a.nodes[axis].size(), b.nodes[axis].size());
    for (std::size_t i = 0; i < a.nodes[axis].size(); ++i)
      EXPECT_NEAR(a.nodes[axis][i], b.nodes[axis][i], tolerance)
          << "axis " << axis << " node " << i;
  }
}

NpyReadOptions unit_cube_geometry(int resolution) {
  NpyReadOptions o;
  o.spacing = {1.0 / resolution, 1.0 / resolution, 1.0 / resolution};
  return o;
}

/// Every value of a float32 round trip: rounding to float (relative 2^-24) and renormalizing the
/// cell's sum (at most materials x 2^-24 relative).
constexpr double float32_tolerance = 8 * 0x1.0p-24;

// ---- The same case from every format ----------------------------------------------------------

TEST_F(Formats, EveryFormatReadsTheSameFractions) {
  const Problem spheres = generate_case("spheres", {12});
  for (const std::string ext : {".vtk", ".vti", ".vtr"}) {
    write_fractions(spheres, path("spheres" + ext));
    const Problem read = read_fractions(path("spheres" + ext));
    expect_same_grid(read.grid, spheres.grid, 1e-15);
    expect_same_fractions(read, spheres, 0);
  }
  write_npy_fractions(spheres, path("spheres.npy"));
  const Problem npy = read_npy_fractions(path("spheres.npy"), unit_cube_geometry(12));
  expect_same_grid(npy.grid, spheres.grid, 1e-15);
  expect_same_fractions(npy, spheres, 0);

  write_vdb_fractions(spheres, path("spheres.vdb"));
  const Problem vdb = read_vdb_fractions(path("spheres.vdb"));
  expect_same_grid(vdb.grid, spheres.grid, 1e-15);
  EXPECT_EQ(vdb.materials, spheres.materials);
  expect_same_fractions(vdb, spheres, float32_tolerance);
}

// ---- NumPy ------------------------------------------------------------------------------------

TEST_F(Formats, NpyRoundTripsTwoDimensionalProblems) {
  const Problem junction = generate_case("junction", {9});
  write_npy_fractions(junction, path("junction.npy"));
  const std::string bytes = read_bytes(path("junction.npy"));
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
  EXPECT_NE(bytes.find("'shape': (" + std::to_string(junction.material_count()) + ", 9, 9)"),
            std::string::npos);
  EXPECT_EQ(bytes.find('\n') + 1, 128u);  // data aligned to 64 bytes
  const Problem read = read_npy_fractions(path("junction.npy"), unit_cube_geometry(9));
  EXPECT_EQ(read.grid.dimension, 2);
  expect_same_grid(read.grid, junction.grid, 1e-15);
  expect_same_fractions(read, junction, 0);
  for (int m = 0; m < read.material_count(); ++m)
    EXPECT_EQ(read.materials[m], "material_" + std::to_string(m));
}

TEST_F(Formats, NpyReadsFloat32BigEndianFortranOrderAndVersion2) {
  // 2 materials on 3 x 2 cells: material 1 has fraction (i + 2j) / 5 in cell (i, j).
  std::vector<double> c_order;  // [m][j][i]
  for (int m = 0; m < 2; ++m)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i)
        c_order.push_back(m == 1 ? (i + 2 * j) / 5.0 : 1 - (i + 2 * j) / 5.0);
  std::vector<double> f_order;  // first index fastest
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j)
      for (int m = 0; m < 2; ++m) f_order.push_back(c_order[std::size_t(m * 6 + j * 3 + i)]);
  const std::string dict = "{'descr': '%s', 'fortran_order': %s, 'shape': (2, 2, 3), }";
  const auto header = [&](const char* descr, const char* order) {
    std::string d = dict;
    d.replace(d.find("%s"), 2, descr);
    d.replace(d.find("%s"), 2, order);
    return d;
  };
  NpyReadOptions o;
  o.spacing = {0.5, 2, 1};
  o.origin = {-1, 3, 0};
  const std::vector<std::pair<std::string, std::string>> files = {
      {"f4_little.npy", npy_file(header("<f4", "False"), packed<float>(c_order, false))},
      {"f8_big.npy", npy_file(header(">f8", "False"), packed<double>(c_order, true))},
      {"f4_big_fortran.npy", npy_file(header(">f4", "True"), packed<float>(f_order, true))},
      {"v2.npy", npy_file(header("<f8", "False"), packed<double>(c_order, false), 2)},
  };
  for (const auto& [name, bytes] : files) {
    SCOPED_TRACE(name);
    const Problem p = read_npy_fractions(write_bytes(name, bytes), o);
    EXPECT_EQ(p.grid.dimension, 2);
    EXPECT_EQ(p.grid.nodes[0], (std::vector<double>{-1, -0.5, 0, 0.5}));
    EXPECT_EQ(p.grid.nodes[1], (std::vector<double>{3, 5, 7}));
    const bool single = name.find("f4") != std::string::npos;
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i) {
        const double expected = (i + 2 * j) / 5.0;
        EXPECT_NEAR(p.fractions.of(p.grid.index({i, j, 0}), 1), expected, single ? 1e-7 : 0);
      }
  }
}

TEST_F(Formats, NpyMalformedFilesFailWithTheFileAndTheProblem) {
  const std::string ok_data = packed<double>({1, 0, 0, 1}, false);
  const std::string dict = "{'descr': '<f8', 'fortran_order': False, 'shape': (2, 1, 2), }";
  const std::vector<std::tuple<std::string, std::string, std::string>> cases = {
      {"empty.npy", "", "not a NumPy .npy file"},
      {"magic.npy", "PK\x03\x04 not numpy at all", "not a NumPy .npy file"},
      {"version.npy", std::string("\x93NUMPY\x04\x00\x10\x00", 10) + std::string(16, ' '),
       "version 4.0"},
      {"header_cut.npy", npy_file(dict, ok_data).substr(0, 40), "truncated"},
      {"no_newline.npy", std::string("\x93NUMPY\x01\x00\x05\x00{}   ", 15), "newline"},
      {"data_cut.npy", npy_file(dict, ok_data.substr(0, 31)), "truncated"},
      {"trailing.npy", npy_file(dict, ok_data + "xx"), "bytes after the data"},
      {"int.npy",
       npy_file("{'descr': '<i4', 'fortran_order': False, 'shape': (2, 1, 2), }", ok_data),
       "'<i4'"},
      {"rank.npy", npy_file("{'descr': '<f8', 'fortran_order': False, 'shape': (4,), }", ok_data),
       "shape (4,)"},
      {"zero.npy", npy_file("{'descr': '<f8', 'fortran_order': False, 'shape': (2, 0, 2), }", ""),
       "at least 1"},
      {"huge.npy",
       npy_file("{'descr': '<f8', 'fortran_order': False, 'shape': (2, 65536, 65536, 65536), }",
                ok_data),
       "limit"},
      {"key.npy",
       npy_file("{'descr': '<f8', 'fortran_order': False, 'shape': (2, 1, 2), 'x': 1}", ok_data),
       "unknown key 'x'"},
      {"missing_key.npy", npy_file("{'descr': '<f8', 'shape': (2, 1, 2)}", ok_data),
       "no key fortran_order"},
      {"syntax.npy",
       npy_file("{'descr': '<f8', 'fortran_order': Maybe, 'shape': (2, 1, 2)}", ok_data),
       "True or False"},
      {"sum.npy", npy_file(dict, packed<double>({1, 0, 0.5, 1}, false)), "cell"},
      {"nan.npy", npy_file(dict, packed<double>({1, NAN, 0, 1}, false)), "cell"},
  };
  for (const auto& [name, bytes, expected] : cases) {
    SCOPED_TRACE(name);
    const std::string file = write_bytes(name, bytes);
    const std::string message = input_error(file, [&] { read_npy_fractions(file); });
    EXPECT_NE(message.find(expected), std::string::npos) << message;
  }
  const std::string missing = path("missing.npy");
  EXPECT_NE(input_error(missing, [&] { read_npy_fractions(missing); }).find("no such file"),
            std::string::npos);
}

TEST_F(Formats, NpyTruncatedAtAnyLengthFailsCleanly) {
  write_npy_fractions(generate_case("junction", {4}), path("full.npy"));
  const std::string bytes = read_bytes(path("full.npy"));
  for (std::size_t length = 0; length < bytes.size(); length += length < 128 ? 1 : 7) {
    const std::string file = write_bytes("cut.npy", bytes.substr(0, length));
    input_error(file, [&] { read_npy_fractions(file); });
  }
}

TEST_F(Formats, NpyRefusesWhatItCannotHold) {
  Problem p = generate_case("junction", {4});
  p.grid.nodes[0][1] = 0.1;  // no longer uniform
  EXPECT_THROW(write_npy_fractions(p, path("rectilinear.npy")), UsageError);
  EXPECT_FALSE(fs::exists(path("rectilinear.npy")));
  write_npy_fractions(generate_case("junction", {4}), path("ok.npy"));
  NpyReadOptions bad;
  bad.spacing = {0, 1, 1};
  EXPECT_THROW(read_npy_fractions(path("ok.npy"), bad), UsageError);
  bad.spacing = {1, 1, 1};
  bad.origin = {INFINITY, 0, 0};
  EXPECT_THROW(read_npy_fractions(path("ok.npy"), bad), UsageError);
}

// ---- OpenVDB ----------------------------------------------------------------------------------

TEST_F(Formats, VdbRoundTripsNamesFieldsAndTwoDimensionalProblems) {
  Problem junction = generate_case("junction", {8});
  CellField heat{"heat", {}};
  for (CellIndex c = 0; c < junction.grid.cell_count(); ++c)
    heat.values.push_back(0.25 * double(c));
  junction.fields.push_back(heat);
  write_vdb_fractions(junction, path("junction.vdb"));
  const Problem read = read_vdb_fractions(path("junction.vdb"));
  EXPECT_EQ(read.grid.dimension, 2);
  expect_same_grid(read.grid, junction.grid, 1e-15);
  EXPECT_EQ(read.materials, junction.materials);
  expect_same_fractions(read, junction, float32_tolerance);
  ASSERT_EQ(read.fields.size(), 1u);
  EXPECT_EQ(read.fields[0].name, "heat");
  EXPECT_EQ(read.fields[0].values, heat.values);  // quarters are exact in float32
}

/// Grids as other tools write them: plain names, any index offset and translation, background 0
/// where a material is absent.
class VdbFiles : public Formats {
 protected:
  static openvdb::FloatGrid::Ptr fog(const std::string& name, double voxel, openvdb::Vec3d offset) {
    openvdb::initialize();
    auto g = openvdb::FloatGrid::create(0.0f);
    g->setName(name);
    g->setTransform(openvdb::math::Transform::createLinearTransform(voxel));
    g->transform().postTranslate(offset);
    return g;
  }
  std::string write(const std::string& name, const openvdb::GridPtrVec& grids) const {
    std::ofstream out(path(name), std::ios::binary);
    openvdb::io::Stream(out).write(grids);
    return path(name);
  }
};

TEST_F(VdbFiles, ForeignFogVolumesWithAnOffsetDomain) {
  // Voxels (5..7, -2..-1, 10): water in the lower x half, air elsewhere; a velocity grid ignored.
  auto water = fog("water", 0.5, {1, 2, 3});
  auto air = fog("air", 0.5, {1, 2, 3});
  for (int i = 5; i <= 7; ++i)
    for (int j = -2; j <= -1; ++j) {
      const float w = i == 5 ? 1.0f : (i == 6 ? 0.25f : 0.0f);
      if (w > 0) water->tree().setValue({i, j, 10}, w);
      if (w < 1) air->tree().setValue({i, j, 10}, 1 - w);
    }
  auto velocity = openvdb::Vec3SGrid::create();
  velocity->setName("vel");
  velocity->tree().setValue({0, 0, 0}, openvdb::Vec3s(1, 0, 0));
  const std::string file = write("foreign.vdb", {water, air, velocity});
  const Problem p = read_vdb_fractions(file);
  EXPECT_EQ(p.materials, (std::vector<std::string>{"water", "air"}));
  EXPECT_EQ(p.grid.dimension, 3);
  EXPECT_EQ(p.grid.cells(), (CellCoord{3, 2, 1}));
  // Voxel i is centred at 0.5 i + 1 and spans half a voxel either side.
  EXPECT_EQ(p.grid.nodes[0], (std::vector<double>{3.25, 3.75, 4.25, 4.75}));
  EXPECT_EQ(p.grid.nodes[1], (std::vector<double>{0.75, 1.25, 1.75}));
  EXPECT_EQ(p.grid.nodes[2], (std::vector<double>{7.75, 8.25}));
  EXPECT_EQ(p.fractions.of(p.grid.index({0, 1, 0}), 0), 1.0);
  EXPECT_EQ(p.fractions.of(p.grid.index({1, 0, 0}), 0), 0.25);
  EXPECT_EQ(p.fractions.of(p.grid.index({2, 0, 0}), 1), 1.0);
  EXPECT_TRUE(p.fields.empty());
}

TEST_F(VdbFiles, BadVolumesFailWithTheFileAndTheProblem) {
  const auto full = [&](const std::string& name, double voxel, openvdb::Vec3d offset, float value) {
    auto g = fog(name, voxel, offset);
    g->tree().setValue({0, 0, 0}, value);
    g->tree().setValue({1, 0, 0}, value);
    return g;
  };
  {
    auto a = full("a", 1, {0, 0, 0}, 0.5f);
    auto b = full("b", 1, {0, 0, 0}, 0.5f);
    b->tree().setValueOff({1, 0, 0}, 0.0f);  // cell (1, 0, 0) holds only a's 0.5
    const std::string file = write("sum.vdb", {a, b});
    EXPECT_NE(input_error(file, [&] { read_vdb_fractions(file); }).find("cell 1"),
              std::string::npos);
  }
  {
    const std::string file =
        write("transforms.vdb", {full("a", 1, {0, 0, 0}, 0.5f), full("b", 2, {0, 0, 0}, 0.5f)});
    EXPECT_NE(input_error(file, [&] { read_vdb_fractions(file); }).find("another transform"),
              std::string::npos);
  }
  {
    auto a = full("a", 1, {0, 0, 0}, 1.0f);
    a->transform().postRotate(0.3, openvdb::math::Z_AXIS);
    const std::string file = write("rotated.vdb", {a});
    EXPECT_NE(input_error(file, [&] { read_vdb_fractions(file); }).find("rotated"),
              std::string::npos);
  }
  {
    const std::string file = write("empty.vdb", {fog("a", 1, {0, 0, 0})});
    EXPECT_NE(input_error(file, [&] { read_vdb_fractions(file); }).find("domain is empty"),
              std::string::npos);
  }
  {
    auto v = openvdb::Vec3SGrid::create();
    const std::string file = write("vectors.vdb", {v});
    EXPECT_NE(input_error(file, [&] { read_vdb_fractions(file); }).find("no float or double grid"),
              std::string::npos);
  }
  {
    const std::string file =
        write("twice.vdb", {full("a", 1, {0, 0, 0}, 0.5f), full("a", 1, {0, 0, 0}, 0.5f)});
    EXPECT_NE(input_error(file, [&] { read_vdb_fractions(file); }).find("two grids"),
              std::string::npos);
  }
  {
    auto a = fog("a", 1, {0, 0, 0});
    a->tree().setValue({0, 0, 0}, 1.0f);
    a->tree().setValue({70000, 0, 0}, 1.0f);
    const std::string file = write("wide.vdb", {a});
    EXPECT_NE(input_error(file, [&] { read_vdb_fractions(file); }).find("limit"),
              std::string::npos);
  }
  const std::string text = write_bytes("text.vdb", "not a vdb file at all\n");
  EXPECT_NE(input_error(text, [&] { read_vdb_fractions(text); }).find("not a VDB file"),
            std::string::npos);
}

TEST_F(Formats, VdbTruncatedOrCorruptFilesFailCleanly) {
  write_vdb_fractions(generate_case("spheres", {6}), path("full.vdb"));
  const std::string bytes = read_bytes(path("full.vdb"));
  for (std::size_t length = 0; length < bytes.size(); length += 1 + length / 64) {
    const std::string file = write_bytes("cut.vdb", bytes.substr(0, length));
    input_error(file, [&] { read_vdb_fractions(file); });
  }
  // The magic number and the format version (corruption elsewhere: see vdb_fractions.h).
  for (std::size_t at = 0; at < 12; ++at) {
    std::string corrupt = bytes;
    corrupt[at] = char(corrupt[at] ^ 0x5a);
    const std::string file = write_bytes("corrupt.vdb", corrupt);
    input_error(file, [&] { read_vdb_fractions(file); });
  }
}

TEST_F(Formats, VdbTreesAreChargedToTheMemoryLimitBeforeTheyAreRead) {
  write_vdb_fractions(generate_case("spheres", {16}), path("spheres.vdb"));
  const std::int64_t size = std::int64_t(fs::file_size(path("spheres.vdb")));
  const std::string file = path("spheres.vdb");
  // Over 48 bytes of tree per byte of file: refused from the file's size alone.
  const std::string line =
      input_error(file, [&] { read_vdb_fractions(file, MemoryLimit{.bytes = 40 * size}); });
  EXPECT_NE(line.find("reading its " + std::to_string(size) + " bytes into OpenVDB trees"),
            std::string::npos)
      << line;
  EXPECT_NO_THROW(read_vdb_fractions(file, MemoryLimit{.bytes = 64 * size + (64 << 20)}));
}

TEST_F(Formats, VdbWriterRefusesRectilinearGrids) {
  Problem p = generate_case("junction", {4});
  p.grid.nodes[1][2] = 0.3;
  EXPECT_THROW(write_vdb_fractions(p, path("rectilinear.vdb")), UsageError);
  EXPECT_FALSE(fs::exists(path("rectilinear.vdb")));
}

// ---- Fields on meshes -------------------------------------------------------------------------

TEST_F(Formats, FieldsInterpolateTrilinearlyAndClampAtTheBoundary) {
  Problem p;
  p.grid = make_grid(3, {{{0, 1, 3, 4}, {0, 2, 3}, {-1, 0, 1, 5}}}, "test");
  p.materials = {"m"};
  p.fractions = Fractions::from_dense(p.grid.cell_count(), 1, [](CellIndex, int) { return 1.0; });
  const auto linear = [](const Vec3& x) { return 2 * x.x - 3 * x.y + 0.5 * x.z + 1; };
  CellField f{"linear", {}};
  for (CellIndex c = 0; c < p.grid.cell_count(); ++c) {
    const Box b = p.grid.cell_box(p.grid.coord(c));
    f.values.push_back(linear(0.5 * (b.lo + b.hi)));
  }
  p.fields = {f, {"constant", std::vector<double>(std::size_t(p.grid.cell_count()), 7.0)}};
  Reconstruction r;
  // Inside the hull of the centres (x in [0.5, 3.5], y in [1, 2.5], z in [-0.5, 3]): exact.
  r.points = {{0.5, 1, -0.5},
              {2.2, 1.7, 0.9},
              {3.5, 2.5, 3},
              {1.1, 2.4, 2.9},
              // beyond the outermost centres: clamped onto them
              {0, 0, -1},
              {10, 1.7, 0.9}};
  const std::vector<DataArray> out = interpolate_fields(p, r, {"linear", "constant"});
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].name, "linear");
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_NEAR(out[0].values[i], linear(r.points[i]), 1e-12) << i;
  EXPECT_NEAR(out[0].values[4], linear({0.5, 1, -0.5}), 1e-12);
  EXPECT_NEAR(out[0].values[5], linear({3.5, 1.7, 0.9}), 1e-12);
  for (const double v : out[1].values) EXPECT_NEAR(v, 7.0, 1e-14);
  try {
    interpolate_fields(p, r, {"pressure"});
    ADD_FAILURE() << "no error for an unknown field";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("known: linear, constant"), std::string::npos) << e.what();
  }
}

TEST_F(Formats, FieldsWrittenAsPointArraysReadBack) {
  const Problem spheres = generate_case("spheres", {4});
  Problem p = spheres;
  CellField x{"x_centre", {}};
  for (CellIndex c = 0; c < p.grid.cell_count(); ++c)
    x.values.push_back((p.grid.coord(c)[0] + 0.5) / 4);
  p.fields.push_back(x);
  const Reconstruction r = vamir::testing::icosphere({0.5, 0.5, 0.5}, 0.3, 2, 1, 0);
  MeshWriteOptions o;
  o.point_arrays = interpolate_fields(p, r, {"x_centre"});
  write_reconstruction(r, path("sphere.vtp"), o);
  const ReconstructionFile back = read_reconstruction_file(path("sphere.vtp"));
  ASSERT_EQ(back.point_arrays.size(), 1u);
  for (std::size_t i = 0; i < r.points.size(); ++i)
    EXPECT_NEAR(back.point_arrays[0].values[i], std::clamp(r.points[i].x, 0.125, 0.875), 1e-12);
}

TEST_F(Formats, FaceCellValuesPickTheCellOfTheCentroid) {
  const Grid grid = make_uniform_grid(2, {2, 2, 1}, {0, 0, 0}, {1, 1, 1});
  Reconstruction r;
  r.dimension = 2;
  r.points = {{0.2, 0.5, 0}, {0.4, 0.5, 0}, {1.5, 1.8, 0}, {1.7, 1.2, 0}};
  r.faces = {{{0, 1, 1}, 0, 1}, {{2, 3, 3}, 0, 1}};
  EXPECT_EQ(face_cell_values(grid, r, {10, 11, 12, 13}), (std::vector<double>{10, 13}));
  EXPECT_THROW(face_cell_values(grid, r, {1, 2}), UsageError);
}

// ---- Per-material surfaces --------------------------------------------------------------------

TEST_F(Formats, SplitRegionsScoreBackToTheSameNumbers) {
  // Three blocks along z on a lattice with a node at 1/3 (not a float): 0 below, 1 in the
  // middle, 2 above; one block of 2 inside 1 as well.
  const std::array<std::vector<double>, 3> nodes{{{0, 0.5, 1}, {0, 0.5, 1}, {0, 1 / 3.0, 0.7, 1}}};
  const Reconstruction r = vamir::testing::block_reconstruction(
      nodes,
      [](int i, int j, int k) { return k == 0 ? 0 : (k == 1 && !(i == 1 && j == 1) ? 1 : 2); },
      {"bottom", "middle layer", "top"});
  Problem p;
  p.grid = make_uniform_grid(3, {3, 3, 3}, {0, 0, 0}, {1 / 3.0, 1 / 3.0, 1 / 3.0});
  p.materials = r.materials;
  const RegionVolumes exact = region_volumes(p.grid, r);
  p.fractions = Fractions::from_dense(p.grid.cell_count(), 3, [&](CellIndex c, int m) {
    return exact.of(c, m) / p.grid.cell_volume(c);
  });
  const Score original = score(p, r);

  for (const RegionFormat format : {RegionFormat::ply, RegionFormat::obj, RegionFormat::stl}) {
    const std::string dir = path("regions_" + std::to_string(int(format)));
    SplitOptions o;
    o.format = format;
    const std::vector<RegionFile> files = split_regions(r, dir, o);
    ASSERT_EQ(files.size(), 3u);
    EXPECT_EQ(fs::path(files[1].path).filename().string().substr(0, 12), "middle_layer");
    std::vector<Reconstruction> parts;
    for (const RegionFile& f : files) parts.push_back(read_region(f.path, f.material, 3));
    Reconstruction merged = merge(std::move(parts));
    merged.materials = p.materials;
    const Score back = score(p, merged);
    SCOPED_TRACE(files[0].path);
    // PLY and OBJ store doubles, STL (by its format) single-precision coordinates.
    const double tolerance = format == RegionFormat::stl ? 1e-7 : 1e-14;
    EXPECT_NEAR(back.e_max, original.e_max, tolerance);
    EXPECT_NEAR(back.e_mixed, original.e_mixed, tolerance);
    EXPECT_EQ(back.open_edges, 0);
    EXPECT_LT(back.partition_defect, format == RegionFormat::stl ? 1e-7 : 1e-12);
    for (int m = 0; m < 3; ++m)
      EXPECT_NEAR(back.materials[m].reconstructed, original.materials[m].reconstructed, tolerance);
    for (const auto& entry : fs::directory_iterator(dir))
      EXPECT_EQ(entry.path().filename().string().find(".vamir-"), std::string::npos)
          << entry.path();
  }
  EXPECT_THROW(split_regions(Reconstruction{2, {}, {}, {}}, path("flat")), UsageError);
}

}  // namespace
