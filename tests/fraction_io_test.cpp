// Fraction files: round trips through every format and layout, files written by hand in the forms
// other tools produce, and malformed or truncated files that must fail cleanly.
#include "vamir/io/fraction_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "vamir/error.h"
#include "vamir/limits.h"

using namespace vamir;
namespace fs = std::filesystem;

namespace {

const std::vector<FractionFormat> all_formats = {
    FractionFormat::vtk_ascii,  FractionFormat::vtk_binary, FractionFormat::vti_ascii,
    FractionFormat::vti_base64, FractionFormat::vti_raw,    FractionFormat::vtr_ascii,
    FractionFormat::vtr_base64, FractionFormat::vtr_raw};
const std::vector<WriteOptions::Layout> all_layouts = {WriteOptions::Layout::array_per_material,
                                                       WriteOptions::Layout::multi_component};

std::string extension(FractionFormat f) { return "." + std::string(format_name(f).substr(0, 3)); }
std::string file_name(std::string stem, FractionFormat f) { return stem += extension(f); }
bool is_image(FractionFormat f) { return extension(f) == ".vti"; }

// Cell c holds material c % M and, unless they coincide, (7c + 3) % M, with fractions from
// {1/4, 1/2, 3/4} so that every sum is exactly 1.
Problem sample(int dimension, bool uniform, int materials, CellCoord cells) {
  Problem p;
  if (dimension == 2) cells[2] = 1;
  if (uniform) {
    p.grid = make_uniform_grid(dimension, cells, {0.5, -1, 2}, {0.25, 0.5, 1.5});
  } else {
    std::array<std::vector<double>, 3> nodes;
    for (int a = 0; a < 3; ++a)
      for (int i = 0; i <= cells[a]; ++i) nodes[a].push_back(a - 1 + 0.1 * i * i + 0.05 * i);
    p.grid = make_grid(dimension, nodes, "sample");
  }
  for (int m = 0; m < materials; ++m)
    p.materials.push_back(m == 1 ? "oil & gas <\"light\">"
                                 : (m == 2 ? "steel 304 100%" : "m" + std::to_string(m)));
  const CellIndex n = p.grid.cell_count();
  std::vector<std::vector<MaterialFraction>> lists(static_cast<std::size_t>(n));
  for (CellIndex c = 0; c < n; ++c) {
    const MaterialId a = MaterialId(c % materials), b = MaterialId((7 * c + 3) % materials);
    if (a == b) {
      lists[std::size_t(c)] = {{a, 1.0}};
    } else {
      const double fa = 0.25 * double(1 + c % 3);
      lists[std::size_t(c)] = {{a, fa}, {b, 1 - fa}};
    }
  }
  p.fractions = Fractions::from_cells(std::move(lists));
  CellField temperature{"temperature", {}}, pressure{"pressure (Pa)", {}};
  for (CellIndex c = 0; c < n; ++c) {
    temperature.values.push_back(300 + 0.1 * double(c));
    pressure.values.push_back(-1e5 / double(c + 1));
  }
  p.fields = {temperature, pressure};
  return p;
}

void expect_same(const Problem& a, const Problem& b, const std::string& context) {
  SCOPED_TRACE(context);
  ASSERT_EQ(a.grid.dimension, b.grid.dimension);
  for (int axis = 0; axis < 3; ++axis) {
    ASSERT_EQ(a.grid.nodes[axis].size(), b.grid.nodes[axis].size());
    for (std::size_t i = 0; i < a.grid.nodes[axis].size(); ++i)
      EXPECT_NEAR(a.grid.nodes[axis][i], b.grid.nodes[axis][i], 1e-14);
  }
  EXPECT_EQ(a.materials, b.materials);
  ASSERT_EQ(a.fractions.cell_count(), b.fractions.cell_count());
  for (CellIndex c = 0; c < a.fractions.cell_count(); ++c) {
    const auto ca = a.fractions.cell(c), cb = b.fractions.cell(c);
    ASSERT_TRUE(std::equal(ca.begin(), ca.end(), cb.begin(), cb.end())) << "cell " << c;
  }
  ASSERT_EQ(a.fields.size(), b.fields.size());
  for (std::size_t f = 0; f < a.fields.size(); ++f) {
    EXPECT_EQ(a.fields[f].name, b.fields[f].name);
    EXPECT_EQ(a.fields[f].values, b.fields[f].values);
  }
}

class FractionIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("vamir_fraction_io_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write_text(const std::string& name, const std::string& content) const {
    const std::string p = path(name);
    fs::remove(p);  // a fresh file: truncating one in place is slow on some file systems
    std::ofstream(p, std::ios::binary) << content;
    return p;
  }
  static std::string slurp(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  // Reading `file` must throw an InputError whose message names the file and contains `what`.
  static void expect_input_error(const std::string& file, const std::string& what = "") {
    try {
      read_fractions(file);
      ADD_FAILURE() << file << " was read without error";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(file), std::string::npos) << message;
      EXPECT_NE(message.find(what), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }

  fs::path dir_;
};

TEST_F(FractionIo, RoundTripsEveryFormatLayoutAndGrid) {
  int files = 0;
  for (const int dimension : {2, 3})
    for (const bool uniform : {true, false}) {
      const Problem p = sample(dimension, uniform, 4, {5, 3, 2});
      for (const auto format : all_formats)
        for (const auto layout : all_layouts) {
          const std::string file = path(file_name("p", format));
          if (is_image(format) && !uniform) {
            EXPECT_THROW(write_fractions(p, file, {format, layout}), UsageError);
            continue;
          }
          write_fractions(p, file, {format, layout});
          expect_same(p, read_fractions(file),
                      std::string(format_name(format)) + " " + std::string(layout_name(layout)) +
                          " " + std::to_string(dimension) + "D " +
                          (uniform ? "uniform" : "rectilinear"));
          ++files;
        }
    }
  EXPECT_EQ(files, 2 * (2 * 8 + 2 * 5));
}

TEST_F(FractionIo, TwoDimensionalFilesHaveOneZPoint) {
  const Problem p = sample(2, true, 3, {4, 3, 1});
  write_fractions(p, path("p.vtk"), {FractionFormat::vtk_ascii});
  EXPECT_NE(slurp(path("p.vtk")).find("DIMENSIONS 5 4 1\n"), std::string::npos);
  write_fractions(p, path("p.vti"), {FractionFormat::vti_ascii});
  EXPECT_NE(slurp(path("p.vti")).find("WholeExtent=\"0 4 0 3 0 0\""), std::string::npos);
  const Problem q = read_fractions(path("p.vti"));
  EXPECT_EQ(q.grid.dimension, 2);
  EXPECT_EQ(q.grid.nodes[2], (std::vector<double>{0, 1}));
}

TEST_F(FractionIo, ThreeHundredMaterialsOnATinyGrid) {
  const Problem p = sample(3, true, 300, {10, 6, 5});
  for (const auto format : all_formats)
    for (const auto layout : all_layouts) {
      const std::string file = path(file_name("many", format));
      write_fractions(p, file, {format, layout});
      const Problem q = read_fractions(file);
      ASSERT_EQ(q.material_count(), 300);
      expect_same(p, q, std::string(format_name(format)) + " " + std::string(layout_name(layout)));
    }
}

TEST_F(FractionIo, IdenticalFractionsAcrossFormats) {
  // Fractions that are not short binary numbers must still agree to the bit in every format.
  Problem p = sample(3, true, 3, {3, 2, 2});
  std::vector<std::vector<MaterialFraction>> lists;
  for (CellIndex c = 0; c < p.grid.cell_count(); ++c) {
    const double a = 1.0 / double(c + 3), b = 1.0 / 7;
    lists.push_back({{0, a}, {1, b}, {2, 1 - a - b}});
  }
  p.fractions = Fractions::from_cells(lists);
  std::vector<Problem> read;
  for (const auto format : all_formats) {
    write_fractions(p, path(file_name("x", format)), {format});
    read.push_back(read_fractions(path(file_name("x", format))));
  }
  for (std::size_t i = 1; i < read.size(); ++i)
    expect_same(read[0], read[i], std::string(format_name(all_formats[i])));
}

TEST_F(FractionIo, AutomaticFormatAndNames) {
  EXPECT_EQ(format_for_path("a/b.VTK"), FractionFormat::vtk_binary);
  EXPECT_EQ(format_for_path("b.vti"), FractionFormat::vti_raw);
  EXPECT_EQ(format_for_path("b.vtr"), FractionFormat::vtr_raw);
  EXPECT_THROW(format_for_path("b.dat"), UsageError);
  for (const auto name : format_names()) EXPECT_EQ(format_name(format_from_name(name)), name);
  EXPECT_THROW(format_from_name("vtk"), UsageError);
  EXPECT_EQ(layout_from_name("multi_component"), WriteOptions::Layout::multi_component);
  EXPECT_THROW(layout_from_name("dense"), UsageError);
  const Problem p = sample(3, true, 2, {2, 2, 2});
  EXPECT_THROW(write_fractions(p, path("p.vti"), {FractionFormat::vtk_ascii}), UsageError);
  EXPECT_THROW(write_fractions(p, path("p.dat")), UsageError);
  write_fractions(p, path("p.dat"), {FractionFormat::vti_base64});
  expect_same(p, read_fractions(path("p.dat")), "content decides the reader");
}

TEST_F(FractionIo, RefusesNamesThatWouldNotReadBack) {
  Problem p = sample(3, true, 2, {2, 2, 2});
  p.fields[0].name = "vf_x";
  EXPECT_THROW(write_fractions(p, path("p.vtk")), InputError);
  p.fields[0].name = "fractions";
  EXPECT_THROW(write_fractions(p, path("p.vtk")), InputError);
  p = sample(3, true, 2, {2, 2, 2});
  p.materials[1] = p.materials[0];
  EXPECT_THROW(write_fractions(p, path("p.vtk")), InputError);
  EXPECT_FALSE(fs::exists(path("p.vtk")));
}

// Files in the forms ParaView, VisIt and hand-made scripts produce.
TEST_F(FractionIo, LegacyScalarsWithoutPrefixAreMaterials) {
  const std::string file =
      write_text("plain.vtk",
                 "# vtk DataFile Version 3.0\nfoo\nASCII\nDATASET STRUCTURED_POINTS\n"
                 "DIMENSIONS 3 2 1\nORIGIN 0 0 0\nSPACING 0.5 1 1\n"
                 "POINT_DATA 6\nSCALARS p float\nLOOKUP_TABLE default\n1 2 3 4 5 6\n"
                 "CELL_DATA 2\nSCALARS copper double 1\nLOOKUP_TABLE default\n0.25 1\n"
                 "SCALARS steel float\nLOOKUP_TABLE default\n0.75 0\n"
                 "SCALARS vtkGhostType unsigned_char\nLOOKUP_TABLE default\n0 0\n"
                 "VECTORS velocity double\n1 2 3 4 5 6\n");
  const Problem p = read_fractions(file);
  EXPECT_EQ(p.grid.dimension, 2);
  EXPECT_EQ(p.materials, (std::vector<std::string>{"copper", "steel"}));
  EXPECT_EQ(p.fractions.of(0, 1), 0.75);
  ASSERT_EQ(p.fields.size(), 4u);
  EXPECT_EQ(p.fields[0].name, "vtkGhostType");
  EXPECT_EQ(p.fields[2].name, "velocity_1");
  EXPECT_EQ(p.fields[2].values, (std::vector<double>{2, 5}));
}

TEST_F(FractionIo, NumbersBeyondTheRangeOfDoubles) {
  const std::string file = write_text(
      "range.vtk",
      "# vtk DataFile Version 3.0\nfoo\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 3 2 1\n"
      "CELL_DATA 2\nFIELD f 3\nvf_a 1 2 double\n1 0\nvf_b 1 2 double\n1e-320 1\n"
      "t 1 2 double\n1e999 -1e999\n");
  const Problem p = read_fractions(file);
  EXPECT_EQ(p.fractions.of(0, 1), 1e-320);
  EXPECT_EQ(p.fields[0].values[0], std::numeric_limits<double>::infinity());
  EXPECT_EQ(p.fields[0].values[1], -std::numeric_limits<double>::infinity());
}

TEST_F(FractionIo, PrefixedArraysAreMaterialsAndTheRestFields) {
  const std::string file = write_text(
      "prefixed.vtk",
      "# vtk DataFile Version 5.1\nfoo\nascii\nDATASET RECTILINEAR_GRID\nDIMENSIONS 3 2 2\n"
      "X_COORDINATES 3 float\n0 1 3\nY_COORDINATES 2 double\n0 1\nZ_COORDINATES 2 int\n0 2\n"
      "CELL_DATA 2\nSCALARS temperature double\nLOOKUP_TABLE default\n300 310\n"
      "FIELD FieldData 2\nvf_a%20b 1 2 double\n0.5 1\nvf_c 1 2 float\n0.5 0\n");
  const Problem p = read_fractions(file);
  EXPECT_EQ(p.grid.dimension, 3);
  EXPECT_EQ(p.grid.nodes[0], (std::vector<double>{0, 1, 3}));
  EXPECT_EQ(p.materials, (std::vector<std::string>{"a b", "c"}));
  ASSERT_EQ(p.fields.size(), 1u);
  EXPECT_EQ(p.fields[0].values, (std::vector<double>{300, 310}));
}

TEST_F(FractionIo, MultiComponentFractionsWithAndWithoutNames) {
  const std::string head =
      "# vtk DataFile Version 4.2\nfoo\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 3 2 1\n"
      "SPACING 1 1 1\nORIGIN 0 0 0\nCELL_DATA 2\nSCALARS fractions double 2\nLOOKUP_TABLE default\n"
      "0.25 0.75 1 0\n";
  EXPECT_EQ(read_fractions(write_text("a.vtk", head)).materials,
            (std::vector<std::string>{"material_0", "material_1"}));
  const Problem p = read_fractions(write_text(
      "b.vtk", head + "METADATA\nCOMPONENT_NAMES\ncop%20per\nsteel\n"
                      "INFORMATION 1\nNAME L2_NORM_RANGE LOCATION vtkDataArray\n"
                      "DATA 2 0.79 1\n\nSCALARS vf_x double\nLOOKUP_TABLE default\n1 1\n"));
  EXPECT_EQ(p.materials, (std::vector<std::string>{"cop per", "steel"}));
  EXPECT_EQ(p.fields.size(), 1u);
  const std::string vti =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\">\n"
      "<ImageData WholeExtent=\"0 2 0 1 0 0\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n<FieldData>"
      "<Array type=\"String\" Name=\"s\" NumberOfTuples=\"1\" format=\"ascii\">97 "
      "0</Array></FieldData>\n"
      "<Piece Extent=\"0 2 0 1 0 0\"><PointData/><CellData Scalars=\"t\">\n"
      "<DataArray type=\"Float32\" Name=\"fractions\" NumberOfComponents=\"2\" "
      "ComponentName1=\"b&amp;c\" "
      "format=\"ascii\">0.25 0.75 1 0<InformationKey name=\"x\"/></DataArray>\n"
      "<!-- a comment -->\n<DataArray type=\"Int32\" Name=\"t\" format=\"ascii\">7 8</DataArray>\n"
      "</CellData></Piece></ImageData></VTKFile>\n";
  const Problem q = read_fractions(write_text("c.vti", vti));
  EXPECT_EQ(q.materials, (std::vector<std::string>{"material_0", "b&c"}));
  ASSERT_EQ(q.fields.size(), 1u);
  EXPECT_EQ(q.fields[0].values, (std::vector<double>{7, 8}));
}

TEST_F(FractionIo, XmlBigEndianUInt32HeadersAndZlib) {
  // One array a = {0.25, 1} and b = {0.75, 0} as big-endian Float64 with UInt32 headers, base64.
  const std::string vti =
      "<VTKFile type=\"ImageData\" byte_order=\"BigEndian\" header_type=\"UInt32\">"
      "<ImageData WholeExtent=\"0 2 0 1 0 0\"><Piece Extent=\"0 2 0 1 0 0\"><CellData>"
      "<DataArray type=\"Float64\" Name=\"a\" "
      "format=\"binary\">AAAAED/QAAAAAAAAP/AAAAAAAAA=</DataArray>"
      "<DataArray type=\"Float64\" Name=\"b\" "
      "format=\"binary\">AAAAEA==P+gAAAAAAAAAAAAAAAAAAA==</DataArray>"
      "</CellData></Piece></ImageData></VTKFile>";
  const Problem p = read_fractions(write_text("be.vti", vti));
  EXPECT_EQ(p.fractions.of(0, 0), 0.25);
  EXPECT_EQ(p.fractions.of(0, 1), 0.75);
  EXPECT_EQ(p.fractions.of(1, 0), 1.0);
  // The same written by VTK 9.1 with vtkZLibDataCompressor, inline and appended.
  const std::string zlib_head =
      "<VTKFile type=\"ImageData\" version=\"0.1\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt32\" "
      "compressor=\"vtkZLibDataCompressor\"><ImageData WholeExtent=\"0 2 0 1 0 0\" Origin=\"0 0 "
      "0\" "
      "Spacing=\"0.5 1 1\" Direction=\"1 0 0 0 1 0 0 0 1\"><Piece Extent=\"0 2 0 1 0 "
      "0\"><CellData>";
  const Problem z = read_fractions(write_text(
      "z.vti",
      zlib_head +
          "<DataArray type=\"Float64\" Name=\"fractions\" NumberOfComponents=\"2\" "
          "format=\"binary\">AQAAAACAAAAgAAAAFwAAAA==eJxjYACBC/ZgiuEFlP4ApRkYADt9A2Y=</DataArray>"
          "</CellData></Piece></ImageData></VTKFile>"));
  EXPECT_EQ(z.fractions.of(0, 1), 0.75);
  const Problem za = read_fractions(write_text(
      "za.vti", zlib_head +
                    "<DataArray type=\"Float64\" Name=\"fractions\" NumberOfComponents=\"2\" "
                    "format=\"appended\" offset=\"0\"/><DataArray type=\"Float64\" Name=\"temp\" "
                    "format=\"appended\" offset=\"56\"/></CellData></Piece></ImageData>"
                    "<AppendedData encoding=\"base64\">\n   "
                    "_AQAAAACAAAAgAAAAFwAAAA==eJxjYACBC/ZgiuEFlP4ApRkYADt9A2Y="
                    "AQAAAACAAAAQAAAAEgAAAA==eJxjYACBH/ZgioHFAQAMPwF8\n</AppendedData></VTKFile>"));
  ASSERT_EQ(za.fields.size(), 1u);
  EXPECT_EQ(za.fields[0].values, (std::vector<double>{1.5, 2.5}));
}

TEST_F(FractionIo, MalformedFilesFailWithTheFileAndTheProblem) {
  const std::string legacy = "# vtk DataFile Version 3.0\nt\nASCII\nDATASET STRUCTURED_POINTS\n";
  const std::string good_dims = "DIMENSIONS 3 2 1\nSPACING 1 1 1\nORIGIN 0 0 0\n";
  const std::string cells = "CELL_DATA 2\nSCALARS a double\nLOOKUP_TABLE default\n";
  const std::string image =
      "<VTKFile type=\"ImageData\"><ImageData WholeExtent=\"0 2 0 1 0 0\">"
      "<Piece><CellData>";
  const std::string image_end = "</CellData></Piece></ImageData></VTKFile>\n";
  const std::string absurd_cells = std::to_string(max_cells_per_axis + 2);
  const std::pair<std::string, std::string> cases[] = {
      {"", "neither a legacy VTK file"},
      {"hello\n", "neither a legacy VTK file"},
      {legacy, "no DIMENSIONS"},
      {legacy + "DIMENSIONS 3 2\n", "the file ends where DIMENSIONS"},
      {legacy + "DIMENSIONS 3 2 a\n", "not an integer"},
      {legacy + "DIMENSIONS 100000 100000 100000\n", "points along x"},
      {legacy + "DIMENSIONS 60000 60000 60000\n", "refusing to allocate"},
      {legacy + "DIMENSIONS -3 2 1\n", "points along x"},
      {legacy + "DIMENSIONS 1 2 2\n", "points along x"},
      {legacy + good_dims, "no cell array"},
      {legacy + "DIMENSIONS 3 2 1\nSPACING 0 1 1\n" + cells + "1 1\n", "not positive"},
      {legacy + good_dims + "CELL_DATA 3\n", "CELL_DATA declares 3 cells"},
      {legacy + good_dims + cells + "1\n", "the file ends after 1 of the 2 values"},
      {legacy + good_dims + cells + "1 x2\n", "'x2', not a number"},
      {legacy + good_dims + cells + "1 1", "truncated"},
      {legacy + good_dims + cells + "1 0.5\n", "sum to 0.5"},
      {legacy + good_dims + cells + "1 nan\n", "finite"},
      {legacy + good_dims + cells + "-0.5 1\n", "fractions >= 0"},
      {legacy + good_dims + "CELL_DATA 2\nSCALARS a double\n1 1\n", "LOOKUP_TABLE"},
      {legacy + good_dims + "CELL_DATA 2\nSCALARS a quad\nLOOKUP_TABLE default\n1 1\n",
       "unknown data type"},
      {legacy + good_dims + "CELL_DATA 2\nFIELD f 1\na 1 3 double\n1 1 1\n", "3 tuples"},
      {legacy + good_dims + "CELL_DATA 2\nFIELD f 1\na 999999999 2 double\n1 1\n", "components"},
      {legacy + good_dims + "CELL_DATA 2\nFIELD f 1\na 2 2 double\n1 1\n", "holds at most"},
      {legacy + good_dims + "CELL_DATA 2\nFIELD f 2\na 1 2 double\n1 1\n", "the file ends"},
      {legacy + good_dims + "CELL_DATA 2\nBOGUS a\n", "unknown attribute keyword"},
      {"# vtk DataFile Version 3.0\nt\nBINARY\nDATASET STRUCTURED_POINTS\n" + good_dims + cells +
           std::string(12, '\0'),
       "holds at most 1 (truncated?)"},
      {"# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\n", "POLYDATA"},
      {"# vtk DataFile Version 3.0\nt\nASCII\nDATASET RECTILINEAR_GRID\nDIMENSIONS 3 2 1\n"
       "X_COORDINATES 3 float\n0 1 2\nZ_COORDINATES 1 float\n0\n",
       "no Y_COORDINATES"},
      {"# vtk DataFile Version 3.0\nt\nASCII\nDATASET RECTILINEAR_GRID\nDIMENSIONS 3 2 1\n"
       "X_COORDINATES 4 float\n0 1 2 3\n",
       "lists 4 values"},
      {"# vtk DataFile Version 3.0\nt\nASCII\nDATASET RECTILINEAR_GRID\nDIMENSIONS 3 2 1\n"
       "X_COORDINATES 3 float\n0 2 1\nY_COORDINATES 2 float\n0 1\nZ_COORDINATES 1 float\n0\n",
       "strictly increasing"},
      {"<VTKFile type=\"PolyData\"></VTKFile>", "PolyData"},
      {"<VTKFile type=\"ImageData\"><ImageData WholeExtent=\"0 2 0 1\"/></VTKFile>",
       "not 6 numbers"},
      {"<VTKFile type=\"ImageData\"><ImageData WholeExtent=\"0 " + absurd_cells + " 0 1 0 0\">" +
           "<Piece/></ImageData></VTKFile>",
       "points along x"},
      {"<VTKFile type=\"ImageData\"><ImageData WholeExtent=\"0 2 0 1 0 0\">",
       "the file ends inside"},
      {"<VTKFile type=\"ImageData\"><ImageData WholeExtent=\"0 2 0 1 0 0\"></ImageData></VTKFile>",
       "0 pieces"},
      {"<VTKFile type=\"ImageData\" compressor=\"vtkLZ4DataCompressor\"></VTKFile>",
       "vtkLZ4DataCompressor"},
      {"<VTKFile type=\"ImageData\" byte_order=\"Middle\"></VTKFile>", "byte_order"},
      {"<VTKFile type=\"ImageData\"><ImageData WholeExtent=\"0 2 0 1 0 0\" Direction=\"0 1 0 1 0 0 "
       "0 0 1\">"
       "<Piece/></ImageData></VTKFile>",
       "Direction"},
      {image + "<DataArray type=\"Float64\" Name=\"a\" format=\"ascii\">1         </DataArray>" +
           image_end,
       "1 values where 2"},
      {image + "<DataArray type=\"Float64\" Name=\"a\" format=\"ascii\">1 1 1</DataArray>" +
           image_end,
       "more than the 2"},
      {image + "<DataArray type=\"Float64\" Name=\"a\" format=\"ascii\">1 1e</DataArray>" +
           image_end,
       "not a number"},
      {image +
           "<DataArray type=\"Float64\" Name=\"a\" "
           "format=\"binary\">EAAAAAAA*AAAAPA/AAAAAAAA8D8=</DataArray>" +
           image_end,
       "not valid base64"},
      {image +
           "<DataArray type=\"Float64\" Name=\"a\" "
           "format=\"binary\">CAAAAAAAAAAAAPA/AAAAAAAA8D8=</DataArray>" +
           image_end,
       "declares 8 bytes"},
      {"<VTKFile type=\"ImageData\" header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\">"
       "<ImageData WholeExtent=\"0 2 0 1 0 0\"><Piece><CellData><DataArray type=\"Float64\" "
       "Name=\"a\" format=\"binary\">AgAAAAAAAAD4/////////xgAAAAAAAAACgAAAAAAAAAKAAAAAAAAAA==" +
           std::string(40, 'A') + "</DataArray>" + image_end,
       "compression header"},
      {image + "<DataArray type=\"Float64\" Name=\"a\" format=\"appended\" offset=\"0\"/>" +
           image_end,
       "no AppendedData"},
      {image + "<DataArray type=\"Float64\" Name=\"a\" format=\"appended\" offset=\"99\"/>" +
           "</CellData></Piece></ImageData><AppendedData encoding=\"raw\">_" +
           std::string(20, '\0'),
       "offset 99"},
      {image + "<DataArray type=\"Float64\" Name=\"a\" format=\"appended\" offset=\"0\"/>" +
           "</CellData></Piece></ImageData><AppendedData encoding=\"raw\">_\x10" +
           std::string(10, '\0'),
       "holds at most 1 (truncated?)"},
      {image + "<DataArray type=\"Float64\" Name=\"a\" format=\"appended\" offset=\"0\"/>" +
           "</CellData></Piece></ImageData><AppendedData encoding=\"raw\">  " +
           std::string(20, '\0'),
       "'_' marker"},
      {image + "<DataArray type=\"Float64\" Name=\"a\" format=\"ascii\">1 1</DataArray>" +
           "</CellData></Piece>",
       "the file ends inside"},
      {image + "<DataArray type=\"Float64\" Name=\"a\" format=\"ascii\">1 1</Data>" + image_end,
       "closes"},
      {image +
           "<DataArray type=\"Float64\" Name=\"a\" NumberOfComponents=\"0\" format=\"ascii\">1 "
           "1</DataArray>" +
           image_end,
       "0 components"},
  };
  int n = 0;
  for (const auto& [content, what] : cases) {
    SCOPED_TRACE("case " + std::to_string(n));
    expect_input_error(write_text("bad" + std::to_string(n++) + ".vtk", content), what);
  }
  expect_input_error(path("missing.vtk"), "no such file");
  expect_input_error(dir_.string(), "not a regular file");
}

// Prefixes of real files (every one near the ends, a sample in between) either fail with an
// InputError naming the file, or (when only trailing markup or blanks are cut) read back exactly
// the original. The one exception is inherent in legacy files, which have no end marker: cut just
// before the METADATA of its last array (or before the newline ending binary data), a file is a
// valid file without component names.
TEST_F(FractionIo, TruncatedFilesFailCleanly) {
  Problem with_fields = sample(3, true, 3, {3, 2, 2});
  Problem without_fields = with_fields;
  without_fields.fields.clear();
  for (const Problem* p : {&with_fields, &without_fields})
    for (const auto format : all_formats)
      for (const auto layout : all_layouts) {
        const std::string name = std::string(format_name(format)) + "_" +
                                 std::string(layout_name(layout)) + "_" +
                                 std::to_string(p->fields.size());
        const std::string whole = path(name + extension(format));
        write_fractions(*p, whole, {format, layout});
        const std::string bytes = slurp(whole);
        const std::size_t metadata = p->fields.empty() && extension(format) == ".vtk" &&
                                             layout == WriteOptions::Layout::multi_component
                                         ? bytes.rfind("METADATA\n")
                                         : std::string::npos;
        const std::string cut = path("cut_" + name + extension(format));
        const std::size_t stride = std::max<std::size_t>(1, bytes.size() / 150);
        int failures = 0, cuts = 0;
        for (std::size_t size = 0; size < bytes.size(); ++size) {
          if (size > 256 && size + 256 < bytes.size() && size % stride != 0) continue;
          ++cuts;
          write_text(fs::path(cut).filename().string(), bytes.substr(0, size));
          try {
            Problem q = read_fractions(cut);
            if (metadata != std::string::npos && size <= metadata && size + 1 >= metadata) {
              EXPECT_EQ(q.materials,
                        (std::vector<std::string>{"material_0", "material_1", "material_2"}));
              q.materials = p->materials;
            }
            expect_same(
                *p, q,
                name + " cut at " + std::to_string(size) + " of " + std::to_string(bytes.size()));
            if (::testing::Test::HasFailure()) return;
          } catch (const InputError& e) {
            ++failures;
            ASSERT_NE(std::string(e.what()).find(cut), std::string::npos) << e.what();
          }
        }
        EXPECT_GT(failures, cuts * 9 / 10) << name;
      }
}

TEST_F(FractionIo, CorruptedBytesNeverCrash) {
  // Flipping bytes of binary files must give an InputError or some problem, never a crash or a
  // huge allocation; the result is not checked beyond that.
  const Problem p = sample(3, true, 3, {3, 2, 2});
  for (const auto format :
       {FractionFormat::vtk_binary, FractionFormat::vti_base64, FractionFormat::vti_raw}) {
    const std::string whole = path(std::string(format_name(format)) + extension(format));
    write_fractions(p, whole, {format});
    const std::string bytes = slurp(whole);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
      std::string broken = bytes;
      broken[i] = char(broken[i] ^ 0x5A);
      const std::string file = write_text(file_name("flip", format), broken);
      try {
        read_fractions(file);
      } catch (const InputError&) {
      }
    }
  }
}

}  // namespace
