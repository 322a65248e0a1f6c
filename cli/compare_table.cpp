#include "compare_table.h"

#include <iomanip>
#include <numbers>
#include <sstream>
#include <utility>
#include <vector>

namespace vamir::cli {
namespace {

double degrees(double radians) { return radians * 180 / std::numbers::pi; }

std::string fixed(double value, int precision) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(precision) << value;
  return out.str();
}

std::string general(double value) {
  std::ostringstream out;
  out << std::setprecision(3) << value;
  return out.str();
}

}  // namespace

void print_comparison_table(std::ostream& out, const Comparison& c, const std::string& input) {
  out << input << ": " << c.seed_statistics.mixed_cells
      << " mixed cells; one Seed (D = " << c.subdivisions << ", "
      << c.seed_statistics.marching_cells << " marching, " << c.seed_statistics.discrete_cells
      << " discrete cells, " << fixed(c.seed_seconds, 2)
      << " s); every figure from the metric (vamir score)\n";
  const std::vector<std::pair<std::string, int>> columns = {
      {"method", 20},   {"E %", 10},       {"E cl %", 10}, {"max %", 10},
      {"mean %", 10},   {"defect", 9},     {"open", 7},    {"crack", 9},
      {"mismatch", 10}, {"angle deg", 10}, {"faces", 10},  {"seconds", 9}};
  for (const auto& [name, width] : columns) out << std::setw(width) << name;
  out << "\n";
  for (const ComparisonRow& row : c.rows) {
    const Score& s = row.score;
    out << std::setw(20) << row.strategy << std::setw(10) << general(100 * s.e_mixed)
        << std::setw(10) << general(100 * row.cleaned_score.e_mixed) << std::setw(10)
        << general(100 * s.e_max) << std::setw(10) << general(100 * s.e_all)
        << std::setw(9) << general(s.partition_defect) << std::setw(7) << s.open_edges
        << std::setw(9) << general(s.crack_measure) << std::setw(10)
        << general(row.interface_mismatch) << std::setw(10)
        << fixed(degrees(row.mean_normal_angle), 2) << std::setw(10) << s.faces << std::setw(9)
        << fixed(row.seconds, 2) << "\n";
  }
  out << "E: the paper's mean over mixed cells of the max error (E cl: against the fractions "
         "without the haze below the noise floor, "
      << general(c.noise_floor.noise_floor) << ", set aside in " << c.noise_floor.cleaned_cells
      << " cells); mean: over all cells; defect: "
         "max |sum of fractions - 1|;\nopen: unmatched edges (2D: vertices), crack their length "
         "(2D: count); mismatch: cell-face area (2D: length) where neighbouring\ncells disagree "
         "(PLIC's crack); angle: mean angle between neighbouring faces of one interface.\n";
}

}  // namespace vamir::cli
