#pragma once
// Islands of the discretized boundary method and the bridges that join them to their material.
//
// The quenched Potts model (section 3.3) works cell by cell, so a film, filament or spray cloud
// thinner than a cell, whose material sits in each cell as a few subcells, comes out of it as
// separate blobs. Kept apart, every blob is a spurious piece; dropped, its cell has no interface
// left and neither evolution can give the cell its volume back (the volume force of section 5
// acts only where an interface lies: on 2D solver output that left one-subcell errors of
// 1/D^2 = 4-6% of a cell). A bridge joins a floating blob to the rest of its material through a
// path of subcells one subcell wide, and the evolution then thins the path to the volumes.
#include <cstdint>

#include "vamir/problem.h"
#include "vamir/topology/seed.h"

namespace vamir::inline topology {

struct IslandBridgeOptions {
  /// The longest bridge, as a path cost: a subcell costs 1 in a cell where the material's
  /// fraction is above the mixed threshold and 3 in one where it is not (its volume there is all
  /// error), so 6 D reaches across two cells holding the material or most of one without it. A
  /// blob no bridge this short reaches is a feature of its own.
  int max_cost_per_subdivision = 6;
};

struct IslandBridges {
  std::int64_t bridges = 0;   ///< bridges built
  std::int64_t subcells = 0;  ///< subcells relabelled along them
};

/// Joins the floating pieces of every material to its anchored ones. A piece is a face-connected
/// component of one material's subcells over the mixed cells; it is anchored when it holds a
/// subcell of a cell rule-based marching set or touches a pure cell of its material, floating
/// otherwise. Each floating piece that lies in a discrete cell, taken in the order of its first
/// subcell, grows by the cheapest path (Dijkstra on subcells of discrete cells, ties by subcell
/// order: deterministic) to a subcell of its material outside it, relabelled to the material, and
/// merges with what it reached; it goes on from the merged piece until that is anchored or no
/// path within the longest bridge exists. A path never takes the last subcell of a material from
/// a cell. Every bridge joins two different pieces, so bridges close no loop of their material
/// (a path can still cut a thin region of another material in two).
/// \pre every cell that is not discrete is final.
IslandBridges bridge_islands(const Problem& problem, Seed& seed,
                             const IslandBridgeOptions& options = {});

}  // namespace vamir::topology
