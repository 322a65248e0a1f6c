// The OpenFOAM reader's files and fractions: damaged copies of the cases made here, lists of every
// form and width, and the solver-tolerance cleanup on hand-made fields.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "case_copy.h"
#include "vamir/error.h"
#include "vamir/openfoam/case_reader.h"
#include "vamir/openfoam/cleanup.h"
#include "vamir/openfoam/foam_file.h"
#include "vamir/openfoam/foam_lists.h"
#include "vamir/openfoam/poly_mesh.h"

using namespace vamir;
using namespace vamir::openfoam;
using namespace openfoam_tests;

TEST(OpenFoamCleanup, ClipsRenormalisesAndCounts) {
  PhaseFractions f;
  f.names = {"alpha.a", "alpha.b"};
  f.sources = {"a", "b"};
  f.sum_source = "t";
  f.values = {{1.00005, 0.5, 0.3, 1.0, -0.0002}, {-0.00005, 0.5, 0.7 + 1e-8, 0.0, 1.0}};
  const CleanupReport r = clean_fractions(f);
  EXPECT_EQ(r.cells, 5);
  EXPECT_EQ(r.clipped_cells, 2);       // cells 0 and 4
  EXPECT_EQ(r.renormalized_cells, 1);  // cell 2 (cells 0 and 4 sum to 1 once clipped)
  EXPECT_EQ(r.changed_cells, 3);
  EXPECT_NEAR(r.max_outside, 0.0002, 1e-15);
  EXPECT_NEAR(r.max_change, 0.0002, 1e-15);
  EXPECT_NEAR(r.max_sum_deviation, 0.0002, 1e-15);
  EXPECT_EQ(f.values[0][0], 1.0);
  EXPECT_EQ(f.values[1][0], 0.0);
  EXPECT_EQ(f.values[0][4], 0.0);
  EXPECT_EQ(f.values[0][1], 0.5);
  EXPECT_NEAR(f.values[0][2] + f.values[1][2], 1.0, 1e-16);
}

TEST(OpenFoamCleanup, RefusesBeyondTheSolverTolerance) {
  PhaseFractions f;
  f.names = {"alpha.a", "alpha.b"};
  f.sources = {"dir/alpha.a", "dir/alpha.b"};
  f.sum_source = "dir";
  f.values = {{0.5, 1.002}, {0.5, -0.002}};
  EXPECT_EQ(input_error([&] {
              PhaseFractions g = f;
              clean_fractions(g);
            }),
            "dir/alpha.a: cell 1 has alpha.a 1.002; the rule is 0 <= alpha.a <= 1 within the "
            "solver tolerance 0.001");
  CleanupOptions loose;
  loose.solver_tolerance = 0.01;
  EXPECT_NO_THROW({
    PhaseFractions g = f;
    clean_fractions(g, loose);
  });
  f.values = {{0.5, 0.5}, {0.5, 0.502}};
  EXPECT_EQ(input_error([&] {
              PhaseFractions g = f;
              clean_fractions(g);
            }),
            "dir: cell 1 has alpha.a 0.5, alpha.b 0.502, summing to 1.002; the rule is fractions "
            "summing to 1 within the solver tolerance 0.001");
}

TEST(OpenFoamCleanup, FieldBeyondTheToleranceIsRefusedNamingFileAndCell) {
  CaseCopy copy("damBreak2d");
  const std::string alpha = "0.05/alpha.water";
  copy.replace(alpha, "(\n1\n1\n", "(\n1\n-0.25\n");
  const std::string message = input_error([&] { read_case(copy.dir()); });
  EXPECT_EQ(message.rfind(copy.file(alpha) + ": cell 1 has alpha.water -0.25; the rule is", 0), 0u)
      << message;
}

