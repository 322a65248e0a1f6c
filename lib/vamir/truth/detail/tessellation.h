#pragma once
// Internal to the truth: the pieces of the analytic cases' models as faces of a TruthSurface mesh.
// Planar pieces bounded by planes are exact (convex polygons cut by half-spaces, fanned into
// triangles). Curved pieces (cylinders, circles and the circular edges of flat pieces)
// are polygonal with their vertices pushed out so the chords straddle the curve: every point of
// the tessellation lies within `tolerance` of the model's surface and every point of the model
// within `tolerance` of the tessellation.
#include <vector>

#include "vamir/cases/polytope.h"
#include "vamir/reconstruction.h"

namespace vamir::inline truth::detail {

/// How finely pieces are cut (world units): curved ones within `tolerance` of the model; every
/// triangle's longest edge at most `longest` (halved until it is), so that none is a sliver,
/// which the distance's sampler would cut into the square of its length over the spacing.
struct Tessellation {
  double tolerance = 0;
  double longest = 0;
};

/// Convex polygon clipping (Sutherland-Hodgman): the part of `polygon` in `half_space`; the
/// vertex order (and so the orientation) is kept.
std::vector<Vec3> clip_polygon(const std::vector<Vec3>& polygon, const HalfSpace& half_space);

/// The face on the plane of `half_spaces[k]` of the convex polytope bounded by all of
/// `half_spaces`, counter-clockwise seen from the side its normal points to; empty when the
/// polytope does not reach the plane. The polytope must lie within distance `extent` of
/// `centre`.
std::vector<Vec3> polytope_face(const std::vector<HalfSpace>& half_spaces, std::size_t k,
                                const Vec3& centre, double extent);

/// Appends a convex (or star-shaped from its first vertex) polygon as a fan of triangles, its
/// normal by the right-hand rule of the vertex order, `front` on that side.
void add_polygon(Reconstruction& mesh, const std::vector<Vec3>& polygon, const Tessellation& t,
                 MaterialId front, MaterialId back);

/// The number of equal chords that tessellate an arc of `angle` radians and radius `radius` with
/// the vertices at straddle_radius, so that the chords stay within `tolerance` of the arc.
int arc_steps(double radius, double angle, double tolerance);
/// The radius of the vertices of chords of `step` radians whose middles lie as far inside the
/// circle of `radius` as the vertices lie outside it: 2 r / (1 + cos(step / 2)).
double straddle_radius(double radius, double step);

/// Appends the points centre + R (cos phi, sin phi, 0), phi from `from` to `to` in `steps` equal
/// steps (steps + 1 points), R = straddle_radius(radius, |to - from| / steps).
void append_arc(std::vector<Vec3>& points, const Vec3& centre, double radius, double from,
                double to, int steps);

/// The cylinder about the vertical line through `axis` (its z ignored) of `radius`, azimuths
/// [phi0, phi1] and heights [z0, z1], within t.tolerance, in quads as tall as they are wide or
/// t.longest / 2; `front` outside.
struct CylinderPatch {
  Vec3 axis;
  double radius = 0, phi0 = 0, phi1 = 0, z0 = 0, z1 = 0;
};
void add_cylinder(Reconstruction& mesh, const CylinderPatch& patch, const Tessellation& t,
                  MaterialId front, MaterialId back);

/// The horizontal annular sector r in [inner, outer], azimuths [phi0, phi1] about the z axis at
/// height z, within t.tolerance at both circles, in rings as wide as their quads or t.longest / 2;
/// `front` above (+z).
struct AnnulusPatch {
  double z = 0, inner = 0, outer = 0, phi0 = 0, phi1 = 0;
};
void add_annulus(Reconstruction& mesh, const AnnulusPatch& patch, const Tessellation& t,
                 MaterialId front, MaterialId back);

/// A horizontal convex polygon (counter-clockwise seen from above) minus the disk of `radius`
/// about `hole` inside it, stitched between the polygon and the hole's circle (within
/// t.tolerance) around the hole's centre; `front` above.
void add_polygon_minus_disk(Reconstruction& mesh, const std::vector<Vec3>& polygon,
                            const Vec3& hole, double radius, const Tessellation& t,
                            MaterialId front, MaterialId back);

}  // namespace vamir::inline truth::detail
