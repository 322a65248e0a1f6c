// The OpenFOAM reader on the cases of tests/openfoam/cases (make_test_cases.sh runs OpenFOAM
// v1912 to make them), on damaged copies of them made here, and on hand-made fields.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "vamir/error.h"
#include "vamir/openfoam/case_reader.h"
#include "vamir/openfoam/cleanup.h"
#include "vamir/openfoam/foam_file.h"
#include "vamir/openfoam/foam_lists.h"
#include "vamir/openfoam/phases.h"

namespace fs = std::filesystem;
using namespace vamir;
using namespace vamir::openfoam;

namespace {

const std::string cases = VAMIR_OPENFOAM_CASES;

std::string case_path(const std::string& name) { return cases + "/" + name; }

/// The message of the InputError `read` throws (fails the test when it throws nothing).
std::string input_error(const std::function<void()>& read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

/// A copy of a case in a fresh temporary directory, removed at the end of the test.
class CaseCopy {
 public:
  explicit CaseCopy(const std::string& name) {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::temp_directory_path() / ("vamir_openfoam_" + std::string(test->name()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    fs::copy(case_path(name), root_ / name, fs::copy_options::recursive);
    dir_ = (root_ / name).string();
  }
  ~CaseCopy() { fs::remove_all(root_); }
  const std::string& dir() const { return dir_; }
  std::string file(const std::string& relative) const { return dir_ + "/" + relative; }

  /// Keeps the first `fraction` of the file's bytes.
  void truncate(const std::string& relative, double fraction) const {
    const std::string path = file(relative);
    fs::resize_file(path, std::uintmax_t(double(fs::file_size(path)) * fraction));
  }
  /// Replaces the first occurrence of `from` in the file with `to`.
  void replace(const std::string& relative, const std::string& from, const std::string& to) const {
    std::string text = read(relative);
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from << " not in " << relative;
    text.replace(at, from.size(), to);
    write(relative, text);
  }
  std::string read(const std::string& relative) const {
    std::ifstream in(file(relative), std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
  }
  void write(const std::string& relative, const std::string& text) const {
    std::ofstream(file(relative), std::ios::binary) << text;
  }

 private:
  fs::path root_;
  std::string dir_;
};

void expect_same_problem(const Problem& a, const Problem& b) {
  ASSERT_EQ(a.grid.dimension, b.grid.dimension);
  for (int axis = 0; axis < 3; ++axis) {
    ASSERT_EQ(a.grid.nodes[axis].size(), b.grid.nodes[axis].size());
    for (std::size_t i = 0; i < a.grid.nodes[axis].size(); ++i)
      EXPECT_NEAR(a.grid.nodes[axis][i], b.grid.nodes[axis][i], 1e-12);
  }
  ASSERT_EQ(a.materials, b.materials);
  for (CellIndex c = 0; c < a.grid.cell_count(); ++c)
    for (MaterialId m = 0; m < a.material_count(); ++m)
      ASSERT_NEAR(a.fractions.of(c, m), b.fractions.of(c, m), 1e-12) << "cell " << c;
  ASSERT_EQ(a.fields.size(), b.fields.size());
  for (std::size_t f = 0; f < a.fields.size(); ++f) {
    EXPECT_EQ(a.fields[f].name, b.fields[f].name);
    for (std::size_t c = 0; c < a.fields[f].values.size(); ++c)
      ASSERT_NEAR(a.fields[f].values[c], b.fields[f].values[c], 1e-12);
  }
}

/// blockMesh's node coordinates of a block of `cells` cells over [start, start + length] whose
/// last cell is `ratio` times its first (simpleGrading): widths grow geometrically.
std::vector<double> graded_nodes(double start, double length, int cells, double ratio) {
  std::vector<double> x;
  const double r = cells > 1 ? std::pow(ratio, 1.0 / (cells - 1)) : 1.0;
  for (int k = 0; k <= cells; ++k)
    x.push_back(r == 1.0 ? start + length * k / cells
                         : start + length * (1 - std::pow(r, k)) / (1 - std::pow(r, cells)));
  return x;
}

void expect_nodes(const std::vector<double>& actual, const std::vector<double>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  // Ascii points carry 6 significant digits.
  for (std::size_t i = 0; i < actual.size(); ++i) EXPECT_NEAR(actual[i], expected[i], 1e-6) << i;
}

}  // namespace

TEST(OpenFoamCase, AsciiBinaryGzipAndDecomposedCopiesAreOneProblem) {
  CaseReadOptions options;
  options.fields = {"p_rgh", "U"};
  const CaseRead ascii = read_case(case_path("damBreak2d"), options);
  EXPECT_EQ(ascii.time, "0.05");
  EXPECT_EQ(ascii.layout, CaseLayout::reconstructed);
  for (const char* copy : {"damBreak2d_binary", "damBreak2d_gzip", "damBreak2d_decomposed"}) {
    SCOPED_TRACE(copy);
    const CaseRead other = read_case(case_path(copy), options);
    EXPECT_EQ(other.time, "0.05");
    expect_same_problem(ascii.problem, other.problem);
    EXPECT_EQ(other.cleanup.changed_cells, ascii.cleanup.changed_cells);
  }
  const CaseRead decomposed = read_case(case_path("damBreak2d_decomposed"));
  EXPECT_EQ(decomposed.layout, CaseLayout::decomposed);
  EXPECT_EQ(decomposed.processors, 2);
}

TEST(OpenFoamCase, EarlierTimesAgreeAcrossCopiesToo) {
  for (const char* time : {"0", "0.025"}) {
    CaseReadOptions options;
    options.time = time;
    const CaseRead ascii = read_case(case_path("damBreak2d"), options);
    for (const char* copy : {"damBreak2d_binary", "damBreak2d_gzip"})
      expect_same_problem(ascii.problem, read_case(case_path(copy), options).problem);
    options.layout = CaseLayout::decomposed;
    expect_same_problem(ascii.problem,
                        read_case(case_path("damBreak2d_decomposed"), options).problem);
  }
}

TEST(OpenFoamCase, DamBreakIsTwoDimensionalWithTwoNamedPhases) {
  const Problem p = read_case(case_path("damBreak2d")).problem;
  EXPECT_EQ(p.grid.dimension, 2);
  EXPECT_EQ(p.grid.cells(), (CellCoord{20, 20, 1}));
  EXPECT_EQ(p.grid.nodes[2], (std::vector<double>{0, 1}));
  EXPECT_TRUE(p.grid.is_uniform());
  EXPECT_NEAR(p.grid.nodes[0].back(), 0.584, 1e-12);
  EXPECT_EQ(p.materials, (std::vector<std::string>{"water", "air"}));
  // The column holds 0.1461 x 0.292 of water from the start (setFields), the solver keeps it.
  const ProblemSummary s = summarize(p);
  EXPECT_NEAR(s.material_volumes[0], 5 * 10 * (0.584 / 20) * (0.584 / 20), 1e-4);
  EXPECT_GT(s.mixed_cells, 0);
}

TEST(OpenFoamCase, TimesAreListedInNumericOrderAndChosenByNameOrValue) {
  const std::vector<std::string> times{"0", "0.025", "0.05"};
  EXPECT_EQ(case_times(case_path("damBreak2d")), times);
  EXPECT_EQ(case_times(case_path("damBreak2d_decomposed")), times);
  EXPECT_EQ(case_times(case_path("damBreak2d_decomposed"), CaseLayout::reconstructed),
            std::vector<std::string>{});
  CaseReadOptions options;
  options.time = "0.0250";
  EXPECT_EQ(read_case(case_path("damBreak2d"), options).time, "0.025");
  options.time = "0.3";
  const std::string message = input_error([&] { read_case(case_path("damBreak2d"), options); });
  EXPECT_NE(message.find("no time directory '0.3'; the times are 0, 0.025, 0.05"),
            std::string::npos)
      << message;
}

TEST(OpenFoamCase, CaseDirectoriesAreRecognised) {
  EXPECT_TRUE(is_case_directory(case_path("damBreak2d")));
  EXPECT_TRUE(is_case_directory(case_path("damBreak2d_gzip")));
  EXPECT_TRUE(is_case_directory(case_path("damBreak2d_decomposed")));
  EXPECT_FALSE(is_case_directory(cases));
  EXPECT_FALSE(is_case_directory(case_path("damBreak2d/constant")));
}

TEST(OpenFoamCase, GradedBlocksGiveBlockMeshNodes) {
  const CaseRead read = read_case(case_path("graded3d"));
  const Grid& g = read.problem.grid;
  EXPECT_EQ(g.dimension, 3);
  std::vector<double> x = graded_nodes(0, 1, 4, 3);
  const std::vector<double> x2 = graded_nodes(1, 0.6, 3, 1);
  x.insert(x.end(), x2.begin() + 1, x2.end());
  expect_nodes(g.nodes[0], x);
  expect_nodes(g.nodes[1], graded_nodes(0, 2, 5, 0.5));
  expect_nodes(g.nodes[2], graded_nodes(0, 1.5, 3, 2));
  // Phases named in constant/phaseProperties; the liquid box covers the cells whose centres lie
  // in (-1, 0.8) x (-1, 1.1) x (-1, 0.9) (setFields' boxToCell).
  EXPECT_EQ(read.problem.materials, (std::vector<std::string>{"liquid", "gas"}));
  for (CellIndex c = 0; c < g.cell_count(); ++c) {
    const Box b = g.cell_box(g.coord(c));
    const Vec3 centre = 0.5 * (b.lo + b.hi);
    const bool inside = centre.x < 0.8 && centre.y < 1.1 && centre.z < 0.9;
    EXPECT_EQ(read.problem.fractions.of(c, 0), inside ? 1.0 : 0.0) << c;
  }
}

TEST(OpenFoamCase, BoxIsThreeDimensional) {
  const Problem p = read_case(case_path("box3d")).problem;
  EXPECT_EQ(p.grid.dimension, 3);
  EXPECT_EQ(p.grid.cells(), (CellCoord{6, 6, 6}));
  EXPECT_NEAR(p.grid.nodes[2].back(), 0.1, 1e-12);
  EXPECT_EQ(p.materials, (std::vector<std::string>{"water", "air"}));
}

TEST(OpenFoamCase, SplitCellIsRefusedNamingTheCell) {
  const std::string message = input_error([] { read_case(case_path("split_cell")); });
  // refineMesh split cell 0 into 8; its neighbour cell 1 now has 9 faces.
  EXPECT_NE(message.find("split_cell/constant/polyMesh: cell 1 has 9 faces"), std::string::npos)
      << message;
  EXPECT_NE(message.find("rectilinear lattice"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);
}

TEST(OpenFoamCase, HoleIsRefusedNamingTheEmptyLatticeCell) {
  const std::string message = input_error([] { read_case(case_path("hole2d")); });
  EXPECT_NE(message.find("hole2d/constant/polyMesh: no cell fills lattice cell (1, 1, 0)"),
            std::string::npos)
      << message;
}

TEST(OpenFoamCase, EmptyPatchesOffTheXYPlaneAreRefused) {
  CaseCopy copy("box3d");
  copy.replace("constant/polyMesh/boundary", "wall;", "empty;");
  const std::string message = input_error([&] { read_case(copy.dir()); });
  EXPECT_EQ(message.rfind(copy.file("constant/polyMesh") + ": patch leftWall is empty", 0), 0u)
      << message;
  EXPECT_NE(message.find("vamir's 2D problems lie in the x-y plane"), std::string::npos);
}

TEST(OpenFoamCase, MultiphaseCaseHasEveryPhase) {
  const CaseRead read = read_case(case_path("multiphase2d"));
  const Problem& p = read.problem;
  EXPECT_EQ(p.materials, (std::vector<std::string>{"water", "oil", "mercury", "air"}));
  EXPECT_EQ(p.grid.dimension, 2);
  EXPECT_EQ(p.grid.cells(), (CellCoord{12, 12, 1}));
  EXPECT_EQ(read.cleanup.cells, 144);
  const ProblemSummary s = summarize(p);
  for (int m = 0; m < 4; ++m) EXPECT_GT(s.material_volumes[std::size_t(m)], 0) << p.materials[m];
  for (CellIndex c = 0; c < p.grid.cell_count(); ++c) {
    double sum = 0;
    for (const auto& e : p.fractions.cell(c)) sum += e.fraction;
    EXPECT_NEAR(sum, 1, 1e-15);
  }
}

TEST(OpenFoamCase, InterFoamsSecondPhaseIsDerived) {
  const std::string time = case_path("damBreak2d/0.05");
  const PhaseFractions f = read_phase_fractions(time, {"water", "air"}, 400);
  EXPECT_EQ(f.names, (std::vector<std::string>{"alpha.water", "alpha.air"}));
  EXPECT_EQ(f.sources[0], time + "/alpha.water");
  EXPECT_EQ(f.sources[1], time + "/alpha.air (not written; 1 - alpha.water)");
  for (std::size_t c = 0; c < 400; ++c) EXPECT_EQ(f.values[1][c], 1 - f.values[0][c]);
}

TEST(OpenFoamCase, ExtraFieldsAndVectorComponents) {
  CaseReadOptions options;
  options.fields = {"U_y", "p_rgh"};
  const Problem p = read_case(case_path("damBreak2d"), options).problem;
  ASSERT_EQ(p.fields.size(), 2u);
  EXPECT_EQ(p.fields[0].name, "U_y");
  options.fields = {"U"};
  const Problem all = read_case(case_path("damBreak2d"), options).problem;
  ASSERT_EQ(all.fields.size(), 3u);
  EXPECT_EQ(all.fields[2].name, "U_z");
  EXPECT_EQ(all.fields[1].values, p.fields[0].values);
  // The water column falls.
  double fall = 0;
  for (const double v : p.fields[0].values) fall = std::min(fall, v);
  EXPECT_LT(fall, 0);
  options.fields = {"T"};
  const std::string message = input_error([&] { read_case(case_path("damBreak2d"), options); });
  EXPECT_NE(message.find("0.05: no field 'T'"), std::string::npos) << message;
  options.fields = {"U", "U_x"};
  EXPECT_THROW(read_case(case_path("damBreak2d"), options), UsageError);
}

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
  EXPECT_EQ(input_error([&] { PhaseFractions g = f; clean_fractions(g); }),
            "dir/alpha.a: cell 1 has alpha.a 1.002; the rule is 0 <= alpha.a <= 1 within the "
            "solver tolerance 0.001");
  CleanupOptions loose;
  loose.solver_tolerance = 0.01;
  EXPECT_NO_THROW({ PhaseFractions g = f; clean_fractions(g, loose); });
  f.values = {{0.5, 0.5}, {0.5, 0.502}};
  EXPECT_EQ(input_error([&] { PhaseFractions g = f; clean_fractions(g); }),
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
      {"damBreak2d", "constant/polyMesh/points", [](const CaseCopy& c) { c.truncate("constant/polyMesh/points", 0.5); },
       "the file ends"},
      {"damBreak2d", "constant/polyMesh/faces", [](const CaseCopy& c) { c.truncate("constant/polyMesh/faces", 0.02); },
       "the file ends"},
      {"damBreak2d", "constant/polyMesh/owner",
       [](const CaseCopy& c) { c.replace("constant/polyMesh/owner", "FoamFile", "FoamFil"); },
       "no FoamFile header"},
      {"damBreak2d", "constant/polyMesh/faces",
       [](const CaseCopy& c) { c.replace("constant/polyMesh/faces", "4(1 22 ", "4(1 99999 "); },
       "face 0 refers to point 99999"},
      {"damBreak2d", "constant/polyMesh/neighbour",
       [](const CaseCopy& c) { fs::remove(c.file("constant/polyMesh/neighbour")); }, "no such file"},
      {"damBreak2d", "0.05/alpha.water",
       [](const CaseCopy& c) { c.replace("0.05/alpha.water", "\n400\n", "\n4000000000\n"); },
       "the size of the internalField list is 4000000000, more than the 400"},
      {"damBreak2d", "0.05/alpha.water",
       [](const CaseCopy& c) { c.replace("0.05/alpha.water", "format      ascii", "format      ebcdic"); },
       "format is 'ebcdic'"},
      {"damBreak2d_binary", "constant/polyMesh/points",
       [](const CaseCopy& c) { c.truncate("constant/polyMesh/points", 0.5); }, "the file is truncated"},
      {"damBreak2d_binary", "constant/polyMesh/faces",
       [](const CaseCopy& c) { c.truncate("constant/polyMesh/faces", 0.7); }, "the file is truncated"},
      {"damBreak2d_binary", "constant/polyMesh/owner",
       [](const CaseCopy& c) { c.replace("constant/polyMesh/owner", "\n1640\n(", "\n2000000000\n("); },
       "more than the"},
      {"damBreak2d_binary", "0.05/alpha.water",
       [](const CaseCopy& c) { c.replace("0.05/alpha.water", "label=32", "label=16"); },
       "widths other than 32 or 64 bits"},
      {"damBreak2d_gzip", "constant/polyMesh/points.gz",
       [](const CaseCopy& c) { c.truncate("constant/polyMesh/points.gz", 0.5); }, "gzip data is truncated"},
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
  const fs::path dir = fs::temp_directory_path() / "vamir_openfoam_arch";
  fs::create_directories(dir);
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
  EXPECT_EQ(read_labels(ls, {10, 10}, "labels"), (std::vector<std::int64_t>{7, std::int64_t(1) << 40}));
  const FoamFile scalar_file = read_foam_file((dir / "scalars").string());
  Scanner ss(scalar_file);
  EXPECT_EQ(read_scalars(ss, {10, 10}, "scalars"), (std::vector<double>{0.5, -2.0, double(1e-3f)}));
  fs::remove_all(dir);
}

TEST(OpenFoamFiles, AsciiListFormsAndComments) {
  const fs::path dir = fs::temp_directory_path() / "vamir_openfoam_ascii";
  fs::create_directories(dir);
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
