// Grid, fractions, validation and atomic output.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "vamir/atomic_file.h"
#include "vamir/error.h"
#include "vamir/problem.h"
#include "vamir/validate.h"

using namespace vamir;

namespace {

Problem two_cell_problem(double a0, double b0, double a1, double b1) {
  Problem p;
  p.grid = make_uniform_grid(2, {2, 1, 1}, {0, 0, 0}, {0.5, 1, 1});
  p.materials = {"a", "b"};
  const double v[2][2] = {{a0, b0}, {a1, b1}};
  p.fractions = Fractions::from_dense(2, 2, [&](CellIndex c, int m) { return v[c][m]; });
  return p;
}

}  // namespace

TEST(Grid, UniformIndexingAndVolumes) {
  const Grid g = make_uniform_grid(3, {4, 3, 2}, {1, 2, 3}, {0.5, 1, 2});
  EXPECT_EQ(g.cell_count(), 24);
  EXPECT_EQ(g.index({3, 2, 1}), 23);
  EXPECT_EQ(g.coord(23), (CellCoord{3, 2, 1}));
  EXPECT_DOUBLE_EQ(g.cell_volume(CellIndex(5)), 1.0);
  EXPECT_DOUBLE_EQ(g.domain_volume(), 2 * 3 * 4);
  EXPECT_TRUE(g.is_uniform());
  EXPECT_EQ(g.locate(0, 1.0), 0);
  EXPECT_EQ(g.locate(0, 1.5), 1);
  EXPECT_EQ(g.locate(0, 3.0), 3);
  EXPECT_EQ(g.locate(0, -7.0), 0);
}

TEST(Grid, TwoDimensionalHasOneUnitLayer) {
  const Grid g = make_uniform_grid(2, {5, 4, 9}, {0, 0, 7}, {0.2, 0.25, 3});
  EXPECT_EQ(g.cells()[2], 1);
  EXPECT_DOUBLE_EQ(g.cell_volume(CellIndex(0)), 0.05);
}

TEST(Grid, RejectsNonIncreasingAndAbsurd) {
  EXPECT_THROW(make_grid(3, {{{0, 1, 1}, {0, 1}, {0, 1}}}, "f.vtk"), InputError);
  EXPECT_THROW(make_grid(3, {{{0, 1, std::nan("")}, {0, 1}, {0, 1}}}, "f.vtk"), InputError);
  EXPECT_THROW(make_uniform_grid(3, {100000, 100000, 100000}, {}, {1, 1, 1}), InputError);
  EXPECT_THROW(make_uniform_grid(3, {1 << 12, 1 << 12, 1 << 12}, {}, {1, 1, 1}), InputError);
  try {
    make_grid(3, {{{0, 1, 2}, {0, 1}, {0, 2, 1}}}, "bad.vtr");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.vtr"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("z coordinate 2"), std::string::npos);
  }
}

TEST(Fractions, SparseStorageAndClassification) {
  Problem p = two_cell_problem(1, 0, 0.25, 0.75);
  EXPECT_EQ(p.fractions.cell(0).size(), 1u);
  EXPECT_FALSE(is_mixed(p.fractions.cell(0)));
  EXPECT_TRUE(is_mixed(p.fractions.cell(1)));
  EXPECT_EQ(dominant_material(p.fractions.cell(1)), 1);
  EXPECT_DOUBLE_EQ(p.fractions.of(1, 0), 0.25);
  const ProblemSummary s = summarize(p);
  EXPECT_EQ(s.mixed_cells, 1);
  EXPECT_EQ(s.pure_cells, 1);
  EXPECT_EQ(s.max_materials_per_cell, 2);
  EXPECT_DOUBLE_EQ(s.material_volumes[0], 0.5 * 1.25);
}

TEST(Validate, AcceptsAndRenormalizesSmallDeviations) {
  Problem p = two_cell_problem(1, 0, 0.25 + 1e-6, 0.75 - 3e-6);
  const ValidationReport r = validate(p, "t.vti");
  EXPECT_EQ(r.renormalized_cells, 1);
  EXPECT_NEAR(p.fractions.of(1, 0) + p.fractions.of(1, 1), 1.0, 1e-15);
}

TEST(Validate, ClampsTinyNegatives) {
  Problem p = two_cell_problem(1 + 1e-9, -1e-9, 0.5, 0.5);
  validate(p, "t.vti");
  EXPECT_EQ(p.fractions.of(0, 1), 0.0);
}

TEST(Validate, RejectionsNameFileCellAndRule) {
  const auto message = [](Problem p) {
    try {
      validate(p, "case.vtk");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string nan = message(two_cell_problem(1, 0, std::nan(""), 0.5));
  EXPECT_NE(nan.find("case.vtk"), std::string::npos);
  EXPECT_NE(nan.find("cell 1 (i=1, j=0)"), std::string::npos);
  EXPECT_NE(nan.find("finite"), std::string::npos);
  EXPECT_NE(message(two_cell_problem(1, 0, -0.1, 1.1)).find(">= 0"), std::string::npos);
  const std::string sum = message(two_cell_problem(1, 0, 0.5, 0.4));
  EXPECT_NE(sum.find("summing to 1"), std::string::npos);
  EXPECT_NE(sum.find("a: 0.5"), std::string::npos);
  Problem wrong = two_cell_problem(1, 0, 0.5, 0.5);
  wrong.grid = make_uniform_grid(2, {3, 1, 1}, {}, {1, 1, 1});
  EXPECT_THROW(validate(wrong, "w"), InputError);
}

TEST(AtomicFile, FailedWriteLeavesNoFile) {
  const auto dir = std::filesystem::temp_directory_path() / "vamir_atomic_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "out.txt").string();
  std::filesystem::remove(path);
  EXPECT_THROW(write_atomically(path,
                                [](std::ostream& out) {
                                  out << "half";
                                  throw InputError("boom");
                                }),
               InputError);
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  write_atomically(path, [](std::ostream& out) { out << "whole"; });
  std::ifstream in(path);
  std::string s;
  in >> s;
  EXPECT_EQ(s, "whole");
  std::filesystem::remove_all(dir);
}
