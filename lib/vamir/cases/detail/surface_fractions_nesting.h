#pragma once
// Internal to surface_fractions: where closed surfaces that do not cross lie in one another, so
// that later solids win where they overlap (a solid inside another, as in the sphere-box case).
#include <vector>

#include "vamir/cases/surface_fractions.h"

namespace vamir::inline cases::detail {

/// Every surface's faces, in order, labelled with the materials on their two sides under the
/// later-wins rule (material k + 1 for surfaces[k], 0 for the background): a face's back is the
/// latest of its own solid and the solids around its component, its front the latest of those
/// around it (or the background); faces whose two sides come out equal are buried in a later
/// solid and dropped. The result is the partition's closed interface mesh, so the metric's
/// region volumes of it are the exact later-wins fractions.
///
/// Only surfaces that do not cross are ordered this way: each connected component of a surface
/// then lies wholly inside or outside each other solid, told by the winding number of one of its
/// vertices.
/// \pre every surface is closed and outward (check_closed_outward).
/// \throw InputError with one line naming the two sources and a point where an edge of one
///        meets a face of the other: the surfaces cross or touch, and the later-wins volumes
///        would need their intersection curves.
Reconstruction later_wins_partition(const std::vector<NamedSurface>& surfaces);

}  // namespace vamir::inline cases::detail
