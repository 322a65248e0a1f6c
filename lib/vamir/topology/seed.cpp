#include "vamir/topology/seed.h"

#include <tbb/parallel_for.h>

#include <sstream>

#include "vamir/error.h"
#include "vamir/limits.h"
#include "vamir/topology/case_table.h"
#include "vamir/topology/discrete_boundary.h"
#include "vamir/topology/marching.h"
#include "vamir/topology/noise_floor.h"
#include "vamir/topology/vertex_labels.h"

namespace vamir::inline topology {
namespace {

void check_options(const SeedOptions& options) {
  if (options.subdivisions < 1 || options.subdivisions > max_subdivisions) {
    std::ostringstream msg;
    msg << "The subdivision count D is " << options.subdivisions << "; it must be 1 to "
        << max_subdivisions << ".";
    throw UsageError(msg.str());
  }
  if (options.max_sweeps < 0) {
    std::ostringstream msg;
    msg << "The Potts sweep cap is " << options.max_sweeps << "; it must be 0 or more.";
    throw UsageError(msg.str());
  }
  check_noise_floor(options.noise_floor);
}

/// Section 3.1, the boundary method: pure cells are whole, so a face between pure cells of
/// different materials separates their labels without anything being recorded.
void boundary_method(const Problem& problem, Seed& seed) {
  const CellIndex n = problem.grid.cell_count();
  seed.cell_material.assign(n, -1);
  seed.stage.assign(n, SeedStage::pure);
  tbb::parallel_for(CellIndex(0), n, [&](CellIndex c) {
    const auto cell = problem.fractions.cell(c);
    if (!is_mixed(cell)) seed.cell_material[c] = dominant_material(cell);
  });
}

std::vector<CellIndex> mixed_cells(const Seed& seed) {
  std::vector<CellIndex> cells;
  for (CellIndex c = 0; c < CellIndex(seed.cell_material.size()); ++c)
    if (seed.cell_material[c] < 0) cells.push_back(c);
  return cells;
}

/// Gives every mixed cell its D^dim subcell slots, in cell order.
void allocate_subcells(const std::vector<CellIndex>& mixed, Seed& seed) {
  const int per_cell = seed.subcells_per_cell();
  seed.subcell_offset.assign(seed.cell_material.size(), -1);
  for (std::size_t i = 0; i < mixed.size(); ++i)
    seed.subcell_offset[mixed[i]] = std::int64_t(i) * per_cell;
  seed.subcell_labels.assign(mixed.size() * std::size_t(per_cell), -1);
}

/// Section 3.2: the case table sets the cells it can; the others are marked discrete.
void rule_based_marching(const Problem& problem, const std::vector<CellIndex>& mixed, Seed& seed) {
  const VertexLabels labels = vertex_labels(problem);
  const CaseTable table(problem.grid.dimension, seed.subdivisions);
  std::vector<MarchingVerdict> verdicts(mixed.size());
  tbb::parallel_for(std::size_t(0), mixed.size(), [&](std::size_t i) {
    const CellIndex c = mixed[i];
    const MarchingCell m = march_cell(problem, labels, table, c);
    verdicts[i] = m.verdict;
    if (m.verdict != MarchingVerdict::set) {
      seed.stage[c] = SeedStage::discrete;
      return;
    }
    seed.stage[c] = SeedStage::marching;
    MaterialId* out = seed.subcell_labels.data() + seed.subcell_offset[c];
    for (std::size_t s = 0; s < m.entry->labels.size(); ++s)
      out[s] = m.labeling.materials[m.entry->labels[s]];
  });
  SeedStatistics& st = seed.statistics;
  for (MarchingVerdict v : verdicts) switch (v) {
      case MarchingVerdict::set:
        ++st.marching_cells;
        break;
      case MarchingVerdict::unlabeled_vertex:
        ++st.unlabeled_vertex_cells;
        break;
      case MarchingVerdict::residual_material:
        ++st.residual_material_cells;
        break;
      case MarchingVerdict::ambiguous:
        ++st.ambiguous_cells;
        break;
    }
}

/// The pipeline on fractions the noise floor has already been applied to.
Seed seed_of_clean(const Problem& problem, const SeedOptions& options) {
  Seed result;
  result.grid = problem.grid;
  result.subdivisions = options.subdivisions;
  boundary_method(problem, result);
  const std::vector<CellIndex> mixed = mixed_cells(result);
  allocate_subcells(mixed, result);
  rule_based_marching(problem, mixed, result);
  const DiscreteBoundaryResult discrete = discretized_boundary(
      problem, result, {.random_seed = options.random_seed,
                        .max_sweeps = options.max_sweeps,
                        .bridge_islands = options.bridge_islands});
  SeedStatistics& st = result.statistics;
  st.mixed_cells = CellIndex(mixed.size());
  st.discrete_cells = st.mixed_cells - st.marching_cells;
  st.potts_sweeps = discrete.sweeps;
  st.potts_energy = discrete.energy;
  st.bridged_islands = discrete.bridges.bridges;
  st.bridge_subcells = discrete.bridges.subcells;
  st.dropped_slivers = discrete.dropped_slivers;
  return result;
}

}  // namespace

Seed seed(const Problem& problem, const SeedOptions& options) {
  check_options(options);
  if (options.noise_floor == 0) return seed_of_clean(problem, options);
  return seed_of_clean(remove_haze(problem, options.noise_floor).problem, options);
}

}  // namespace vamir::topology
