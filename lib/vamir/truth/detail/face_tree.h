#pragma once
// Internal to the truth: a bounding-volume hierarchy over triangles (3D) or segments (2D), the
// spatial index behind the distance queries (one build per material pair, then many queries).
#include <array>
#include <cstdint>
#include <vector>

#include "vamir/vec.h"

namespace vamir::inline truth::detail {

/// A triangle, or a segment when c == b.
struct TreeFace {
  Vec3 a, b, c;
};

/// The distance from a point to the nearest of a fixed set of faces. Build: O(n log n), median
/// splits along the longest axis of the faces' centroids, leaves of up to four faces. Query:
/// depth-first, nearer child first, subtrees pruned by their box's distance; the answer is the
/// exact minimum (to rounding), so it does not depend on the traversal order.
class FaceTree {
 public:
  explicit FaceTree(std::vector<TreeFace> faces);

  bool empty() const { return faces_.empty(); }
  /// The distance (world units) from `p` to the nearest face; +infinity when there are none.
  double distance(const Vec3& p) const;

 private:
  struct Node {
    Vec3 lo, hi;
    std::uint32_t first = 0;  ///< leaf: first face; inner: the second child (the first is next)
    std::uint32_t count = 0;  ///< faces in a leaf; 0 for an inner node
  };
  std::uint32_t build(std::uint32_t begin, std::uint32_t end);

  std::vector<TreeFace> faces_;
  std::vector<Node> nodes_;
};

/// The distance from `p` to the triangle (a, b, c), or to the segment (a, b) when c == b.
double face_distance(const Vec3& p, const TreeFace& f);

}  // namespace vamir::inline truth::detail
