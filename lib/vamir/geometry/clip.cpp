#include "vamir/geometry/clip.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <utility>

#include "vamir/geometry/detail/axis_split.h"

namespace vamir::inline geometry {
namespace {

using detail::Side;

// A convex polyhedron whose every vertex has three neighbours (Powell and Abel 2015): the form
// that clipping by planes keeps, whatever the degeneracies. The neighbours of a vertex are listed
// so that a face is walked by "arriving at w from v, go on to the neighbour after v in w's list";
// the walk then runs counter-clockwise seen from outside.
struct Polyhedron {
  static constexpr int capacity = 64;
  int size = 0;
  double point[capacity][3];  // left uninitialized on construction: pieces live on the stack
  std::uint8_t next[capacity][3];

  Vec3 at(int v) const { return {point[v][0], point[v][1], point[v][2]}; }
  void set(int v, const Vec3& p) {
    point[v][0] = p.x;
    point[v][1] = p.y;
    point[v][2] = p.z;
  }
  int slot_of(int v, int neighbour) const {
    for (int k = 0; k < 3; ++k)
      if (next[v][k] == neighbour) return k;
    throw std::logic_error("vamir clipping: a polyhedron piece lost its vertex links");
  }
};

// Marks a neighbour slot of a new vertex not linked yet.
constexpr std::uint8_t unlinked = 255;

[[noreturn]] void capacity_exceeded() {
  throw std::logic_error("vamir clipping: a polyhedron piece exceeded its fixed vertex capacity");
}

// The tetrahedron a, b, c, d with det(b - a, c - a, d - a) > 0 as a polyhedron.
Polyhedron positive_tetrahedron(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  Polyhedron t;
  t.size = 4;
  t.set(0, a);
  t.set(1, b);
  t.set(2, c);
  t.set(3, d);
  // The outward faces (0 2 1), (0 1 3), (0 3 2), (1 2 3) read off as successor lists.
  const std::uint8_t next[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {1, 0, 2}};
  for (int v = 0; v < 4; ++v)
    for (int k = 0; k < 3; ++k) t.next[v][k] = next[v][k];
  return t;
}

std::pair<double, double> extent(const Polyhedron& p, int axis) {
  double lo = p.point[0][axis], hi = lo;
  for (int v = 1; v < p.size; ++v) {
    lo = std::min(lo, p.point[v][axis]);
    hi = std::max(hi, p.point[v][axis]);
  }
  return {lo, hi};
}

// Gives the new vertices first_new.. of `h` (each linked so far only to its old neighbour, in
// slot 0) their two neighbours on the cut face: walking the face from (s -> old neighbour) over
// old vertices leads to the next new vertex of the cut face.
void link_cut_faces(Polyhedron& h, int first_new) {
  for (int s = first_new; s < h.size; ++s) {
    int previous = s, current = h.next[s][0];
    for (int steps = 0; current < first_new; ++steps) {
      if (steps > 3 * Polyhedron::capacity)
        throw std::logic_error("vamir clipping: a polyhedron face walk did not close");
      const int k = h.slot_of(current, previous);
      previous = current;
      current = h.next[current][k == 2 ? 0 : k + 1];
    }
    h.next[s][2] = std::uint8_t(current);
    h.next[current][1] = std::uint8_t(s);
  }
  for (int s = first_new; s < h.size; ++s)
    if (h.next[s][1] == unlinked)
      throw std::logic_error("vamir clipping: a polyhedron cut face did not close");
}

// Splits `p` at x[axis] = c into the parts at or below and above the plane (the rule of
// axis_split.h: a vertex on the plane stays with the part below, and only edges with ends strictly
// on opposite sides make new vertices, shared by both parts). Writes `below` and `above` only
// when the result is Side::both.
Side split(const Polyhedron& p, int axis, double c, Polyhedron& below, Polyhedron& above) {
  bool is_above[Polyhedron::capacity];
  std::uint8_t index[Polyhedron::capacity];
  int n_below = 0, n_above = 0;
  for (int v = 0; v < p.size; ++v) {
    is_above[v] = p.point[v][axis] > c;
    index[v] = std::uint8_t(is_above[v] ? n_above++ : n_below++);
  }
  if (n_above == 0) return Side::below;
  if (n_below == 0) return Side::above;
  for (int v = 0; v < p.size; ++v) {
    Polyhedron& half = is_above[v] ? above : below;
    const int i = index[v];
    for (int axis_k = 0; axis_k < 3; ++axis_k) half.point[i][axis_k] = p.point[v][axis_k];
    for (int k = 0; k < 3; ++k) half.next[i][k] = index[p.next[v][k]];
  }
  int made = 0;
  for (int v = 0; v < p.size; ++v) {
    if (is_above[v]) continue;
    for (int k = 0; k < 3; ++k) {
      const int w = p.next[v][k];
      if (!is_above[w]) continue;
      if (p.next[v][(k + 1) % 3] == w || p.next[v][(k + 2) % 3] == w)
        throw std::logic_error("vamir clipping: a polyhedron piece has a double edge");
      const int b = n_below + made, a = n_above + made;
      if (b >= Polyhedron::capacity || a >= Polyhedron::capacity) capacity_exceeded();
      ++made;
      const Vec3 q = detail::plane_point(p.at(v), p.at(w), axis, c);
      below.set(b, q);
      below.next[b][0] = index[v];
      below.next[b][1] = below.next[b][2] = unlinked;
      below.next[index[v]][k] = std::uint8_t(b);
      above.set(a, q);
      above.next[a][0] = index[w];
      above.next[a][1] = above.next[a][2] = unlinked;
      above.next[index[w]][p.slot_of(w, v)] = std::uint8_t(a);
    }
  }
  below.size = n_below + made;
  above.size = n_above + made;
  link_cut_faces(below, n_below);
  link_cut_faces(above, n_above);
  return Side::both;
}

// Volume by the divergence theorem: each face, walked once, fanned into triangles whose signed
// tetrahedra with a local origin (the first vertex, for precision) sum to the volume.
double volume(const Polyhedron& h) {
  std::uint8_t walked[Polyhedron::capacity] = {};
  const Vec3 origin = h.at(0);
  double sum = 0;
  for (int v = 0; v < h.size; ++v) {
    for (int k = 0; k < 3; ++k) {
      if (walked[v] & (1 << k)) continue;
      walked[v] |= std::uint8_t(1 << k);
      const Vec3 apex = h.at(v) - origin;
      int previous = v, current = h.next[v][k];
      Vec3 p1 = h.at(current) - origin;
      for (int steps = 0;; ++steps) {
        if (steps > 3 * Polyhedron::capacity)
          throw std::logic_error("vamir clipping: a polyhedron face walk did not close");
        const int j = h.slot_of(current, previous);
        const int out = j == 2 ? 0 : j + 1;
        walked[current] |= std::uint8_t(1 << out);
        const int following = h.next[current][out];
        if (following == v) break;
        const Vec3 p2 = h.at(following) - origin;
        sum += dot(apex, cross(p1, p2));
        previous = current;
        current = following;
        p1 = p2;
      }
    }
  }
  return sum / 6;
}

double signed_area(const detail::Polygon& p) {
  const Vec3 origin = p.at(0);
  double sum = 0;
  for (int i = 1; i + 1 < p.size; ++i) {
    const Vec3 a = p.at(i) - origin, b = p.at(i + 1) - origin;
    sum += a.x * b.y - a.y * b.x;
  }
  return sum / 2;
}

// The single cell holding the whole box [lo, hi] (axes 0..dimension-1), or -1 when the box spans
// several cells or leaves the grid.
template <int Dimension>
CellIndex single_cell(const Grid& grid, const Vec3& lo, const Vec3& hi) {
  CellCoord cell{0, 0, 0};
  for (int axis = 0; axis < Dimension; ++axis) {
    const auto& x = grid.nodes[axis];
    if (lo[axis] < x.front() || hi[axis] > x.back()) return -1;
    const auto [first, last] = detail::cell_span(grid, axis, lo[axis], hi[axis]);
    if (first != last) return -1;
    cell[axis] = first;
  }
  return grid.index(cell);
}

}  // namespace

void clip_tetrahedron(const Grid& grid, const std::array<Vec3, 4>& tet, CellVolumeVisitor visit) {
  const double det = dot(tet[1] - tet[0], cross(tet[2] - tet[0], tet[3] - tet[0]));
  if (!(det > 0 || det < 0)) return;  // degenerate (or not finite): no volume anywhere
  Vec3 lo = tet[0], hi = tet[0];
  for (const Vec3& p : tet)
    for (int axis = 0; axis < 3; ++axis) {
      lo[axis] = std::min(lo[axis], p[axis]);
      hi[axis] = std::max(hi[axis], p[axis]);
    }
  if (const CellIndex cell = single_cell<3>(grid, lo, hi); cell >= 0) {
    visit(cell, det / 6);
    return;
  }
  // Clip the positively oriented copy and carry the sign.
  const double sign = det > 0 ? 1 : -1;
  const Polyhedron whole = det > 0 ? positive_tetrahedron(tet[0], tet[1], tet[2], tet[3])
                                   : positive_tetrahedron(tet[0], tet[2], tet[1], tet[3]);
  detail::slice(grid, 0, whole, [&](const Polyhedron& slab, int i) {
    detail::slice(grid, 1, slab, [&](const Polyhedron& row, int j) {
      detail::slice(grid, 2, row, [&](const Polyhedron& part, int k) {
        const double v = volume(part);
        if (v != 0) visit(grid.index({i, j, k}), sign * v);
      });
    });
  });
}

void clip_triangle(const Grid& grid, const std::array<Vec3, 3>& tri, CellVolumeVisitor visit) {
  const Vec3 a{tri[0].x, tri[0].y, 0}, b{tri[1].x, tri[1].y, 0}, c{tri[2].x, tri[2].y, 0};
  const Vec3 ab = b - a, ac = c - a;
  const double area = (ab.x * ac.y - ab.y * ac.x) / 2;
  if (!(area > 0 || area < 0)) return;
  const Vec3 lo{std::min({a.x, b.x, c.x}), std::min({a.y, b.y, c.y}), 0};
  const Vec3 hi{std::max({a.x, b.x, c.x}), std::max({a.y, b.y, c.y}), 0};
  if (const CellIndex cell = single_cell<2>(grid, lo, hi); cell >= 0) {
    visit(cell, area);
    return;
  }
  detail::Polygon whole;
  whole.push(a);
  whole.push(b);
  whole.push(c);
  detail::slice(grid, 0, whole, [&](const detail::Polygon& column, int i) {
    detail::slice(grid, 1, column, [&](const detail::Polygon& part, int j) {
      const double v = signed_area(part);
      if (v != 0) visit(grid.index({i, j, 0}), v);
    });
  });
}

}  // namespace vamir::geometry
