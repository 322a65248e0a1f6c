#pragma once
// Subdivision of large faces by edge splits (paper section 5: "it can help to subdivide large
// faces on the boundary surface", threshold tau).
#include "vamir/reconstruction.h"
#include "vamir/vec.h"

namespace vamir::mesh {

struct SubdivisionOptions {
  /// Largest allowed face: segment length (2D) or triangle area (3D), world units.
  double max_face_size = 1e300;
  /// Largest allowed extent of an edge along each axis, world units (the active interface's
  /// parallel updates rely on it, see active_interface.h).
  Vec3 max_edge_extent{1e300, 1e300, 1e300};
};

/// Splits edges at their midpoints until no face exceeds max_face_size (3D: the longest edge of
/// an oversized triangle is split) and no edge exceeds max_edge_extent along any axis. Every face
/// holding a split edge (several at a junction) is split in two, keeping its materials and
/// orientation, so the geometry, every region's volume and the junctions are unchanged; a
/// midpoint of two points on a domain-boundary plane lies exactly on it. Deterministic.
/// Returns the number of edges split.
/// \pre every face's vertex indices are valid and its vertices distinct.
int subdivide(Reconstruction& mesh, const SubdivisionOptions& options);

}  // namespace vamir::mesh
