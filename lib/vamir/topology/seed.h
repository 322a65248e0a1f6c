#pragma once
// The Seed: the topology pipeline's result, a material label for every subcell of every cell
// (docs/ARCHITECTURE.md, "Data flow"; paper sections 3 and 4). Both evolution strategies start from it.
#include <cstdint>
#include <vector>

#include "vamir/problem.h"

namespace vamir::inline topology {

/// Which stage of the topology pipeline set a cell.
enum class SeedStage : std::uint8_t {
  pure,      ///< a pure cell: one material, whole
  marching,  ///< a mixed cell set by rule-based marching and the discretized case table (3.2, 4)
  discrete,  ///< a mixed cell set by the discretized boundary method (3.3)
};

struct SeedOptions {
  int subdivisions = 5;           ///< D: subcells per cell axis (paper section 7: D = 5)
  std::uint64_t random_seed = 1;  ///< seed of the quenched Potts model's random choices
  int max_sweeps = 64;            ///< cap on Potts sweeps over the discrete cells
  /// Fractions below this are solver haze (noise_floor.h: remove_haze): the material gets no
  /// subcells in that cell and grows no speck region there. 0 keeps every fraction (exact data:
  /// the analytic cases' tiny corner clips are real). 1e-3 is the top of interFoam's MULES haze:
  /// on the corpus's damBreak 96^2 at t = 0.8 s it takes the water region from 970 pieces to 273
  /// and costs E (as given) 0.003%; the fractions set aside add at most 0.011% to E on any
  /// corpus file (data/corpus/RESULTS.md). The default stays 0 until the analytic cases' tables
  /// are measured with a floor (at 1e-3 letter-a and heightfield get slightly worse); give
  /// --noise-floor 1e-3 for solver output.
  double noise_floor = 0;
  /// Join the islands the discretized boundary method leaves (spray, films and filaments
  /// thinner than a cell) to their material by one-subcell bridges (island_bridges.h): far
  /// fewer pieces (damBreak 96^2 at t = 0.6 s, floor 1e-3: water 118 -> 10), but the evolution
  /// cannot hold a bridge's cells at their volumes (E 0.024% -> 0.052%). Off by default.
  bool bridge_islands = false;
};

struct SeedStatistics {
  CellIndex mixed_cells = 0;
  CellIndex marching_cells = 0;  ///< mixed cells set by rule-based marching
  CellIndex discrete_cells = 0;  ///< mixed cells set by the discretized boundary method
  int potts_sweeps = 0;          ///< sweeps the quenched Potts model ran
  /// Why rule-based marching left cells to the discretized boundary method (they sum to
  /// discrete_cells): an undefined vertex, residual material (M != M'), an ambiguous entry.
  CellIndex unlabeled_vertex_cells = 0;
  CellIndex residual_material_cells = 0;
  CellIndex ambiguous_cells = 0;
  /// The quenched Potts energy (discrete_boundary.h: potts_energy) after the initial placement
  /// and after each sweep (never increasing), then after the bridges and dropped slivers if
  /// there were any.
  std::vector<std::int64_t> potts_energy;
  /// Islands of the discretized boundary method joined to their material, and the subcells
  /// their bridges relabelled (island_bridges.h).
  std::int64_t bridged_islands = 0;
  std::int64_t bridge_subcells = 0;
  /// Isolated one-subcell slivers relabeled (discrete_boundary.h: discretized_boundary).
  std::int64_t dropped_slivers = 0;
};

/// Labels, stored sparsely: a pure cell holds one material; a mixed cell holds D^dim subcell
/// labels in the order sx + D * (sy + D * sz) (sz = 0 in 2D).
struct Seed {
  Grid grid;
  int subdivisions = 5;
  std::vector<MaterialId> cell_material;     ///< per cell: its material if pure, else -1
  std::vector<std::int64_t> subcell_offset;  ///< per cell: offset into subcell_labels, or -1
  std::vector<MaterialId> subcell_labels;
  std::vector<SeedStage> stage;  ///< per cell
  SeedStatistics statistics;

  int subcells_per_cell() const {
    return grid.dimension == 3 ? subdivisions * subdivisions * subdivisions
                               : subdivisions * subdivisions;
  }
  /// The label of subcell (sx, sy, sz) of cell c.
  MaterialId label(CellIndex c, int sx, int sy, int sz) const {
    const std::int64_t o = subcell_offset[c];
    if (o < 0) return cell_material[c];
    return subcell_labels[o + sx + subdivisions * (sy + subdivisions * sz)];
  }
};

/// Runs the topology pipeline: boundary method (3.1), rule-based marching with the discretized
/// case tables (3.2, 4), then the discretized boundary method (3.3) for the remaining mixed cells.
/// The pipeline runs on remove_haze(problem, options.noise_floor) when the floor is above 0.
/// Deterministic for a given random seed whatever the thread count.
/// \throw UsageError when subdivisions < 1 or > 64, max_sweeps < 0, or the noise floor is not in
/// [0, 0.5).
Seed seed(const Problem& problem, const SeedOptions& options = {});

}  // namespace vamir::topology
