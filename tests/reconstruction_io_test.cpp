// Reconstruction files: round trips in every format, and malformed, truncated and corrupted
// input (the region readers: region_file_test.cpp).
#include "vamir/meshio/reconstruction_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "mesh_file_fixtures.h"
#include "reconstruction_samples.h"
#include "vamir/error.h"
#include "vamir/io/detail/base64.h"

using namespace vamir;
using namespace vamir::io::detail;  // Base64Writer
using namespace vamir::samples;

namespace fs = std::filesystem;

namespace {

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void expect_same(const Reconstruction& a, const Reconstruction& b) {
  EXPECT_EQ(a.dimension, b.dimension);
  EXPECT_EQ(a.materials, b.materials);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i)
    EXPECT_EQ(a.points[i], b.points[i]) << "point " << i;
  ASSERT_EQ(a.faces.size(), b.faces.size());
  for (std::size_t f = 0; f < a.faces.size(); ++f) {
    EXPECT_EQ(a.faces[f].vertex, b.faces[f].vertex) << "face " << f;
    EXPECT_EQ(a.faces[f].front, b.faces[f].front) << "face " << f;
    EXPECT_EQ(a.faces[f].back, b.faces[f].back) << "face " << f;
  }
}

bool same(const ReconstructionFile& a, const ReconstructionFile& b) {
  const auto same_arrays = [](const std::vector<DataArray>& x, const std::vector<DataArray>& y) {
    if (x.size() != y.size()) return false;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (x[i].name != y[i].name || x[i].values != y[i].values) return false;
    return true;
  };
  const Reconstruction& r = a.reconstruction;
  const Reconstruction& s = b.reconstruction;
  if (r.dimension != s.dimension || r.materials != s.materials || r.points != s.points)
    return false;
  if (r.faces.size() != s.faces.size()) return false;
  for (std::size_t f = 0; f < r.faces.size(); ++f)
    if (r.faces[f].vertex != s.faces[f].vertex || r.faces[f].front != s.faces[f].front ||
        r.faces[f].back != s.faces[f].back)
      return false;
  return same_arrays(a.face_arrays, b.face_arrays) && same_arrays(a.point_arrays, b.point_arrays);
}

struct Variant {
  std::string extension;
  Encoding encoding;
  Compression compression;
  bool arrays;  ///< whether the format holds data arrays
};

const std::vector<Variant>& variants() {
  static const std::vector<Variant> all = {
      {"vtk", Encoding::ascii, Compression::none, true},
      {"vtk", Encoding::binary, Compression::none, true},
      {"vtp", Encoding::ascii, Compression::none, true},
      {"vtp", Encoding::binary, Compression::none, true},
      {"vtp", Encoding::binary, Compression::zlib, true},
      {"ply", Encoding::ascii, Compression::none, true},
      {"ply", Encoding::binary, Compression::none, true},
      {"obj", Encoding::ascii, Compression::none, false},
  };
  return all;
}

std::string variant_name(const Variant& v, int dimension) {
  return std::to_string(dimension) + "d_" + (v.encoding == Encoding::ascii ? "ascii" : "binary") +
         (v.compression == Compression::zlib ? "_zlib" : "") + "." + v.extension;
}

MeshWriteOptions encoded(Encoding encoding, Compression compression = Compression::none) {
  MeshWriteOptions options;
  options.encoding = encoding;
  options.compression = compression;
  return options;
}

MeshWriteOptions with_arrays(std::vector<DataArray> faces, std::vector<DataArray> points = {}) {
  MeshWriteOptions options;
  options.face_arrays = std::move(faces);
  options.point_arrays = std::move(points);
  return options;
}

MeshWriteOptions options_for(const Variant& v, const Reconstruction& r) {
  MeshWriteOptions options;
  options.encoding = v.encoding;
  options.compression = v.compression;
  if (!v.arrays) return options;
  std::vector<double> error, height;
  for (std::size_t f = 0; f < r.faces.size(); ++f)
    error.push_back(f == 0 ? 1e-300 : 1.0 / double(f + 6));
  for (const Vec3& p : r.points) height.push_back(p.y - 0.1);
  options.face_arrays = {{"cell_error", error}};
  options.point_arrays = {{"height", height}};
  return options;
}

}  // namespace

