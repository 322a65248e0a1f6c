#pragma once
// Internal to the truth: the truths of the cases built of planes, spheres, circles and
// cylinders (cases/models.h), with the materials generate_case gives them. Flat pieces bounded by
// planes are exact; curved pieces and circular edges are tessellated within t.tolerance (world
// units) both ways; every triangle's edges are at most t.longest (detail/tessellation.h).
#include <cstdint>
#include <vector>

#include "vamir/truth/detail/tessellation.h"
#include "vamir/truth/truth_surface.h"

namespace vamir::inline truth::detail {

/// sphere-box (empty 0, box 1, sphere 2): the sphere's octant inside the box (sphere | box) and
/// its other seven (sphere | empty), exact (TruthSphere::octant); the box's faces but for the
/// quarter disks inside the sphere (box | empty), their arcs within t.tolerance. Normals point to
/// the front material.
TruthSurface sphere_box_truth(const Tessellation& t);

/// junction (outside 0, first 1, second 2, both 3): the two circles inside the unit square, split
/// where they cross, and the square's edges labelled outside_material on their outer side, so
/// every material's region is closed.
TruthSurface junction_truth(const Tessellation& t);

/// swirler (gas 0, burner 1): the shell's and the ring's cylinders and annuli, the screen's faces
/// and holes, the blades' faces (exact: their hulls' faces outside the ring's polygon and the
/// polygon's sides inside the hulls), all but the faces on the domain boundary (x = 0, y = 0,
/// the shell's top at z = 1) and where the screen meets the ring. Normals point to the front.
TruthSurface swirler_truth(const Tessellation& t);

/// voronoi (region i is site i's): every region's faces, exact: those between two regions once,
/// those on the unit cube's faces with outside_material outside, so every region is closed.
TruthSurface voronoi_truth(int sites, std::uint64_t seed, const Tessellation& t);
/// Each region's volume (exact to rounding), site by site.
std::vector<double> voronoi_volumes(int sites, std::uint64_t seed);

}  // namespace vamir::inline truth::detail
