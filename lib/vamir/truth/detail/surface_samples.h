#pragma once
// Internal to the truth: deterministic, area-weighted sample points on faces and spheres, the
// quadrature behind the mean, percentile and maximum distances.
#include <vector>

#include "vamir/truth/detail/face_tree.h"
#include "vamir/truth/truth_surface.h"

namespace vamir::inline truth::detail {

/// Sample points and their weights (area in 3D, length in 2D; world units); the weights of one
/// face's samples add up to its measure.
struct Samples {
  std::vector<Vec3> points;
  std::vector<double> weights;
};

/// Appends the samples of every face, in face order, at spacing `spacing` (world units). A
/// triangle is split into m^2 similar triangles, m = ceil(longest edge / spacing), sampled at
/// their centroids with their areas as weights (the midpoint rule, which handles the kinks of
/// |distance| where two surfaces cross better than the corners' trapezoid rule: at 8 samples per
/// cell a PLIC sphere's figures move by under 1% when doubled, the trapezoid rule's by 4%), plus
/// the face's three corners with weight 0, where the distance from a flat face to a convex surface
/// peaks, for the maximum. A segment is split into m equal pieces the same way.
void sample_faces(const std::vector<TreeFace>& faces, double spacing, Samples& out);

/// Appends the samples of a sphere (3D) or circle (2D, in z = 0) at spacing about `spacing`.
/// A sphere: Archimedes' equal-area map, n_z = ceil(2 r / spacing) bands of equal height times
/// n_phi = ceil(2 pi r / spacing) equal sectors, each sampled at its centre with weight
/// 4 pi r^2 / (n_z n_phi). A circle: ceil(2 pi r / spacing) equal arcs sampled at their middles.
/// A piece of either (TruthSphere::octant) keeps the samples on its side, n_z rounded up to even
/// and the sector or arc count to a multiple of 4, so no cell of the map straddles its edges.
void sample_sphere(const TruthSphere& sphere, int dimension, double spacing, Samples& out);

}  // namespace vamir::inline truth::detail
