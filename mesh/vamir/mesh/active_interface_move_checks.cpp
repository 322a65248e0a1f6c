#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>

#include "vamir/mesh/detail/active_interface_state.h"
#include "vamir/mesh/intersection.h"

// The tests a candidate move of the active interface must pass (active_interface.h, "A move is
// rejected"): domain, edge extent, flips and quality, folds, crossings of nearby faces.

namespace vamir::mesh::detail {
namespace {

// Sheet faces on either side of an edge may not turn their normals further apart than this
// (cosine of 150 degrees), unless the move makes the edge less sharp.
constexpr double fold_cosine = -0.866;

void grow(Box& b, const Vec3& p) {
  b.lo.x = std::min(b.lo.x, p.x), b.hi.x = std::max(b.hi.x, p.x);
  b.lo.y = std::min(b.lo.y, p.y), b.hi.y = std::max(b.hi.y, p.y);
  b.lo.z = std::min(b.lo.z, p.z), b.hi.z = std::max(b.hi.z, p.z);
}

Box bounds_of(std::initializer_list<Vec3> points) {
  Box b{*points.begin(), *points.begin()};
  for (const Vec3& p : points) grow(b, p);
  return b;
}

bool overlap(const Box& x, const Box& y) {
  return x.lo.x <= y.hi.x && y.lo.x <= x.hi.x && x.lo.y <= y.hi.y && y.lo.y <= x.hi.y &&
         x.lo.z <= y.hi.z && y.lo.z <= x.hi.z;
}

double triangle_quality(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double area = 0.5 * norm(cross(b - a, c - a));
  const double edges = dot(b - a, b - a) + dot(c - b, c - b) + dot(a - c, a - c);
  return edges > 0 ? 4 * std::sqrt(3.0) * area / edges : 0;
}

// Whether the oriented normals x and y of two faces on an edge turn further apart than the fold
// limit after a move (x, y) than before (x0, y0): cos(x, y) < fold_cosine and cos(x, y) <
// cos(x0, y0), compared without square roots.
bool bent(const Vec3& x0, const Vec3& y0, const Vec3& x, const Vec3& y) {
  const double after = dot(x, y), lengths = dot(x, x) * dot(y, y);
  if (!(after < 0 && after * after > fold_cosine * fold_cosine * lengths)) return false;
  const double before = dot(x0, y0), lengths0 = dot(x0, x0) * dot(y0, y0);
  // A zero normal counts as cosine 1; otherwise after / sqrt(lengths) < before / sqrt(lengths0)
  // with after < 0.
  if (lengths0 == 0 || before >= 0) return true;
  return after * after * lengths0 > before * before * lengths;
}

}  // namespace

// `collapsing_onto`: in an edge collapse, the vertex v merges with; its faces with v vanish.
bool ActiveInterfaceState::face_stays_valid(std::uint32_t v, const Vec3& q,
                                            std::uint32_t collapsing_onto) const {
  const Vec3& p = mesh.points[v];
  for (const std::uint32_t f : topology.vertex_faces[v]) {
    if (has_vertex(mesh.faces[f], collapsing_onto, grid.dimension)) continue;
    const Opposite o = opposite(mesh.faces[f], v, grid.dimension);
    const Vec3& a = mesh.points[o.a];
    if (grid.dimension == 2) {
      if (dot(p - a, q - a) <= 0 || norm(q - a) < min_face_size) return false;
      continue;
    }
    const Vec3& b = mesh.points[o.b];
    const Vec3 n_old = cross(b - a, p - a), n_new = cross(b - a, q - a);
    if (dot(n_old, n_new) <= 0 || 0.5 * norm(n_new) < min_face_size) return false;
    const double quality = triangle_quality(a, b, q);
    if (quality < options.min_quality && quality < triangle_quality(a, b, p)) return false;
  }
  return true;
}

bool ActiveInterfaceState::stays_in_domain(std::uint32_t v, const Vec3& q) const {
  for (int a = 0; a < grid.dimension; ++a) {
    if (topology.held_axes[v] & (1u << a)) continue;
    if (!(q[a] > domain.lo[a] && q[a] < domain.hi[a])) return false;
  }
  return true;
}

bool ActiveInterfaceState::edges_stay_short(std::uint32_t v, const Vec3& q) const {
  for (const std::uint32_t u : topology.neighbours[v]) {
    const Vec3& w = mesh.points[u];
    if (std::abs(q.x - w.x) >= max_edge.x || std::abs(q.y - w.y) >= max_edge.y ||
        std::abs(q.z - w.z) >= max_edge.z)
      return false;
  }
  return true;
}

Box ActiveInterfaceState::face_box(const Face& g) const {
  Box b = bounds_of({mesh.points[g.vertex[0]], mesh.points[g.vertex[1]]});
  if (grid.dimension == 3) grow(b, mesh.points[g.vertex[2]]);
  return b;
}

// 3D: whether face g provably meets the swept tetrahedron T = (a, b, p, q) at most in the
// vertices they share: some plane of T has every vertex of g outside it or, for a shared vertex,
// on it. A fast exit before the exact tests (a face that meets neither T nor its new face
// cannot be crossed by the move); false for a flat T.
bool ActiveInterfaceState::separated(const Vec3& a, const Vec3& b, const Vec3& p, const Vec3& q,
                                     const Face& g, const SweptFace& o,
                                     std::uint32_t q_vertex) const {
  const std::array<Vec3, 4> t{a, b, p, q};
  constexpr int planes[4][4] = {{0, 1, 2, 3}, {0, 1, 3, 2}, {0, 2, 3, 1}, {1, 2, 3, 0}};
  const std::array<std::uint32_t, 3> shared_ids{o.a, o.b, q_vertex};
  for (const auto& plane : planes) {
    const Vec3 &x = t[plane[0]], &y = t[plane[1]], &z = t[plane[2]];
    const double inside = orient3d(x, y, z, t[plane[3]]);
    if (inside == 0) return false;
    bool all_outside = true;
    for (int k = 0; k < 3 && all_outside; ++k) {
      const double side = orient3d(x, y, z, mesh.points[g.vertex[k]]) * (inside > 0 ? 1 : -1);
      const bool shared = g.vertex[k] == shared_ids[0] || g.vertex[k] == shared_ids[1] ||
                          g.vertex[k] == shared_ids[2];
      all_outside = side < 0 || (side == 0 && shared);
    }
    if (all_outside) return true;
  }
  return false;
}

// 3D: whether moving v to q makes one of its faces cross face g or sweep over a vertex of g.
// `q_vertex` is the vertex at q in an edge collapse (no_vertex for a move): contacts there are
// shared-vertex contacts, not crossings.
bool ActiveInterfaceState::crosses_3d(std::uint32_t v, const Vec3& q, std::uint32_t q_vertex,
                                      const Face& g, const Box& gbox,
                                      const Scratch& scratch) const {
  const Vec3& p = mesh.points[v];
  const std::array<Vec3, 3> gp{mesh.points[g.vertex[0]], mesh.points[g.vertex[1]],
                               mesh.points[g.vertex[2]]};
  const bool shares_q = has_vertex(g, q_vertex, 3);
  if (!shares_q && overlap(bounds_of({p, q}), gbox) && segment_meets_triangle(p, q, gp))
    return true;
  for (const SweptFace& o : scratch.swept) {
    if (!overlap(o.box, gbox)) continue;
    const Vec3 &a = mesh.points[o.a], &b = mesh.points[o.b];
    if (separated(a, b, p, q, g, o, q_vertex)) continue;
    const bool shares_a = has_vertex(g, o.a, 3), shares_b = has_vertex(g, o.b, 3);
    const std::array<Vec3, 3> t{a, b, q};
    const int shared = int(shares_a) + int(shares_b) + int(shares_q);
    if (shared == 0) {
      if (segment_meets_triangle(a, q, gp) || segment_meets_triangle(b, q, gp)) return true;
      for (int k = 0; k < 3; ++k)
        if (segment_meets_triangle(gp[k], gp[(k + 1) % 3], t)) return true;
    } else if (shared == 1) {
      // The edge of t opposite the shared vertex (if it is new) against g, and the edge of g
      // opposite it against t.
      const std::uint32_t common = shares_a ? o.a : (shares_b ? o.b : q_vertex);
      if ((shares_a && segment_meets_triangle(b, q, gp)) ||
          (shares_b && segment_meets_triangle(a, q, gp)))
        return true;
      for (int k = 0; k < 3; ++k)
        if (g.vertex[k] != common && g.vertex[(k + 1) % 3] != common &&
            segment_meets_triangle(gp[k], gp[(k + 1) % 3], t))
          return true;
    }
    for (int k = 0; k < 3; ++k)
      if (g.vertex[k] != o.a && g.vertex[k] != o.b && g.vertex[k] != q_vertex &&
          point_in_tetrahedron(gp[k], a, b, p, q))
        return true;
  }
  return false;
}

// 2D: the same for segments.
bool ActiveInterfaceState::crosses_2d(std::uint32_t v, const Vec3& q, std::uint32_t q_vertex,
                                      const Face& g, const Box& gbox,
                                      const Scratch& scratch) const {
  const Vec3& p = mesh.points[v];
  const Vec3 &g0 = mesh.points[g.vertex[0]], &g1 = mesh.points[g.vertex[1]];
  const bool shares_q = has_vertex(g, q_vertex, 2);
  if (!shares_q && overlap(bounds_of({p, q}), gbox) && segments_meet_2d(p, q, g0, g1)) return true;
  for (const SweptFace& o : scratch.swept) {
    if (!overlap(o.box, gbox)) continue;
    const Vec3& a = mesh.points[o.a];
    if (!shares_q && !has_vertex(g, o.a, 2) && segments_meet_2d(a, q, g0, g1)) return true;
    for (int k = 0; k < 2; ++k)
      if (g.vertex[k] != o.a && g.vertex[k] != q_vertex &&
          point_in_triangle_2d(mesh.points[g.vertex[k]], a, p, q))
        return true;
  }
  return false;
}

bool ActiveInterfaceState::ring_swept_over(std::uint32_t v, const Vec3& q,
                                           const Scratch& scratch) const {
  const Vec3& p = mesh.points[v];
  for (const std::uint32_t u : topology.neighbours[v])
    for (const SweptFace& o : scratch.swept) {
      if (u == o.a || (grid.dimension == 3 && u == o.b)) continue;
      const Vec3& w = mesh.points[u];
      if (grid.dimension == 3 ? point_in_tetrahedron(w, mesh.points[o.a], mesh.points[o.b], p, q)
                              : point_in_triangle_2d(w, mesh.points[o.a], p, q))
        return true;
    }
  return false;
}

bool ActiveInterfaceState::crosses_nearby_faces(std::uint32_t v, const Vec3& q, Scratch& scratch,
                                                std::uint32_t q_vertex) const {
  const Vec3& p = mesh.points[v];
  scratch.swept.clear();
  Box box = bounds_of({p, q});
  for (const std::uint32_t f : topology.vertex_faces[v]) {
    const Opposite o = opposite(mesh.faces[f], v, grid.dimension);
    SweptFace s{o.a, o.b, o.v_is_head, bounds_of({p, q, mesh.points[o.a]})};
    if (grid.dimension == 3) grow(s.box, mesh.points[o.b]);
    grow(box, s.box.lo);
    grow(box, s.box.hi);
    scratch.swept.push_back(s);
  }
  // Inside a two-material sheet (3D) folds against the faces around the 1-ring are caught by
  // the dihedral test, so only faces that do not touch the 1-ring are tested for crossings.
  const bool sheet = grid.dimension == 3 && topology.role[v] == VertexRole::interface;
  if (sheet && folds(v, q, q_vertex, scratch)) return true;
  // v and its 1-ring carry this query's stamp, so a face is recognised by three lookups.
  auto& mark = scratch.ring_mark;
  if (mark.size() < mesh.points.size()) mark.resize(mesh.points.size(), 0);
  if (++scratch.stamp == 0) std::fill(mark.begin(), mark.end(), 0), scratch.stamp = 1;
  mark[v] = scratch.stamp;
  for (const std::uint32_t u : topology.neighbours[v]) mark[u] = scratch.stamp;
  const auto touches_ring = [&](const Face& g) {
    return mark[g.vertex[0]] == scratch.stamp || mark[g.vertex[1]] == scratch.stamp ||
           mark[g.vertex[2]] == scratch.stamp;
  };
  hash.query(box, scratch.candidates);
  for (const std::uint32_t g : scratch.candidates) {
    const Face& face = mesh.faces[g];
    // The face's vertex ids first: they reject most candidates (a sheet's own nearby faces)
    // before its points are read.
    if (has_vertex(face, v, grid.dimension) || (sheet && touches_ring(face)) ||
        (!dead_faces.empty() && dead_faces[g]))
      continue;
    const Box gbox = face_box(face);
    if (!overlap(gbox, box)) continue;
    if (grid.dimension == 3 ? crosses_3d(v, q, q_vertex, face, gbox, scratch)
                            : crosses_2d(v, q, q_vertex, face, gbox, scratch))
      return true;
  }
  return !sheet && ring_swept_over(v, q, scratch);
}

// The normal of face f with v at position pv, oriented towards the lower of its two materials,
// so that the faces of one sheet are oriented alike.
Vec3 ActiveInterfaceState::oriented_normal(std::uint32_t f, std::uint32_t v, const Vec3& pv) const {
  const Face& face = mesh.faces[f];
  const auto at = [&](int k) -> const Vec3& {
    return face.vertex[k] == v ? pv : mesh.points[face.vertex[k]];
  };
  const Vec3 n = cross(at(1) - at(0), at(2) - at(0));
  return face.front < face.back ? n : -n;
}

// 3D sheet vertex: whether moving v to q folds an edge of its fan (the faces on either side of
// a fan edge, or of an outer edge of the fan, would turn their oriented normals more than
// max_dihedral apart, and more than before). Faces through `skip` (a collapse) are ignored.
// Every edge at a sheet vertex joins two fan faces, found across it (face_across).
bool ActiveInterfaceState::folds(std::uint32_t v, const Vec3& q, std::uint32_t skip,
                                 Scratch& scratch) const {
  const Vec3& p = mesh.points[v];
  const auto fan = topology.vertex_faces[v];
  auto& before = scratch.normals_before;
  auto& after = scratch.normals_after;
  before.resize(fan.size());
  after.resize(fan.size());
  for (std::size_t i = 0; i < fan.size(); ++i) {
    before[i] = oriented_normal(fan[i], v, p);
    after[i] = oriented_normal(fan[i], v, q);
  }
  for (std::size_t i = 0; i < fan.size(); ++i) {
    const std::uint32_t f = fan[i];
    const Face& face = mesh.faces[f];
    if (has_vertex(face, skip, 3)) continue;
    const int k = face.vertex[0] == v ? 0 : (face.vertex[1] == v ? 1 : 2);
    const auto& across = topology.face_across[f];
    // The fan faces across (v, a) and (b, v), each pair once.
    for (const int edge : {k, (k + 2) % 3}) {
      const std::uint32_t g = across[edge];
      if (g == no_face || g <= f || has_vertex(mesh.faces[g], skip, 3)) continue;
      const std::size_t j = std::size_t(std::lower_bound(fan.begin(), fan.end(), g) - fan.begin());
      if (bent(before[i], before[j], after[i], after[j])) return true;
    }
    // The faces across the outer edge (a, b): one unless (a, b) is a junction edge.
    const auto outer_bent = [&](std::uint32_t g) {
      const Vec3 n = oriented_normal(g, v, p);
      return bent(before[i], n, after[i], n);
    };
    if (const std::uint32_t g = across[(k + 1) % 3]; g != no_face) {
      if (outer_bent(g)) return true;
      continue;
    }
    const Opposite o = opposite(face, v, 3);
    const auto fa = topology.vertex_faces[o.a], fb = topology.vertex_faces[o.b];
    for (const std::uint32_t g : fa)
      if (g != f && std::binary_search(fb.begin(), fb.end(), g) && outer_bent(g)) return true;
  }
  return false;
}

bool ActiveInterfaceState::acceptable(std::uint32_t v, const Vec3& q, Scratch& scratch) const {
  if (!stays_in_domain(v, q) || !edges_stay_short(v, q) || !face_stays_valid(v, q)) return false;
  if (topology.role[v] == VertexRole::boundary_patch) return true;
  return !crosses_nearby_faces(v, q, scratch);
}

}  // namespace vamir::mesh::detail
