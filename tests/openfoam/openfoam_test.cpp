// The OpenFOAM reader on the cases of tests/openfoam/cases (make_test_cases.sh runs OpenFOAM
// v1912 to make them): every copy of one case gives one problem; lattices, 2D, phases, times,
// fields; meshes vamir refuses.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "case_copy.h"
#include "vamir/error.h"
#include "vamir/openfoam/case_reader.h"
#include "vamir/openfoam/foam_file.h"
#include "vamir/openfoam/foam_lists.h"
#include "vamir/openfoam/phases.h"
#include "vamir/openfoam/poly_mesh.h"

using namespace vamir;
using namespace vamir::openfoam;
using namespace openfoam_tests;

namespace {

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

TEST(OpenFoamCase, ProcessorCellsLandWhereCellProcAddressingSays) {
  // The decomposed copy is mapped by geometry alone; decomposePar's cellProcAddressing (each
  // processor cell's cell in the undecomposed mesh) must agree with that mapping.
  const Lattice whole = lattice_of({read_poly_mesh(case_path("damBreak2d/constant/polyMesh"))});
  std::vector<PolyMesh> parts;
  for (const char* p : {"processor0", "processor1"})
    parts.push_back(read_poly_mesh(case_path("damBreak2d_decomposed/") + p + "/constant/polyMesh"));
  const Lattice decomposed = lattice_of(parts);
  EXPECT_EQ(decomposed.nodes, whole.nodes);
  for (std::size_t m = 0; m < parts.size(); ++m) {
    const FoamFile file = read_foam_file(parts[m].directory + "/cellProcAddressing");
    Scanner s(file);
    const std::vector<std::int64_t> global = read_labels(s, {400, 400}, "cellProcAddressing");
    ASSERT_EQ(global.size(), decomposed.cells[m].size());
    for (std::size_t c = 0; c < global.size(); ++c)
      EXPECT_EQ(decomposed.cells[m][c], whole.cells[0][std::size_t(global[c])]) << m << " " << c;
  }
}
