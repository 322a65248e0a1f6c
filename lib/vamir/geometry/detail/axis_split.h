#pragma once
// Internal to the geometry concern (clip.cpp, metric/region_volumes.cpp): small convex pieces
// (segments, polygons) split exactly along axis-aligned planes, and the slicing of any such piece
// into the cells of one grid axis (docs/ARCHITECTURE.md, "Exact geometry").
//
// The robustness rule, after Powell and Abel (2015, r3d): each split classifies every vertex once,
// by the exact comparison of its coordinate with the plane; a new point is made only on an edge
// whose ends lie strictly on opposite sides, it is shared by both halves and gets the plane's
// coordinate exactly. Hence the halves always tile the piece (their measures sum to the piece's to
// rounding), a piece touching a plane is never split into an empty sliver, and the later planes of
// the same axis see every half wholly on one side.
#include <algorithm>
#include <array>
#include <stdexcept>
#include <utility>

#include "vamir/grid.h"
#include "vamir/vec.h"

namespace vamir::inline geometry::detail {

/// Where a piece lies with respect to a plane.
enum class Side { below, above, both };

/// The point where segment a-b meets the plane x[axis] = c.
/// \pre a[axis] and b[axis] lie strictly on opposite sides of c.
inline Vec3 plane_point(const Vec3& a, const Vec3& b, int axis, double c) {
  const double t = (c - a[axis]) / (b[axis] - a[axis]);
  Vec3 p = a + (b - a) * t;
  p[axis] = c;
  return p;
}

/// A segment a -> b; its orientation is kept by splits.
struct Segment {
  Vec3 a, b;
};

inline std::pair<double, double> extent(const Segment& s, int axis) {
  return std::minmax(s.a[axis], s.b[axis]);
}

/// Splits `s` at x[axis] = c. Writes `below` and `above` only when the result is Side::both.
inline Side split(const Segment& s, int axis, double c, Segment& below, Segment& above) {
  const double a = s.a[axis], b = s.b[axis];
  if (a <= c && b <= c) return Side::below;
  if (a >= c && b >= c) return Side::above;
  const Vec3 p = plane_point(s.a, s.b, axis, c);
  if (a < c) {
    below = {s.a, p};
    above = {p, s.b};
  } else {
    below = {p, s.b};
    above = {s.a, p};
  }
  return Side::both;
}

/// A convex polygon (up to rounding) of at most `capacity` vertices in cyclic order. The storage is
/// left uninitialized on construction: pieces live on the stack in hot loops.
struct Polygon {
  static constexpr int capacity = 32;
  int size = 0;
  double point[capacity][3];

  Vec3 at(int i) const { return {point[i][0], point[i][1], point[i][2]}; }
  void push(const Vec3& p) {
    if (size == capacity)
      throw std::logic_error("vamir clipping: a polygon piece exceeded its fixed vertex capacity");
    point[size][0] = p.x;
    point[size][1] = p.y;
    point[size][2] = p.z;
    ++size;
  }
};

inline std::pair<double, double> extent(const Polygon& p, int axis) {
  double lo = p.point[0][axis], hi = lo;
  for (int i = 1; i < p.size; ++i) {
    lo = std::min(lo, p.point[i][axis]);
    hi = std::max(hi, p.point[i][axis]);
  }
  return {lo, hi};
}

/// Splits `p` at x[axis] = c (Sutherland-Hodgman on both sides at once; a vertex on the plane goes
/// to both halves). Writes `below` and `above` only when the result is Side::both.
inline Side split(const Polygon& p, int axis, double c, Polygon& below, Polygon& above) {
  bool any_below = false, any_above = false;
  for (int i = 0; i < p.size; ++i) {
    any_below |= p.point[i][axis] < c;
    any_above |= p.point[i][axis] > c;
  }
  if (!any_above) return Side::below;
  if (!any_below) return Side::above;
  below.size = above.size = 0;
  for (int i = 0; i < p.size; ++i) {
    const int j = i + 1 == p.size ? 0 : i + 1;
    const double da = p.point[i][axis] - c, db = p.point[j][axis] - c;
    const Vec3 a = p.at(i);
    if (da <= 0) below.push(a);
    if (da >= 0) above.push(a);
    if ((da < 0 && db > 0) || (da > 0 && db < 0)) {
      const Vec3 q = plane_point(a, p.at(j), axis, c);
      below.push(q);
      above.push(q);
    }
  }
  return Side::both;
}

/// The first and last cell along `axis` whose span overlaps [lo, hi] with positive length (a piece
/// ending exactly on a node does not reach the next cell). \pre lo <= hi, both within the grid.
inline std::pair<int, int> cell_span(const Grid& grid, int axis, double lo, double hi) {
  const auto& n = grid.nodes[axis];
  const int first = grid.locate(axis, lo);
  if (hi <= n[first + 1]) return {first, first};
  int last = grid.locate(axis, hi);
  if (last > first && n[last] >= hi) --last;
  return {first, last};
}

/// Calls visit(part, i) with the part of `piece` inside each cell i along `axis` that it overlaps;
/// parts outside the grid along this axis are dropped. The pieces' `extent` and `split` overloads
/// are found by argument-dependent lookup, so polyhedra (clip.cpp) slice the same way.
template <class Piece, class Visit>
void slice(const Grid& grid, int axis, const Piece& piece, Visit&& visit) {
  const auto& x = grid.nodes[axis];
  auto [lo, hi] = extent(piece, axis);
  if (!(hi > x.front() && lo < x.back())) return;
  Piece lower, spare[2];
  int free_slot = 0;
  const Piece* rest = &piece;
  // Keeps the part of *rest on the `keep` side of plane c; false when nothing is left there.
  auto trim = [&](double c, Side keep) {
    Piece& kept = spare[free_slot];
    const Side side = split(*rest, axis, c, lower, kept);
    if (side != Side::both) return side == keep;
    if (keep == Side::below) kept = lower;
    rest = &kept;
    free_slot ^= 1;
    return true;
  };
  if (lo < x.front() && !trim(x.front(), Side::above)) return;
  if (hi > x.back() && !trim(x.back(), Side::below)) return;
  const auto [first, last] = cell_span(grid, axis, std::max(lo, x.front()), std::min(hi, x.back()));
  for (int i = first; i < last; ++i) {
    Piece& upper = spare[free_slot];
    const Side side = split(*rest, axis, x[i + 1], lower, upper);
    if (side == Side::below) {
      visit(*rest, i);
      return;
    }
    if (side == Side::both) {
      visit(lower, i);
      rest = &upper;
      free_slot ^= 1;
    }
  }
  visit(*rest, last);
}

}  // namespace vamir::geometry::detail
