#pragma once
// The discretized boundary method (paper section 3.3, after Anderson et al. 2008): each mixed
// cell the rule-based marching left uninitialized is split into D^dim subcells, labeled in
// proportion to its fractions, and the labeling is improved by a quenched (zero-temperature)
// Potts model whose neighbourhood reaches into the adjacent cells, so the regions join theirs.
#include <cstdint>
#include <span>
#include <vector>

#include "vamir/topology/seed.h"
#include "vamir/topology/island_bridges.h"

namespace vamir::inline topology {

struct MaterialCount {
  MaterialId material = 0;
  int count = 0;
  friend bool operator==(const MaterialCount&, const MaterialCount&) = default;
};

/// How many of `subcells` subcells each material of a cell gets: largest-remainder rounding of
/// fraction * subcells (remainder ties go to the lower material id), the counts summing to
/// `subcells` exactly. Every material above mixed_threshold gets at least one subcell, even when
/// fraction * subcells < 0.5, so features thinner than a subcell (swirler blades) keep their
/// topology; the subcells this costs come from the materials rounded up the most. When more
/// materials are present than there are subcells, the `subcells` largest (lower id on ties) get
/// one each. Returns the materials with a nonzero count, by ascending id.
/// \pre subcells >= 1; `cell` is sorted by material (as Fractions stores it).
std::vector<MaterialCount> subcell_counts(std::span<const MaterialFraction> cell, int subcells);

struct DiscreteBoundaryOptions {
  std::uint64_t random_seed = 1;  ///< keys the random choices of the quench
  int max_sweeps = 64;            ///< cap on sweeps; 0 keeps the initial placement
  /// discretized_boundary: join islands to their material (island_bridges.h) before dropping
  /// slivers. Fewer pieces, but thin bridges the evolution cannot hold at their volumes: off by
  /// default (SeedOptions::bridge_islands).
  bool bridge_islands = false;
  /// discretized_boundary drops an isolated sliver only where its material's fraction is at
  /// most this (3D): dropped, the fraction becomes the cell's error, since no interface is left
  /// in the cell for the evolution to move. 1.2% drops the 3D one-subcell slivers (0.8% of a
  /// cell at D = 5), whose islands would be spurious pieces; keeping them made voronoi's
  /// junction cells worse (largest cell error 4.1% -> 8.4%).
  double sliver_drop_limit = 0.012;
  /// The same in 2D, where a subcell is 4% of a cell and the evolution holds and regrows the
  /// slivers of solver output's smeared films (ActiveInterfaceOptions::keep_material_above_2d,
  /// regrow_share_2d) until they reach their volumes: damBreak 96^2 at t = 0.6 s, E 0.018% ->
  /// 0.0050% and largest cell error 1.16% -> 0.20% (with a limit of 1.2%, the cells of 1-1.2%
  /// lost all of their water). Slivers of at most 1e-4 still go: keeping every one left letter-a
  /// with a speck island (a corner clip of 6e-5).
  double sliver_drop_limit_2d = 1e-4;
};

struct DiscreteBoundaryResult {
  int sweeps = 0;  ///< sweeps run (the last one found no improving swap unless the cap stopped it)
  /// potts_energy before the first sweep, then after each (never increasing);
  /// discretized_boundary adds one more entry after its bridges and dropped slivers, when there
  /// are any (bridges can raise it)
  std::vector<std::int64_t> energy;
  IslandBridges bridges;             ///< discretized_boundary: islands joined (island_bridges.h)
  std::int64_t dropped_slivers = 0;  ///< discretized_boundary: subcells relabeled as slivers
};

/// The quenched (zero-temperature) Potts model over the discrete cells' current labels: in each
/// sweep every discrete cell whose neighbourhood changed makes one pass of swaps of two of its
/// subcells with different labels, each taken only when it lowers the energy (so counts are
/// kept and the energy never rises); the partner is the best one for each frontier subcell, the
/// frontier visited in a random order. Cells are processed in 2^dim parity colours, so cells done
/// in parallel are never adjacent, and random choices come from a hash of (random_seed, sweep,
/// cell, attempt): the result is the same for any thread count. Stops when a sweep finds no
/// improving swap (a local minimum for swaps within cells) or after max_sweeps.
/// \pre every cell that is not discrete is final (pure, or marching with its subcells set).
DiscreteBoundaryResult quench(Seed& seed, const DiscreteBoundaryOptions& options = {});

/// The discretized boundary method: place_discrete_subcells (subcell_placement.h), quench, join
/// the islands it left to their material when options.bridge_islands (island_bridges.h), then
/// drop isolated slivers. A sliver is a material's only subcell in a discrete cell (its fraction
/// rounds to one subcell, or it has one by the at-least-one rule of subcell_counts); when, after
/// the quench, it touches no subcell of its material although a cell around holds that
/// material, it is a piece of a feature clipping the cell's corner that one subcell cannot join
/// to the rest, and keeping it would leave a spurious island. It takes the most common of the
/// cell's other materials among its face neighbours (lower id on ties). Such a cell's counts then
/// differ from subcell_counts by one subcell; the energy does not rise (a sliver has no like
/// neighbour). A material found in no cell around is kept: it is a feature of its own; so is a
/// sliver whose fraction is above options.sliver_drop_limit (2D: sliver_drop_limit_2d).
DiscreteBoundaryResult discretized_boundary(const Problem& problem, Seed& seed,
                                            const DiscreteBoundaryOptions& options = {});

/// The quenched Potts energy: the number of face-adjacent subcell pairs with different labels of
/// which at least one subcell lies in a discrete cell (pairs with the outside are not counted).
std::int64_t potts_energy(const Seed& seed);

}  // namespace vamir::topology
