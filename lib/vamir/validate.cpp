#include "vamir/validate.h"

#include <cmath>
#include <sstream>

#include "vamir/error.h"
#include "vamir/limits.h"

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

}  // namespace

ValidationReport validate(Problem& problem, const std::string& source) {
  if (problem.fractions.cell_count() != problem.grid.cell_count())
    throw InputError(source + ": " + std::to_string(problem.fractions.cell_count()) +
                     " cells of fractions for a grid of " +
                     std::to_string(problem.grid.cell_count()) + " cells");
  if (problem.materials.empty()) throw InputError(source + ": no materials");
  if (std::int64_t(problem.materials.size()) > max_materials)
    throw InputError(source + ": " + std::to_string(problem.materials.size()) +
                     " materials, more than the " + std::to_string(max_materials) + " supported");
  for (const auto& field : problem.fields)
    if (CellIndex(field.values.size()) != problem.grid.cell_count())
      throw InputError(source + ": cell field '" + field.name + "' has " +
                       std::to_string(field.values.size()) + " values for " +
                       std::to_string(problem.grid.cell_count()) + " cells");

  ValidationReport report;
  const CellIndex n = problem.grid.cell_count();
  for (CellIndex c = 0; c < n; ++c) {
    auto cell = problem.fractions.cell(c);
    double sum = 0;
    for (auto& e : cell) {
      if (e.material < 0 || e.material >= problem.material_count())
        reject(problem, c, source, "material ids within the " +
                                       std::to_string(problem.material_count()) + " named materials");
      if (!std::isfinite(e.fraction)) reject(problem, c, source, "finite fractions (no NaN or infinity)");
      if (e.fraction < -negative_tolerance)
        reject(problem, c, source, "fractions >= 0 (tolerance " + std::to_string(negative_tolerance) + ")");
      if (e.fraction < 0) e.fraction = 0;
      sum += e.fraction;
    }
    const double deviation = std::abs(sum - 1.0);
    if (!(deviation <= sum_tolerance)) {
      std::ostringstream rule;
      rule.precision(17);
      rule << "fractions summing to 1 within " << sum_tolerance << " (they sum to " << sum << ")";
      reject(problem, c, source, rule.str());
    }
    report.max_sum_deviation = std::max(report.max_sum_deviation, deviation);
    if (deviation > 4 * std::numeric_limits<double>::epsilon()) {
      for (auto& e : cell) e.fraction /= sum;
      ++report.renormalized_cells;
    }
  }
  return report;
}

}  // namespace vamir
