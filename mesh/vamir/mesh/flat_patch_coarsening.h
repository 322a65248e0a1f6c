#pragma once
// Coarsening of a mesh's flat patches: where faces tile an axis-aligned plane (the seed mesh's
// subcell squares, the walls of the domain), the vertices inside a patch are merged into
// neighbours while the patch keeps its polygon, so regions and cell volumes stay as they were.
//  - The seed mesh tiles the walls at subcell resolution (spheres 64^3: 1.23M of its 2.99M faces),
//    where the active interface's edge collapses, one locked neighbourhood at a time, spend a
//    fifth of the run; its walls can go first, under the interface's own edge and area limits
//    (ActiveInterfaceOptions::merge_seed_walls).
//  - The active interface holds its edges below a cell width (its parallel invariant), so a wall
//    inside one material stays tiled by triangles a fraction of a cell wide: on heightfield's
//    flat cells they were nearly three quarters of the output. Once the evolution is over nothing
//    needs them.
#include <cstddef>
#include <limits>

#include "vamir/grid.h"
#include "vamir/reconstruction.h"

namespace vamir::mesh {

/// What a merge may make, world units.
struct FlatPatchLimits {
  static constexpr double none = std::numeric_limits<double>::infinity();
  Vec3 max_extent{none, none, none};  ///< of every edge along each axis
  double max_length = none;           ///< of every edge
  double max_area = none;             ///< of every face
  /// Of every face: 4 sqrt(3) area over the sum of its squared edges (1: equilateral).
  double min_quality = 1e-6;
  /// Only the domain's walls (faces in a domain-boundary plane with outside_material on one
  /// side); otherwise every axis-aligned plane, whatever the materials.
  bool walls_only = true;
};

/// Merges every vertex inside a flat patch into a neighbour, until none can go: a vertex whose
/// faces all lie in one axis-aligned plane, or in two perpendicular ones with the vertex on their
/// common line, and separate the same two materials (with one orientation per plane), into a
/// neighbour on the same plane(s), over an edge satisfying the link condition, when every face
/// left keeps its orientation in its plane and a positive area and meets `limits`. Each patch
/// then covers the same polygon with fewer triangles, so every region stays closed and every cell
/// volume the same, to rounding. The remaining faces and points keep their order. Sequential: the
/// result does not depend on the thread count. Returns the vertices merged (2D meshes: 0).
std::size_t coarsen_flat_patches(Reconstruction& mesh, const Box& domain,
                                 const FlatPatchLimits& limits);

/// The explicit strategy's output walls: coarsen_flat_patches on the walls only, with no edge
/// spanning more than 8 of the grid's smallest cell widths along an axis.
std::size_t coarsen_walls(Reconstruction& mesh, const Grid& grid);

}  // namespace vamir::mesh
