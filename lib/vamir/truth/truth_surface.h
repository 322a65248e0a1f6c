#pragma once
// The true interfaces a reconstruction is measured against: the surfaces the fractions came from,
// each piece labelled with the two materials it separates, as a reconstruction's faces are.
#include <array>
#include <cstdint>
#include <vector>

#include "vamir/fractions.h"
#include "vamir/reconstruction.h"

namespace vamir::inline truth {

/// A sphere (3D) or a circle in the plane z = 0 (2D) of the model, separating `inside` from
/// `outside`, or the part of it on one side of the axis planes through its centre: on axis a the
/// points p with octant[a] (p[a] - centre[a]) >= 0 when octant[a] is +1 or -1, all when 0 (an
/// octant of a sphere, a quadrant of a circle, halves and quarters). World units.
struct TruthSphere {
  Vec3 centre;
  double radius = 0;
  MaterialId inside = 0;
  MaterialId outside = 0;
  std::array<int, 3> octant{0, 0, 0};
};

/// The distance from `p` to the sphere's piece, exact: | |p - c| - r | where the ray from the
/// centre through p meets the piece, else the distance to the nearest of its edges (arcs of great
/// circles in the axis planes), on which the nearest point then lies.
double sphere_distance(const TruthSphere& sphere, const Vec3& p);

/// Triangles (3D) or segments (2D) in `mesh` (their front and back name the materials they
/// separate; orientation does not matter) and spheres whose distance is closed form. Faces with
/// outside_material or the same material on both sides separate nothing and are ignored.
struct TruthSurface {
  int dimension = 3;
  Reconstruction mesh;
  std::vector<TruthSphere> spheres;
};

/// The unordered pair of materials a face separates, lower id first: the key the distances are
/// grouped by.
struct MaterialPair {
  MaterialId first = 0;
  MaterialId second = 0;
  friend constexpr auto operator<=>(const MaterialPair&, const MaterialPair&) = default;
};

/// The pair of a face's front and back; nullopt-like {-1, -1} when the face separates nothing
/// (outside_material on a side, or the same material on both).
constexpr MaterialPair face_pair(MaterialId front, MaterialId back) {
  if (front == back || front == outside_material || back == outside_material)
    return {outside_material, outside_material};
  return front < back ? MaterialPair{front, back} : MaterialPair{back, front};
}

}  // namespace vamir::inline truth