TEST(MeshFormat, FromExtension) {
  EXPECT_EQ(mesh_format_from_path("a/b.vtk"), MeshFormat::vtk);
  EXPECT_EQ(mesh_format_from_path("B.VTP"), MeshFormat::vtp);
  EXPECT_EQ(mesh_format_from_path("x.Ply"), MeshFormat::ply);
  EXPECT_EQ(mesh_format_from_path("x.obj"), MeshFormat::obj);
  EXPECT_EQ(mesh_format_from_path("x.off"), MeshFormat::off);
  EXPECT_EQ(mesh_format_from_path("x.stl"), MeshFormat::stl);
  EXPECT_THROW(mesh_format_from_path("x.vtu"), UsageError);
  EXPECT_THROW(mesh_format_from_path("dir.vtk/file"), UsageError);
}

TEST(ReconstructionFile, RoundTripsEveryFormatExactly) {
  const TempDir dir;
  for (const int dimension : {2, 3}) {
    const Reconstruction r = sample_reconstruction(dimension);
    for (const Variant& v : variants()) {
      SCOPED_TRACE(variant_name(v, dimension));
      const std::string path = dir.file(variant_name(v, dimension));
      const MeshWriteOptions options = options_for(v, r);
      write_reconstruction(r, path, options);
      const ReconstructionFile file = read_reconstruction_file(path);
      expect_same(file.reconstruction, r);
      ASSERT_EQ(file.face_arrays.size(), options.face_arrays.size());
      ASSERT_EQ(file.point_arrays.size(), options.point_arrays.size());
      for (std::size_t i = 0; i < options.face_arrays.size(); ++i) {
        EXPECT_EQ(file.face_arrays[i].name, options.face_arrays[i].name);
        EXPECT_EQ(file.face_arrays[i].values, options.face_arrays[i].values);
      }
      for (std::size_t i = 0; i < options.point_arrays.size(); ++i) {
        EXPECT_EQ(file.point_arrays[i].name, options.point_arrays[i].name);
        EXPECT_EQ(file.point_arrays[i].values, options.point_arrays[i].values);
      }
    }
  }
}

TEST(ReconstructionFile, EmptyAndUnnamedRoundTrip) {
  const TempDir dir;
  for (const Variant& v : variants()) {
    SCOPED_TRACE(v.extension);
    for (const int dimension : {2, 3}) {
      Reconstruction empty;
      empty.dimension = dimension;
      const std::string path = dir.file("empty." + v.extension);
      write_reconstruction(empty, path, encoded(v.encoding, v.compression));
      expect_same(read_reconstruction(path), empty);
    }
    Reconstruction unnamed = sample_reconstruction(3);
    unnamed.materials.clear();
    const std::string path = dir.file("unnamed." + v.extension);
    write_reconstruction(unnamed, path, encoded(v.encoding, v.compression));
    expect_same(read_reconstruction(path), unnamed);
  }
}

TEST(ReconstructionFile, WritesTheDocumentedLayout) {
  const TempDir dir;
  const Reconstruction r = sample_reconstruction(2);
  const std::string vtk = dir.file("r.vtk");
  write_reconstruction(r, vtk, encoded(Encoding::ascii));
  const std::string text = read_bytes(vtk);
  EXPECT_NE(text.find("material_names 1 3 string\nliquid%20water\nair\n100%25%20steel\n"),
            std::string::npos);
  EXPECT_NE(text.find("dimension 1 1 int\n2\n"), std::string::npos);
  EXPECT_NE(text.find("LINES 7 21\n"), std::string::npos);
  EXPECT_NE(text.find("front_material 1 7 int\n-1 -1 -1 -1 -1 -1 2\n"), std::string::npos);
  EXPECT_NE(text.find("back_material 1 7 int\n0 2 2 2 0 0 0\n"), std::string::npos);
  const std::string obj = dir.file("r.obj");
  write_reconstruction(sample_reconstruction(3), obj);
  const std::string obj_text = read_bytes(obj);
  EXPECT_EQ(obj_text.rfind("# vamir counts 8 12\n# vamir dimension 3\n", 0), 0u);
  EXPECT_NE(obj_text.find("g front_-1_back_0\nf 1 4 3\n"), std::string::npos);
  EXPECT_NE(obj_text.find("g front_2_back_0\nf 2 3 7\n"), std::string::npos);
}

