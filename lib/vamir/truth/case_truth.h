#pragma once
// The true surfaces of the analytic cases (cases/models.h) where the distance to them is closed
// form: spheres and circles exactly, polygons and piecewise-linear terrains as their own faces.
#include <string>
#include <vector>

#include "vamir/grid.h"
#include "vamir/truth/truth_surface.h"

namespace vamir::inline truth {

/// The cases with a truth, in case_names() order: spheres (five spheres), letter-a (the glyph's
/// polygon), heightfield (the piecewise-linear terrain), bubble (the sphere and the free
/// surface's square).
std::vector<std::string> truth_case_names();

/// The truth of case `name` with the materials generate_case gives it. `grid` is the grid the
/// fractions were generated on: the heightfield's terrain is linear between its x and y nodes
/// (models.h), the other models do not depend on it.
/// \throw UsageError when the case has no closed-form truth (sphere-box, junction, swirler and
///        voronoi: pieces of spheres, circles and polytopes; listing the cases that have one), or
///        the grid's dimension is not the case's.
/// \throw InputError when letter-a cannot read its font.
TruthSurface case_truth(const std::string& name, const Grid& grid);

}  // namespace vamir::inline truth
