#pragma once
// Axis-aligned boxes (the cells of an unstructured mesh, OpenFOAM's or VTK's) as the cells of one
// rectilinear lattice, when they are: shared by the OpenFOAM case reader and the VTK
// unstructured-grid reader, which check first that each cell is a box.
//
// The mapping is exact or refused: the distinct x, y and z coordinates of the boxes are the
// lattice's nodes; every box must span exactly one interval between consecutive nodes on each
// axis; and the boxes must fill the lattice once (no overlap, no hole).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "vamir/grid.h"

namespace vamir {

/// Where the boxes come from, for messages.
struct LatticeSource {
  std::vector<std::string> part_names;  ///< one per part (a mesh directory, a file)
  std::string supported;  ///< appended to every refusal: "; vamir reads meshes whose ..."
};

/// Where the boxes of one or several parts (processors, pieces) sit on one lattice.
struct BoxLattice {
  std::array<std::vector<double>, 3> nodes;   ///< world units, increasing
  std::vector<std::vector<CellIndex>> cells;  ///< cells[part][c]: the lattice index of box c
  double tolerance = 0;                       ///< the node tolerance used, world units
};

/// Maps boxes[part][c] onto one lattice. Coordinates closer than `relative_tolerance` times the
/// smallest extent of any box are one node (its value the median of the group, a value read
/// from the file).
/// \pre every box has a positive extent on every axis; part_names has one name per part.
/// \throw InputError, one line naming the part and the first box (cell) that breaks the lattice
/// and how, then source.supported: a box spanning more than one interval, two boxes in one
/// lattice cell, a lattice cell no box fills (a hole), boxes filling little of their lattice, or
/// no boxes at all.
BoxLattice box_lattice(const std::vector<std::vector<Box>>& boxes, double relative_tolerance,
                       const LatticeSource& source);

}  // namespace vamir
