#include "vamir/api/memory_estimate.h"

#include <algorithm>
#include <cmath>

#include "vamir/budget.h"
#include "vamir/limits.h"

namespace vamir::inline api {
namespace {

CellIndex mixed_cells(const Problem& problem) {
  CellIndex mixed = 0;
  for (CellIndex c = 0; c < problem.grid.cell_count(); ++c)
    mixed += is_mixed(problem.fractions.cell(c));
  return mixed;
}

std::int64_t problem_bytes(const Problem& problem) {
  std::int64_t entries = 0;
  for (CellIndex c = 0; c < problem.grid.cell_count(); ++c)
    entries += std::int64_t(problem.fractions.cell(c).size());
  return 16 * entries + 8 * problem.grid.cell_count() * (1 + std::int64_t(problem.fields.size()));
}

// Per mixed cell: its subcells, or the faces tau lets subdivision make of about one cell width
// squared of interface (one cell width in 2D), whichever is larger.
std::int64_t bytes_per_mixed_cell(int dimension, int d, double tau) {
  const std::int64_t subcells = dimension == 3 ? std::int64_t(d) * d * d : std::int64_t(d) * d;
  const double faces = 2 / std::max(tau, min_tau);
  return std::max(subcells * reconstruct_bytes_per_subcell,
                  std::int64_t(std::ceil(faces)) * reconstruct_bytes_per_face);
}

}  // namespace

std::int64_t reconstruct_memory_estimate(const Problem& problem,
                                         const ReconstructOptions& options) {
  const ParameterList parameters = check_options(options);
  const double tau = find_parameter(parameters, "tau").value_or(1.0);
  const std::int64_t cells = problem.grid.cell_count();
  std::int64_t total = problem_bytes(problem);
  total += saturating_product(cells, reconstruct_bytes_per_cell);
  const std::int64_t mixed = saturating_product(
      mixed_cells(problem),
      bytes_per_mixed_cell(problem.grid.dimension, options.seed.subdivisions, tau));
  return mixed > INT64_MAX - total ? INT64_MAX : total + mixed;
}

void check_reconstruct_memory(const Problem& problem, const ReconstructOptions& options) {
  check_memory(reconstruct_memory_estimate(problem, options), options.memory, "reconstruct",
               "the Seed and the mesh of " + std::to_string(mixed_cells(problem)) +
                   " mixed cells at D = " + std::to_string(options.seed.subdivisions));
}

}  // namespace vamir::inline api
