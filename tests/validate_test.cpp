// Validation of solver output: fractions a little outside [0, 1] or sums a little off 1 are
// accepted within the solver tolerance, clipped, rescaled and reported; beyond it they are refused.
#include "vamir/validate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "vamir/error.h"
#include "vamir/problem.h"

using namespace vamir;

namespace {

constexpr double tolerance = ValidationOptions{}.solver_tolerance;

/// Three cells along x, two materials: cell 0 pure a, cell 1 as given, cell 2 pure b.
Problem problem_with(double a, double b) {
  Problem p;
  p.grid = make_uniform_grid(2, {3, 1, 1}, {0, 0, 0}, {0.5, 1, 1});
  p.materials = {"a", "b"};
  const double v[3][2] = {{1, 0}, {a, b}, {0, 1}};
  p.fractions = Fractions::from_dense(3, 2, [&](CellIndex c, int m) { return v[c][m]; });
  return p;
}

std::string rejection(Problem p, const ValidationOptions& options = {}) {
  try {
    validate(p, "run.vti", options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

double cell_sum(const Problem& p, CellIndex c) {
  double sum = 0;
  for (const auto& e : p.fractions.cell(c)) sum += e.fraction;
  return sum;
}

}  // namespace

TEST(SolverTolerance, OvershootAtTheToleranceIsClippedAndReported) {
  // interFoam's pattern: alpha above 1 and 1 - alpha below 0 by the same amount.
  Problem p = problem_with(1 + tolerance, -tolerance);
  const ValidationReport r = validate(p, "run.vti");
  EXPECT_EQ(p.fractions.of(1, 0), 1.0);
  EXPECT_EQ(p.fractions.of(1, 1), 0.0);
  EXPECT_EQ(r.clipped_cells, 1);
  EXPECT_EQ(r.changed_cells, 1);
  EXPECT_EQ(r.renormalized_cells, 0);  // the clipped fractions sum to 1 already
  EXPECT_DOUBLE_EQ(r.max_outside, tolerance);
  EXPECT_DOUBLE_EQ(r.max_change, tolerance);
}

TEST(SolverTolerance, SumOffAtTheToleranceIsRescaled) {
  Problem p = problem_with(0.25, 0.75 + tolerance);
  const ValidationReport r = validate(p, "run.vti");
  EXPECT_NEAR(cell_sum(p, 1), 1.0, 4 * std::numeric_limits<double>::epsilon());
  EXPECT_DOUBLE_EQ(p.fractions.of(1, 0) / p.fractions.of(1, 1), 0.25 / (0.75 + tolerance));
  EXPECT_EQ(r.clipped_cells, 0);
  EXPECT_EQ(r.renormalized_cells, 1);
  EXPECT_EQ(r.changed_cells, 1);
  EXPECT_NEAR(r.max_sum_deviation, tolerance, 1e-15);
  EXPECT_GT(r.max_change, 0.75 * tolerance);
  EXPECT_LT(r.max_change, tolerance);
}

TEST(SolverTolerance, ClippedAndRescaledTogether) {
  // Four-phase output: one phase slightly negative, the others' sum off by rounding.
  Problem p;
  p.grid = make_uniform_grid(2, {1, 1, 1}, {0, 0, 0}, {1, 1, 1});
  p.materials = {"water", "oil", "mercury", "air"};
  const double v[4] = {0.5 + 4e-7, 0.3, -4e-6, 0.2 + 5e-7};
  p.fractions = Fractions::from_dense(1, 4, [&](CellIndex, int m) { return v[m]; });
  const ValidationReport r = validate(p, "four.vti");
  EXPECT_EQ(p.fractions.of(0, 2), 0.0);
  EXPECT_NEAR(cell_sum(p, 0), 1.0, 4 * std::numeric_limits<double>::epsilon());
  EXPECT_EQ(r.clipped_cells, 1);
  EXPECT_EQ(r.renormalized_cells, 1);
  EXPECT_DOUBLE_EQ(r.max_outside, 4e-6);
  EXPECT_DOUBLE_EQ(r.max_change, 4e-6);
}

TEST(SolverTolerance, FractionsWithinTheRulesAreLeftAlone) {
  Problem p = problem_with(0.25, 0.75);
  const ValidationReport r = validate(p, "run.vti");
  EXPECT_EQ(p.fractions.of(1, 0), 0.25);
  EXPECT_EQ(r.changed_cells, 0);
  EXPECT_EQ(r.max_change, 0.0);
}

TEST(SolverTolerance, BeyondTheToleranceIsRefusedNamingFileCellAndRule) {
  const double beyond = 1.5 * tolerance;
  const std::string negative = rejection(problem_with(1 + beyond, -beyond));
  EXPECT_NE(negative.find("run.vti: cell 1 (i=1, j=0)"), std::string::npos) << negative;
  EXPECT_NE(negative.find("fractions >= 0 and <= 1 within the solver tolerance 0.0005"),
            std::string::npos)
      << negative;
  EXPECT_EQ(negative.find('\n'), std::string::npos);
  EXPECT_NE(rejection(problem_with(1 + beyond, 0)).find("<= 1 within"), std::string::npos);
  const std::string sum = rejection(problem_with(0.25, 0.75 + beyond));
  EXPECT_NE(sum.find("cell 1 (i=1, j=0)"), std::string::npos) << sum;
  EXPECT_NE(sum.find("summing to 1 within the solver tolerance 0.0005 (they sum to 1.0007"),
            std::string::npos)
      << sum;
}

TEST(SolverTolerance, ATighterToleranceRefusesWhatTheDefaultAccepts) {
  EXPECT_EQ(rejection(problem_with(1 + 1e-5, -1e-5)), "");
  EXPECT_NE(rejection(problem_with(1 + 1e-5, -1e-5), {.solver_tolerance = 1e-6}), "");
  Problem p = problem_with(0.5, 0.5);
  EXPECT_THROW(validate(p, "x", {.solver_tolerance = 0.5}), UsageError);
  EXPECT_THROW(validate(p, "x", {.solver_tolerance = -1}), UsageError);
}

TEST(SolverTolerance, TheProblemCarriesItsRepairs) {
  Problem p = problem_with(1 + 1e-4, -1e-4);
  validate(p, "run.vti");
  EXPECT_EQ(p.validation.clipped_cells, 1);
  EXPECT_DOUBLE_EQ(p.validation.max_outside, 1e-4);
  // A second validation finds nothing more to repair and leaves the record as it was.
  const ValidationReport again = validate(p, "run.vti");
  EXPECT_EQ(again.changed_cells, 0);
  EXPECT_EQ(p.validation.clipped_cells, 1);
  EXPECT_EQ(p.validation.changed_cells, 1);
}