TEST(ReconstructionFile, ReadsVtk5OffsetsAndMetadata) {
  const TempDir dir;
  const std::string path =
      write_text(dir.file("v5.vtk"),
                 "# vtk DataFile Version 5.1\nvtk output\nASCII\nDATASET POLYDATA\n"
                 "FIELD FieldData 1\nmaterial_names 1 2 string\nair%20x\no%25l\n\n"
                 "POINTS 3 double\n0 0 0 1 0 0 0 1 0\n"
                 "METADATA\nINFORMATION 1\nNAME L2_NORM_RANGE LOCATION vtkDataArray\nDATA 2 0 1\n\n"
                 "POLYGONS 2 3\nOFFSETS vtktypeint64\n0 3\nCONNECTIVITY vtktypeint64\n0 1 2\n"
                 "CELL_DATA 1\nSCALARS front_material int 1\nLOOKUP_TABLE default\n1\n"
                 "FIELD FieldData 2\nback_material 1 1 vtktypeint64\n0\n"
                 "normal 3 1 float\n0 0 1\nMETADATA\nCOMPONENT_NAMES\nx\ny\nz\n\n");
  const ReconstructionFile file = read_reconstruction_file(path);
  EXPECT_EQ(file.reconstruction.dimension, 3);
  EXPECT_EQ(file.reconstruction.materials, (std::vector<std::string>{"air x", "o%l"}));
  ASSERT_EQ(file.reconstruction.faces.size(), 1u);
  EXPECT_EQ(file.reconstruction.faces[0].vertex, (std::array<std::uint32_t, 3>{0, 1, 2}));
  EXPECT_EQ(file.reconstruction.faces[0].front, 1);
  EXPECT_EQ(file.reconstruction.faces[0].back, 0);
  EXPECT_TRUE(file.face_arrays.empty());  // the 3-component normal is not kept
}

TEST(ReconstructionFile, ReadsInlineBase64AndBigEndianVtp) {
  const TempDir dir;
  // Header and data encoded together (VTK's uncompressed inline layout), big-endian UInt32 headers.
  const auto base64 = [](const std::string& bytes) {
    std::ostringstream out;
    Base64Writer writer(out);
    writer.write(bytes.data(), bytes.size());
    writer.finish();
    return out.str();
  };
  const auto big = [](auto value) {
    std::string b(reinterpret_cast<const char*>(&value), sizeof value);
    return std::string(b.rbegin(), b.rend());
  };
  const auto payload = [&](const std::string& data) {
    return base64(big(std::uint32_t(data.size())) + data);
  };
  std::string points,
      connectivity = big(std::int32_t(0)) + big(std::int32_t(1)) + big(std::int32_t(2));
  for (const double c : {0.0, 0.0, 0.0, 0.1, 0.0, 0.0, 0.0, 1.0 / 3.0, 0.0}) points += big(c);
  const std::string text =
      "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"BigEndian\">\n<PolyData>\n"
      "<Piece NumberOfPoints=\"3\" NumberOfPolys=\"1\">\n<CellData>\n"
      "<DataArray type=\"Int8\" Name=\"front_material\" format=\"binary\">" +
      payload(big(std::int8_t(-1))) +
      "</DataArray>\n<DataArray type=\"Int16\" Name=\"back_material\" format=\"binary\">" +
      payload(big(std::int16_t(5))) +
      "</DataArray>\n</CellData>\n<Points>\n"
      "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"binary\">\n" +
      payload(points) +
      "\n<InformationKey name=\"L2_NORM_RANGE\"><Value "
      "index=\"0\">0</Value></InformationKey>\n</DataArray>\n"
      "</Points>\n<Polys>\n<DataArray type=\"Int32\" Name=\"connectivity\" format=\"binary\">" +
      payload(connectivity) +
      "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"binary\">" +
      payload(big(std::int32_t(3))) + "</DataArray>\n</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  const Reconstruction r = read_reconstruction(write_text(dir.file("b.vtp"), text));
  EXPECT_EQ(r.dimension, 3);
  ASSERT_EQ(r.points.size(), 3u);
  EXPECT_EQ(r.points[1].x, 0.1);
  EXPECT_EQ(r.points[2].y, 1.0 / 3.0);
  ASSERT_EQ(r.faces.size(), 1u);
  EXPECT_EQ(r.faces[0].front, -1);
  EXPECT_EQ(r.faces[0].back, 5);
}

