#include "vamir/validate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "vamir/error.h"
#include "vamir/limits.h"
#include "vamir/utf8.h"

namespace vamir {
namespace {

std::string describe_cell(const Problem& problem, CellIndex c) {
  std::ostringstream msg;
  msg.precision(17);
  const CellCoord ijk = problem.grid.coord(c);
  msg << "cell " << c << " (i=" << ijk[0] << ", j=" << ijk[1];
  if (problem.grid.dimension == 3) msg << ", k=" << ijk[2];
  msg << ") has fractions {";
  const auto cell = problem.fractions.cell(c);
  for (std::size_t n = 0; n < cell.size() && n < 8; ++n) {
    const auto& e = cell[n];
    if (n) msg << ", ";
    if (e.material >= 0 && e.material < problem.material_count())
      msg << problem.materials[e.material];
    else
      msg << "#" << e.material;
    msg << ": " << e.fraction;
  }
  if (cell.size() > 8) msg << ", ... " << cell.size() - 8 << " more";
  msg << "}";
  return msg.str();
}

[[noreturn]] void reject(const Problem& problem, CellIndex c, const std::string& source,
                         const std::string& rule) {
  throw InputError(source + ": " + describe_cell(problem, c) + "; the rule is " + rule);
}

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// A tolerance as it was written (0.0005, not 0.00050000000000000001).
std::string tolerance_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void check_options(const ValidationOptions& options) {
  if (!(options.solver_tolerance >= 0 && options.solver_tolerance < 0.5))
    throw UsageError("the solver tolerance is " + number_text(options.solver_tolerance) +
                     "; the rule is 0 <= it < 0.5");
}

void check_shape(const Problem& problem, const std::string& source) {
  if (problem.fractions.cell_count() != problem.grid.cell_count())
    throw InputError(source + ": " + std::to_string(problem.fractions.cell_count()) +
                     " cells of fractions for a grid of " +
                     std::to_string(problem.grid.cell_count()) + " cells");
  if (problem.materials.empty()) throw InputError(source + ": no materials");
  if (std::int64_t(problem.materials.size()) > max_materials)
    throw InputError(source + ": " + std::to_string(problem.materials.size()) +
                     " materials, more than the " + std::to_string(max_materials) + " supported");
  for (std::size_t m = 0; m < problem.materials.size(); ++m)
    check_material_name(problem.materials[m], source, "the name of material " + std::to_string(m));
  for (const auto& field : problem.fields)
    if (CellIndex(field.values.size()) != problem.grid.cell_count())
      throw InputError(source + ": cell field '" + field.name + "' has " +
                       std::to_string(field.values.size()) + " values for " +
                       std::to_string(problem.grid.cell_count()) + " cells");
}

/// The rules on cell c's fractions as given; returns their sum.
double checked_sum(const Problem& problem, CellIndex c, const std::string& source, double tol) {
  double sum = 0;
  for (const auto& e : problem.fractions.cell(c)) {
    if (e.material < 0 || e.material >= problem.material_count())
      reject(problem, c, source,
             "material ids within the " + std::to_string(problem.material_count()) +
                 " named materials");
    if (!std::isfinite(e.fraction))
      reject(problem, c, source, "finite fractions (no NaN or infinity)");
    if (!(e.fraction >= -tol && e.fraction <= 1 + tol))
      reject(problem, c, source,
             "fractions >= 0 and <= 1 within the solver tolerance " + tolerance_text(tol));
    sum += e.fraction;
  }
  if (!(std::abs(sum - 1.0) <= tol))
    reject(problem, c, source,
           "fractions summing to 1 within the solver tolerance " + tolerance_text(tol) +
               " (they sum to " + number_text(sum) + ")");
  return sum;
}

/// Clips a cell's fractions to [0, 1] and rescales them to sum 1 where they miss it by more than
/// rounding; the old code's arithmetic (clip, then divide by the clipped sum) is kept exactly.
void repair_cell(std::span<MaterialFraction> cell, double given_sum, ValidationReport& report) {
  double clipped_sum = 0;
  bool clipped = false;
  for (const auto& e : cell) {
    report.max_outside = std::max({report.max_outside, -e.fraction, e.fraction - 1});
    clipped = clipped || e.fraction < 0 || e.fraction > 1;
    clipped_sum += std::clamp(e.fraction, 0.0, 1.0);
  }
  report.max_sum_deviation = std::max(report.max_sum_deviation, std::abs(given_sum - 1));
  const bool rescale = std::abs(clipped_sum - 1) > 4 * std::numeric_limits<double>::epsilon();
  double change = 0;
  for (auto& e : cell) {
    double v = std::clamp(e.fraction, 0.0, 1.0);
    if (rescale) v /= clipped_sum;
    change = std::max(change, std::abs(v - e.fraction));
    e.fraction = v;
  }
  report.clipped_cells += clipped;
  report.renormalized_cells += rescale;
  report.changed_cells += change > 0;
  report.max_change = std::max(report.max_change, change);
}

}  // namespace

ValidationReport validate(Problem& problem, const std::string& source,
                          const ValidationOptions& options) {
  check_options(options);
  check_shape(problem, source);
  ValidationReport report;
  const CellIndex n = problem.grid.cell_count();
  for (CellIndex c = 0; c < n; ++c) {
    const double sum = checked_sum(problem, c, source, options.solver_tolerance);
    repair_cell(problem.fractions.cell(c), sum, report);
  }
  problem.validation += report;
  return report;
}

}  // namespace vamir
