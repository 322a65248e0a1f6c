#pragma once
// Exact volumes of boxes clipped by half-spaces: the convex polytopes of the Voronoi and swirler
// cases. The representation and the clip follow r3d (Powell and Abel, J. Comput. Phys. 2015):
// every vertex has three neighbours, so a clip only inserts vertices on cut edges and links them
// around the new face; it is robust when vertices lie on the plane.
#include <array>
#include <span>
#include <vector>

#include "vamir/grid.h"
#include "vamir/vec.h"

namespace vamir::inline cases {

/// The closed half-space of points p with dot(normal, p) <= offset (world units; the normal need
/// not be unit length).
struct HalfSpace {
  Vec3 normal;
  double offset = 0;
};

/// A convex polytope, initially a box, cut down by successive half-spaces.
class ConvexPolytope {
 public:
  explicit ConvexPolytope(const Box& box);

  /// Keeps the part inside `half_space`.
  void clip(const HalfSpace& half_space);
  bool empty() const { return vertices_.empty(); }
  /// Volume in world units (exact to rounding: positions are kept relative to the box centre).
  double volume() const;
  /// The bounding box of the vertices. \pre !empty().
  Box bounds() const;

 private:
  struct Vertex {
    Vec3 position;                  ///< relative to origin_
    std::array<int, 3> neighbours;  ///< counter-clockwise seen from outside
  };
  Vec3 origin_;
  std::vector<Vertex> vertices_;
  std::vector<double> distances_;  // scratch of clip(), kept to avoid reallocation
};

/// Volume of the box cut by every half-space.
double clipped_box_volume(const Box& box, std::span<const HalfSpace> half_spaces);

}  // namespace vamir::cases