TEST(ReconstructionFile, RejectsBrokenContentsWithOneLine) {
  const TempDir dir;
  const std::string head = "# vtk DataFile Version 4.2\nt\nASCII\nDATASET POLYDATA\n";
  const std::string points = "POINTS 3 double\n0 0 0 1 0 0 0 1 0\n";
  const std::string triangle = "POLYGONS 1 4\n3 0 1 2\n";
  const auto cells = [](const std::string& front, const std::string& back) {
    return "CELL_DATA 1\nFIELD FieldData 2\nfront_material 1 1 double\n" + front +
           "\nback_material 1 1 int\n" + back + "\n";
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {head + points + triangle + "CELL_DATA 1\nFIELD FieldData 1\nfront_material 1 1 int\n0\n",
       "back_material"},
      {head + points + "POLYGONS 1 4\n3 0 1 3\n" + cells("0", "1"), "refers to point 3"},
      {head + points + "POLYGONS 1 5\n4 0 1 2 0\n" + cells("0", "1"), "has 4 points"},
      {head + points + triangle + cells("1.5", "0"), "not an integer"},
      {head + points + triangle + cells("-2", "0"), "not an integer in [-1"},
      {head + points + triangle + cells("0", "70000"), "not an integer in [-1"},
      {head + "FIELD FieldData 1\nmaterial_names 1 1 string\na\n" + points + triangle +
           cells("0", "1"),
       "names only 1"},
      {head + "FIELD FieldData 1\ndimension 1 1 int\n4\n" + points + triangle + cells("0", "1"),
       "not 2 or 3"},
      {head + "FIELD FieldData 1\ndimension 1 1 int\n2\n" + points + triangle + cells("0", "1"),
       "holds polygons"},
      {head + "POINTS 2 double\n0 0 0.5 1 0 0\nLINES 1 3\n2 0 1\n" + cells("0", "1"), "z = 0.5"},
      {head + "POINTS 3 double\n0 0 0 nan 0 0 0 1 0\n" + triangle + cells("0", "1"), "not finite"},
      {head + points + triangle + "CELL_DATA 2\nFIELD FieldData 1\nfront_material 1 2 int\n0 0\n",
       "CELL_DATA 2"},
      {head + points + triangle + cells("0", "1") +
           "POINT_DATA 3\nSCALARS h double\nLOOKUP_TABLE default\n1 2\n",
       "h"},
      {head + "POINTS 1000000000000 double\n0 0 0\n", "exceed the limit"},
      {head + "POINTS 100000000 double\n0 0 0\n", "cannot fit"},
      {head + points + "POLYGONS 100000000 400000000\n3 0 1 2\n", "cannot fit"},
      {head + points + "POLYGONS 1 4\n7 0 1 2\n", "runs past"},
      {head + points + "POLYGONS 1 4\n3 0 1 2\nCELL_DATA 1\nBOGUS x\n", "unexpected keyword"},
      {"# vtk DataFile Version 4.2\nt\nASCII\nDATASET STRUCTURED_POINTS\n", "not POLYDATA"},
      {"solid x\n", "not a legacy VTK file"},
      {head + points + "LINES 1 3\n2 0 1\n" + triangle, "mixes polygons and lines"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string path =
        write_text(dir.file("bad" + std::to_string(i) + ".vtk"), cases[i].first);
    SCOPED_TRACE(cases[i].first);
    expect_input_error_naming(
        path, [&] { read_reconstruction(path); }, cases[i].second);
  }
  expect_input_error_naming(
      dir.file("missing.vtk"), [&] { read_reconstruction(dir.file("missing.vtk")); },
      "no such file");
}

TEST(ReconstructionFile, RejectsBrokenXmlAndPly) {
  const TempDir dir;
  const std::string piece =
      "<VTKFile type=\"PolyData\" header_type=\"UInt64\"><PolyData><Piece NumberOfPoints=\"";
  const std::vector<std::pair<std::string, std::string>> vtp = {
      {piece + "99999999999\"></Piece></PolyData></VTKFile>", "NumberOfPoints"},
      {piece +
           "3\" NumberOfPolys=\"1\"><Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" "
           "format=\"appended\" offset=\"0\"/></Points></Piece></PolyData>"
           "<AppendedData "
           "encoding=\"raw\">_\xff\xff\xff\xff\xff\xff\xff\x0f</AppendedData></VTKFile>",
       "bytes"},
      {"<VTKFile type=\"ImageData\"></VTKFile>", "not PolyData"},
      {"<VTKFile type=\"PolyData\"><PolyData>", "ends inside"},
      {"<VTKFile type=\"PolyData\" compressor=\"vtkLZ4DataCompressor\"></VTKFile>",
       "unsupported compressor"},
  };
  for (std::size_t i = 0; i < vtp.size(); ++i) {
    const std::string path = write_text(dir.file("bad" + std::to_string(i) + ".vtp"), vtp[i].first);
    expect_input_error_naming(
        path, [&] { read_reconstruction(path); }, vtp[i].second);
  }
  const std::vector<std::pair<std::string, std::string>> ply = {
      {"ply\nformat ascii 1.0\nelement vertex 1000000000\nproperty float x\nend_header\n",
       "cannot fit"},
      {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n1\n",
       "lacks x, y or z"},
      {"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float "
       "y\n"
       "property float z\nend_header\n\x01\x02",
       "cannot fit"},
      {"ply\nformat ascii 1.0\nelement vertex 1\n", "end_header"},
      {"OFF\n", "not a PLY file"},
  };
  for (std::size_t i = 0; i < ply.size(); ++i) {
    const std::string path = write_text(dir.file("bad" + std::to_string(i) + ".ply"), ply[i].first);
    expect_input_error_naming(
        path, [&] { read_reconstruction(path); }, ply[i].second);
  }
  const std::string obj = write_text(dir.file("plain.obj"), cube_obj());
  expect_input_error_naming(
      obj, [&] { read_reconstruction(obj); }, "front_material");
}

// Every cut of every written file either fails with a one-line InputError naming the file, or
// (when only trailing blanks or closing tags after appended data are cut) reads back the same.
TEST(ReconstructionFile, TruncatedFilesFailCleanly) {
  const TempDir dir;
  int failures = 0, identical = 0;
  for (const int dimension : {2, 3}) {
    const Reconstruction r = sample_reconstruction(dimension);
    for (const Variant& v : variants()) {
      const std::string name = variant_name(v, dimension);
      SCOPED_TRACE(name);
      const std::string original = dir.file(name);
      write_reconstruction(r, original, options_for(v, r));
      const ReconstructionFile expected = read_reconstruction_file(original);
      const std::string bytes = read_bytes(original);
      const std::string cut = dir.file("cut_" + name);
      for (std::size_t length = 0; length < bytes.size(); ++length) {
        write_text(cut, bytes.substr(0, length));
        try {
          const ReconstructionFile got = read_reconstruction_file(cut);
          ASSERT_TRUE(same(got, expected))
              << "a cut at " << length << " of " << bytes.size() << " reads back different data";
          ++identical;
        } catch (const InputError& e) {
          ASSERT_EQ(std::string(e.what()).rfind(cut, 0), 0u) << e.what();
          ASSERT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
          ++failures;
        }
      }
    }
  }
  EXPECT_GT(failures, 10000);
  EXPECT_LT(identical, 400);
}

// Random byte changes must end in an InputError or in some reconstruction, never a crash, an
// allocation failure or another exception.
TEST(ReconstructionFile, CorruptedFilesNeverCrash) {
  const TempDir dir;
  std::mt19937 random(20240607);
  for (const int dimension : {2, 3}) {
    const Reconstruction r = sample_reconstruction(dimension);
    for (const Variant& v : variants()) {
      const std::string name = variant_name(v, dimension);
      const std::string original = dir.file(name);
      write_reconstruction(r, original, options_for(v, r));
      const std::string bytes = read_bytes(original);
      const std::string bad = dir.file("bad_" + name);
      for (int trial = 0; trial < 300; ++trial) {
        std::string mutated = bytes;
        const int changes = 1 + int(random() % 4);
        for (int c = 0; c < changes; ++c) {
          const std::size_t at = random() % mutated.size();
          const char replacements[] = {'\0', '\xff', '9', '-', ' ', '\n', '<', char(random())};
          mutated[at] = replacements[random() % sizeof replacements];
        }
        write_text(bad, mutated);
        try {
          read_reconstruction_file(bad);
        } catch (const InputError& e) {
          ASSERT_EQ(std::string(e.what()).rfind(bad, 0), 0u) << e.what();
        }
      }
    }
  }
}

TEST(ReconstructionFile, WriteRejectsBadRequests) {
  const TempDir dir;
  const Reconstruction r = sample_reconstruction(3);
  EXPECT_THROW(write_reconstruction(r, dir.file("r.stl")), UsageError);
  EXPECT_THROW(write_reconstruction(r, dir.file("r.off")), UsageError);
  EXPECT_THROW(write_reconstruction(r, dir.file("r.txt")), UsageError);
  EXPECT_THROW(
      write_reconstruction(r, dir.file("r.vtk"), encoded(Encoding::binary, Compression::zlib)),
      UsageError);
  EXPECT_THROW(
      write_reconstruction(r, dir.file("r.vtp"), encoded(Encoding::ascii, Compression::zlib)),
      UsageError);
  const std::vector<double> per_face(r.faces.size(), 0.5);
  EXPECT_THROW(write_reconstruction(r, dir.file("r.obj"), with_arrays({{"e", per_face}})),
               UsageError);
  EXPECT_THROW(write_reconstruction(r, dir.file("r.vtk"), with_arrays({{"e", {1, 2}}})),
               UsageError);
  EXPECT_THROW(write_reconstruction(r, dir.file("r.vtk"), with_arrays({{"two words", per_face}})),
               UsageError);
  EXPECT_THROW(
      write_reconstruction(r, dir.file("r.vtk"), with_arrays({{"back_material", per_face}})),
      UsageError);
  EXPECT_THROW(
      write_reconstruction(r, dir.file("r.vtk"), with_arrays({{"e", per_face}, {"e", per_face}})),
      UsageError);
  EXPECT_THROW(
      write_reconstruction(r, dir.file("r.ply"), with_arrays({}, {{"x", std::vector<double>(8)}})),
      UsageError);
  Reconstruction broken = r;
  broken.faces[3].vertex[1] = 8;
  EXPECT_THROW(write_reconstruction(broken, dir.file("r.vtk")), UsageError);
  broken = r;
  broken.faces[0].back = 3;
  EXPECT_THROW(write_reconstruction(broken, dir.file("r.vtk")), UsageError);
  broken = sample_reconstruction(2);
  broken.faces[0].vertex[2] = 0;
  EXPECT_THROW(write_reconstruction(broken, dir.file("r.vtk")), UsageError);
  EXPECT_FALSE(fs::exists(dir.file("r.vtk")));
}
