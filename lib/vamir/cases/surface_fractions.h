#pragma once
// Exact volume fractions of closed triangle meshes (scanned objects, CAD parts, any genus) on a
// uniform grid fitted around them: ground truth for shapes no analytic case has.
#include <string>
#include <vector>

#include "vamir/budget.h"
#include "vamir/problem.h"
#include "vamir/reconstruction.h"

namespace vamir::inline cases {

/// One material's solid, bounded by a closed triangle mesh whose normals point outward (the
/// right-hand rule of each face, Face in reconstruction.h); face materials are ignored.
struct NamedSurface {
  std::string name;     ///< the material's name
  std::string source;   ///< where it came from (the file), for messages
  Reconstruction mesh;  ///< 3D
};

struct SurfaceGridOptions {
  int resolution = 64;  ///< cells along the longest axis of the grid, padding included
  int padding = 1;      ///< cells added beyond the meshes' bounding box on each side (>= 0)
  /// The memory limit: the grid's cells x case_bytes_per_cell (cases.h) are charged before it is
  /// made.
  MemoryLimit memory{};
};

/// The uniform grid of cubic cells fitted around `bounds`: `resolution` cells along its longest
/// axis (`padding` of them beyond the box at each end), every other axis the fewest cells that
/// cover the box plus the padding, centred on the box.
/// \throw UsageError when resolution <= 2 * padding, padding < 0, or the box is empty or not
/// finite; InputError when the grid's estimated memory exceeds options.memory (budget.h).
Grid fitted_grid(const Box& bounds, const SurfaceGridOptions& options = {});

/// The fractions of `surfaces` on fitted_grid(their bounding box, options): material 0 is
/// "background", material k + 1 the solid of surfaces[k]. Each cell's volumes are those the metric
/// gives the solids (region_volumes: the divergence theorem over column prisms), so they are the
/// exact polyhedron-cell intersection volumes to rounding; fractions below 1e-13 are dropped.
///
/// Later surfaces win where solids overlap, as in the sphere-box case, when the surfaces do not
/// cross: a solid inside another takes its volume from it (and one inside a later solid is buried
/// in it), disjoint ones add up; the labelled partition is detail::later_wins_partition.
/// Surfaces that cross or touch are refused: their later-wins volumes would need the meshes'
/// intersection curves, which are not computed.
/// \throw UsageError when `surfaces` is empty, a name repeats or is "background", or as
///        fitted_grid.
/// \throw InputError with one line naming the source and the first edge (its two end points) of
///        a mesh that is open or inconsistently oriented (metric::first_open_edge); naming the two
///        sources and a point where two surfaces cross or touch; when a mesh has no faces or
///        encloses a negative volume (normals pointing inward).
Problem surface_fractions(const std::vector<NamedSurface>& surfaces,
                          const SurfaceGridOptions& options = {});

/// The interface mesh of the partition `surfaces` make (detail/surface_fractions_nesting.h): every
/// surface's faces with the materials on their two sides (k + 1 for surfaces[k], 0 for the
/// background), the faces buried in later solids left out. What surface_fractions measures, and
/// the true surface the distance to the truth is measured against (api::read_truth).
/// \throw UsageError and InputError as surface_fractions (but for the grid).
Reconstruction surface_partition(const std::vector<NamedSurface>& surfaces);

/// The same on a given 3D `grid` (another problem's, uniform or rectilinear): the solids' parts
/// outside it are not counted (the metric drops faces beyond its footprint and fills the layers
/// beneath faces above it, so every cell's volume stays exact).
/// 	hrow UsageError when the grid is not 3D, or as above.
/// 	hrow InputError as above.
Problem surface_fractions(const std::vector<NamedSurface>& surfaces, const Grid& grid);

}  // namespace vamir::inline cases
