#include "vamir/topology/noise_floor.h"

#include <algorithm>
#include <sstream>

#include "vamir/error.h"

namespace vamir::inline topology {
namespace {

/// The cell's fractions at or above the floor (and its dominant material), rescaled to sum 1.
std::vector<MaterialFraction> kept_fractions(std::span<const MaterialFraction> cell, double floor) {
  const MaterialId dominant = dominant_material(cell);
  std::vector<MaterialFraction> kept;
  double sum = 0;
  for (const auto& e : cell)
    if (e.fraction >= floor || e.material == dominant) {
      kept.push_back(e);
      sum += e.fraction;
    }
  if (kept.size() < cell.size())
    for (auto& e : kept) e.fraction /= sum;
  return kept;
}

/// Adds what cell c lost to the report.
void account(std::span<const MaterialFraction> given, const std::vector<MaterialFraction>& kept,
             double cell_volume, NoiseFloorReport& report) {
  if (kept.size() == given.size()) return;
  ++report.cleaned_cells;
  for (const auto& e : given) {
    const bool stays = std::any_of(kept.begin(), kept.end(), [&](const MaterialFraction& k) {
      return k.material == e.material;
    });
    if (stays) continue;
    report.set_aside[std::size_t(e.material)] += e.fraction * cell_volume;
    report.largest_set_aside = std::max(report.largest_set_aside, e.fraction);
  }
  if (is_mixed(given) && !is_mixed(kept)) ++report.mixed_made_pure;
}

}  // namespace

void check_noise_floor(double noise_floor) {
  if (noise_floor >= 0 && noise_floor < 0.5) return;
  std::ostringstream msg;
  msg << "The noise floor is " << noise_floor << "; it must be at least 0 and below 0.5.";
  throw UsageError(msg.str());
}

CleanedProblem remove_haze(const Problem& problem, double noise_floor) {
  check_noise_floor(noise_floor);
  CleanedProblem result;
  NoiseFloorReport& report = result.report;
  report.noise_floor = noise_floor;
  report.set_aside.assign(problem.materials.size(), 0.0);
  result.problem.grid = problem.grid;
  result.problem.materials = problem.materials;
  result.problem.fields = problem.fields;
  result.problem.validation = problem.validation;
  if (noise_floor == 0) {
    result.problem.fractions = problem.fractions;
    return result;
  }
  const CellIndex n = problem.grid.cell_count();
  std::vector<std::vector<MaterialFraction>> cells(static_cast<std::size_t>(n));
  for (CellIndex c = 0; c < n; ++c) {
    const auto given = problem.fractions.cell(c);
    cells[std::size_t(c)] = kept_fractions(given, noise_floor);
    account(given, cells[std::size_t(c)], problem.grid.cell_volume(c), report);
  }
  result.problem.fractions = Fractions::from_cells(std::move(cells));
  return result;
}

}  // namespace vamir::inline topology