TEST(OpenFoamFiles, DamagedFilesGiveOneLineErrorsNamingTheFile) {
  struct Damage {
    std::string case_name, file;
    std::function<void(const CaseCopy&)> apply;
    std::string expected;  ///< part of the message after the file's path
  };
  const std::vector<Damage> damages = {
      {"damBreak2d", "constant/polyMesh/points",
       [](const CaseCopy& c) { c.truncate("constant/polyMesh/points", 0.5); }, "the file ends"},
      {"damBreak2d", "constant/polyMesh/faces",
       [](const CaseCopy& c) { c.truncate("constant/polyMesh/faces", 0.02); }, "the file ends"},
      {"damBreak2d", "constant/polyMesh/owner",
       [](const CaseCopy& c) { c.replace("constant/polyMesh/owner", "FoamFile", "FoamFil"); },
       "no FoamFile header"},
      {"damBreak2d", "constant/polyMesh/faces",
       [](const CaseCopy& c) { c.replace("constant/polyMesh/faces", "4(1 22 ", "4(1 99999 "); },
       "face 0 refers to point 99999"},
      {"damBreak2d", "constant/polyMesh/neighbour",
       [](const CaseCopy& c) { fs::remove(c.file("constant/polyMesh/neighbour")); },
       "no such file"},
      {"damBreak2d", "0.05/alpha.water",
       [](const CaseCopy& c) { c.replace("0.05/alpha.water", "\n400\n", "\n4000000000\n"); },
       "the size of the internalField list is 4000000000, more than the 400"},
      {"damBreak2d", "0.05/alpha.water",
       [](const CaseCopy& c) {
         c.replace("0.05/alpha.water", "format      ascii", "format      ebcdic");
       },
       "format is 'ebcdic'"},
      {"damBreak2d_binary", "constant/polyMesh/points",
       [](const CaseCopy& c) { c.truncate("constant/polyMesh/points", 0.5); },
       "the file is truncated"},
      {"damBreak2d_binary", "constant/polyMesh/faces",
       [](const CaseCopy& c) { c.truncate("constant/polyMesh/faces", 0.7); },
       "the file is truncated"},
      {"damBreak2d_binary", "constant/polyMesh/owner",
       [](const CaseCopy& c) {
         c.replace("constant/polyMesh/owner", "\n1640\n(", "\n2000000000\n(");
       },
       "more than the"},
      {"damBreak2d_binary", "0.05/alpha.water",
       [](const CaseCopy& c) { c.replace("0.05/alpha.water", "label=32", "label=16"); },
       "widths other than 32 or 64 bits"},
      {"damBreak2d_gzip", "constant/polyMesh/points.gz",
       [](const CaseCopy& c) { c.truncate("constant/polyMesh/points.gz", 0.5); },
       "gzip data is truncated"},
  };
  for (const Damage& d : damages) {
    SCOPED_TRACE(d.case_name + "/" + d.file + ": " + d.expected);
    CaseCopy copy(d.case_name);
    d.apply(copy);
    const std::string message = input_error([&] { read_case(copy.dir()); });
    EXPECT_EQ(message.rfind(copy.file(d.file) + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(d.expected), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(OpenFoamFiles, BinaryListsHonourTheArchWidthsAndByteOrder) {
  // A labelList with 64-bit big-endian labels and a scalarField of 32-bit little-endian floats.
  const fs::path dir = test_directory();
  const auto header = [](const std::string& cls, const std::string& arch) {
    return "FoamFile\n{\n    format binary;\n    class " + cls + ";\n    arch \"" + arch +
           "\";\n}\n";
  };
  std::string labels = header("labelList", "MSB;label=64;scalar=64") + "2\n(";
  for (const std::uint64_t v : {std::uint64_t(7), std::uint64_t(1) << 40})
    for (int b = 7; b >= 0; --b) labels += char((v >> (8 * b)) & 0xff);
  labels += ")\n";
  std::ofstream(dir / "labels", std::ios::binary) << labels;
  std::string scalars = header("scalarField", "LSB;label=32;scalar=32") + "3\n(";
  for (const float v : {0.5f, -2.0f, 1e-3f}) scalars.append(reinterpret_cast<const char*>(&v), 4);
  scalars += ")\n";
  std::ofstream(dir / "scalars", std::ios::binary) << scalars;

  const FoamFile label_file = read_foam_file((dir / "labels").string());
  EXPECT_EQ(label_file.header.label_bytes, 8);
  EXPECT_TRUE(label_file.header.big_endian);
  Scanner ls(label_file);
  EXPECT_EQ(read_labels(ls, {10, 10}, "labels"),
            (std::vector<std::int64_t>{7, std::int64_t(1) << 40}));
  const FoamFile scalar_file = read_foam_file((dir / "scalars").string());
  Scanner ss(scalar_file);
  EXPECT_EQ(read_scalars(ss, {10, 10}, "scalars"), (std::vector<double>{0.5, -2.0, double(1e-3f)}));
  fs::remove_all(dir);
}

TEST(OpenFoamFiles, AsciiListFormsAndComments) {
  const fs::path dir = test_directory();
  std::ofstream(dir / "lists") << "/* banner */ FoamFile { format ascii; class labelList; }\n"
                                  "// comment\n3{5}\n( 1 /* inner */ 2 )\n2((0 0 1) (1e-3 2 3))\n";
  const FoamFile file = read_foam_file((dir / "lists").string());
  Scanner s(file);
  EXPECT_EQ(read_labels(s, {10, 10}, "a"), (std::vector<std::int64_t>{5, 5, 5}));
  EXPECT_EQ(read_labels(s, {10, 10}, "b"), (std::vector<std::int64_t>{1, 2}));
  const std::vector<Vec3> v = read_vectors(s, {10, 10}, "c");
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[1], (Vec3{1e-3, 2, 3}));
  EXPECT_TRUE(s.at_end());
  fs::remove_all(dir);
}

TEST(OpenFoamFiles, EveryTruncationThrowsOneLineNamingTheFile) {
  // Wherever a file is cut before its data ends (its last ')'; a .gz file anywhere), the reader
  // throws InputError about that file, or, in a field, the cut fell in the boundaryField, which
  // is not read.
  for (const char* name : {"damBreak2d", "damBreak2d_binary", "damBreak2d_gzip"}) {
    CaseCopy copy(name);
    const bool gzip = std::string(name) == "damBreak2d_gzip";
    const auto cut = [&](const std::string& relative, double kept) {
      const std::string text = copy.read(relative);
      const std::size_t end = gzip ? text.size() : text.rfind(')');
      copy.write(relative, text.substr(0, std::size_t(double(end) * kept)));
      return text;
    };
    for (const char* file : {"points", "faces", "owner", "neighbour", "boundary"}) {
      for (const double kept : {0.03, 0.3, 0.6, 0.97, 0.9999}) {
        const std::string relative = std::string("constant/polyMesh/") + file + (gzip ? ".gz" : "");
        SCOPED_TRACE(relative + " cut to " + std::to_string(kept));
        const std::string original = cut(relative, kept);
        const std::string message = input_error([&] { read_case(copy.dir()); });
        EXPECT_EQ(message.rfind(copy.file(relative) + ": ", 0), 0u) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
        copy.write(relative, original);
      }
    }
    const std::string alpha = std::string("0.05/alpha.water") + (gzip ? ".gz" : "");
    for (const double kept : {0.03, 0.3, 0.6, 0.97, 0.9999}) {
      const std::string original = cut(alpha, kept);
      try {
        read_case(copy.dir());
      } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(copy.file(alpha) + ": ", 0), 0u) << e.what();
      }
      copy.write(alpha, original);
    }
  }
}

namespace {

std::string faces_header(const std::string& format, const std::string& cls) {
  return "FoamFile\n{\n    format " + format + ";\n    class " + cls +
         ";\n    arch \"LSB;label=32;scalar=64\";\n    object faces;\n}\n";
}

void append_label(std::string& out, std::int64_t v) {
  const auto label = std::int32_t(v);
  out.append(reinterpret_cast<const char*>(&label), 4);
}

}  // namespace

TEST(OpenFoamFiles, FacesReadInEveryListForm) {
  // blockMesh writes an ascii faceList and foamFormatConvert a binary faceCompactList; the other
  // two forms, written here from the same faces, read the same.
  CaseCopy copy("damBreak2d");
  const std::string mesh_dir = copy.file("constant/polyMesh");
  const PolyMesh original = read_poly_mesh(mesh_dir);
  const CompactLists& faces = original.faces;

  std::string compact =
      faces_header("ascii", "faceCompactList") + std::to_string(faces.size() + 1) + "\n(";
  for (const std::int64_t o : faces.offsets) compact += " " + std::to_string(o);
  compact += " )\n" + std::to_string(faces.labels.size()) + "\n(";
  for (const std::int64_t l : faces.labels) compact += " " + std::to_string(l);
  compact += " )\n";
  copy.write("constant/polyMesh/faces", compact);
  const PolyMesh from_compact = read_poly_mesh(mesh_dir);
  EXPECT_EQ(from_compact.faces.offsets, faces.offsets);
  EXPECT_EQ(from_compact.faces.labels, faces.labels);

  std::string binary_list =
      faces_header("binary", "faceList") + std::to_string(faces.size()) + "\n(\n";
  for (std::int64_t f = 0; f < faces.size(); ++f) {
    binary_list += std::to_string(faces.offsets[f + 1] - faces.offsets[f]) + "(";
    for (std::int64_t i = faces.offsets[f]; i < faces.offsets[f + 1]; ++i)
      append_label(binary_list, faces.labels[i]);
    binary_list += ")\n";
  }
  binary_list += ")\n";
  copy.write("constant/polyMesh/faces", binary_list);
  const PolyMesh from_binary_list = read_poly_mesh(mesh_dir);
  EXPECT_EQ(from_binary_list.faces.offsets, faces.offsets);
  EXPECT_EQ(from_binary_list.faces.labels, faces.labels);

  copy.write("constant/polyMesh/faces", faces_header("ascii", "cellList") + "0()\n");
  EXPECT_NE(input_error([&] {
              read_poly_mesh(mesh_dir);
            }).find("vamir reads faceList and faceCompactList"),
            std::string::npos);
}
