#include "vamir/openfoam/cleanup.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "vamir/error.h"

namespace vamir::inline openfoam {
namespace {

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(9);
  s << v;
  return s.str();
}

/// "alpha.water 0.5, alpha.air 0.49" for the message of a cell whose sum breaks the rule.
std::string cell_text(const PhaseFractions& f, std::size_t cell) {
  std::string text;
  for (std::size_t p = 0; p < f.names.size() && p < 8; ++p)
    text += (p ? ", " : "") + f.names[p] + " " + number_text(f.values[p][cell]);
  return text;
}

void check_bounds(const PhaseFractions& f, std::size_t cell, double tol) {
  for (std::size_t p = 0; p < f.values.size(); ++p) {
    const double v = f.values[p][cell];
    if (!(v >= -tol && v <= 1 + tol))
      throw InputError(f.sources[p] + ": cell " + std::to_string(cell) + " has " + f.names[p] +
                       " " + number_text(v) + "; the rule is 0 <= " + f.names[p] +
                       " <= 1 within the solver tolerance " + number_text(tol));
  }
}

void check_sum(const PhaseFractions& f, std::size_t cell, double sum, double tol) {
  if (!(std::abs(sum - 1) <= tol))
    throw InputError(f.sum_source + ": cell " + std::to_string(cell) + " has " +
                     cell_text(f, cell) + ", summing to " + number_text(sum) +
                     "; the rule is fractions summing to 1 within the solver tolerance " +
                     number_text(tol));
}

}  // namespace

CleanupReport& CleanupReport::operator+=(const CleanupReport& other) {
  cells += other.cells;
  clipped_cells += other.clipped_cells;
  renormalized_cells += other.renormalized_cells;
  changed_cells += other.changed_cells;
  max_outside = std::max(max_outside, other.max_outside);
  max_sum_deviation = std::max(max_sum_deviation, other.max_sum_deviation);
  max_change = std::max(max_change, other.max_change);
  return *this;
}

CleanupReport clean_fractions(PhaseFractions& f, const CleanupOptions& options) {
  const double tol = options.solver_tolerance;
  if (!(tol >= 0 && tol < 0.5))
    throw UsageError("the solver tolerance is " + number_text(tol) + "; the rule is 0 <= it < 0.5");
  CleanupReport report;
  const std::size_t cells = f.values.empty() ? 0 : f.values.front().size();
  report.cells = CellIndex(cells);
  const std::size_t phases = f.values.size();
  std::vector<double> read(phases);
  for (std::size_t c = 0; c < cells; ++c) {
    check_bounds(f, c, tol);
    double sum = 0, clipped_sum = 0;
    bool clipped = false;
    for (std::size_t p = 0; p < phases; ++p) {
      double& v = f.values[p][c];
      read[p] = v;
      sum += v;
      report.max_outside = std::max({report.max_outside, -v, v - 1});
      clipped = clipped || v < 0 || v > 1;
      v = std::clamp(v, 0.0, 1.0);
      clipped_sum += v;
    }
    check_sum(f, c, sum, tol);
    report.max_sum_deviation = std::max(report.max_sum_deviation, std::abs(sum - 1));
    const bool rescale = std::abs(clipped_sum - 1) > 4 * std::numeric_limits<double>::epsilon();
    if (rescale)
      for (std::size_t p = 0; p < phases; ++p) f.values[p][c] /= clipped_sum;
    double change = 0;
    for (std::size_t p = 0; p < phases; ++p)
      change = std::max(change, std::abs(f.values[p][c] - read[p]));
    report.clipped_cells += clipped;
    report.renormalized_cells += rescale;
    report.changed_cells += change > 0;
    report.max_change = std::max(report.max_change, change);
  }
  return report;
}

}  // namespace vamir::openfoam
