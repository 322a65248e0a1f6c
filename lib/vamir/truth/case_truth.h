#pragma once
// The true surfaces of the analytic cases (cases/models.h), with the materials generate_case gives
// them. Exact where the pieces are spheres, planes and polygons: spheres (closed-form spheres),
// letter-a and heightfield (their own polygons and terrain), bubble (a sphere and a square),
// voronoi (the regions' polytope faces), sphere-box's sphere (its eight octants, TruthSphere),
// the flat faces bounded by planes (sphere-box's box, swirler's blades). Tessellated where
// pieces are curved and clipped (junction's circle arcs; swirler's cylinders, annuli, screen and
// holes; the circular edges of the box's faces): within truth_tolerance_cells of the model both
// ways (every point of the truth within it of the model and every point of the model within it
// of the truth; tests/case_truth_test.cpp checks the faces).
#include <cstdint>
#include <string>
#include <vector>

#include "vamir/problem.h"
#include "vamir/truth/truth_surface.h"

namespace vamir::inline truth {

/// The tessellation bound in cell widths of the problem's grid (its extent over its cells,
/// averaged over the axes, as interface_distance's unit): 1e-4, so a distance figure moves by at
/// most that.
inline constexpr double truth_tolerance_cells = 1e-4;

struct CaseTruthOptions {
  std::uint64_t random_seed = 1;  ///< voronoi: the seed the sites were drawn with (generate --seed)
};

/// The cases with a truth, in case_names() order: every generated case.
std::vector<std::string> truth_case_names();

/// The truth of case `name` for `problem`, generated as that case at any resolution: the
/// heightfield's terrain is linear between the grid's x and y nodes (models.h), voronoi has the
/// problem's material count of sites, the tessellations are cut to the grid's cell width; the
/// other models do not depend on the problem. Voronoi's and junction's truths include the domain
/// boundary's faces with outside_material outside (not interfaces, so the distance skips them).
/// \throw UsageError on an unknown case (listing the known ones), or when the grid's dimension is
///        not the case's.
/// \throw InputError when letter-a cannot read its font, or voronoi's region volumes differ from
///        the problem's material volumes by more than 1e-9 (other sites: another seed or not the
///        case), naming the seed.
TruthSurface case_truth(const std::string& name, const Problem& problem,
                        const CaseTruthOptions& options = {});

}  // namespace vamir::inline truth
