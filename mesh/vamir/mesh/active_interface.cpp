#include "vamir/mesh/active_interface.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cassert>
#include <cmath>
#include <iterator>
#include <string>
#include <tuple>

#include "vamir/geometry/clip.h"
#include "vamir/error.h"
#include "vamir/fractions.h"
#include "vamir/mesh/interface_mesh.h"
#include "vamir/mesh/intersection.h"
#include "vamir/mesh/spatial_hash.h"
#include "vamir/mesh/subdivision.h"
#include "vamir/strategy/annealing.h"

namespace vamir::mesh {
namespace {

// Fractions of the smallest cell width along each axis (edges) or over all axes (steps): the
// parallel invariant, see the header.
constexpr double edge_extent_limit = 0.9;
constexpr double subdivision_extent = 0.85;
// Coarsening makes edges of at most this many smallest cell widths (below subdivision_extent, so
// that a collapse is never undone by a split).
constexpr double coarsening_edge_limit = 0.7;
constexpr double step_limit = 0.1;
constexpr double hash_bin_size = 0.5;
constexpr double snap_tolerance = 1e-9;
constexpr int move_attempts = 3;
// Cap on the smoothing sweeps before the volume force starts (ActiveInterfaceOptions).
constexpr int max_smoothing_sweeps = 30;
// Moves shorter than this many mean cell widths are not made (converged or flat regions).
constexpr double negligible_step = 1e-12;
constexpr std::uint32_t no_vertex = ~std::uint32_t(0);
// Sheet faces on either side of an edge may not turn their normals further apart than this
// (cosine of 150 degrees), unless the move makes the edge less sharp.
constexpr double fold_cosine = -0.866;
// Domain-boundary vertices this many rings away from any interface are not updated (see
// movable_vertices): the rings in between give a boundary junction room to move.
constexpr int idle_rings = 2;

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// A counter-based stream: the i-th draw depends only on (seed, sweep, vertex, i).
class RandomStream {
 public:
  RandomStream(std::uint64_t seed, std::uint64_t sweep, std::uint64_t vertex)
      : key_(splitmix64(splitmix64(splitmix64(seed) ^ sweep) ^ vertex)) {}
  std::uint64_t next() { return splitmix64(key_ + 0x632be59bd9b4e019ULL * ++counter_); }

 private:
  std::uint64_t key_;
  std::uint64_t counter_ = 0;
};

using CellVolumes = std::vector<MaterialFraction>;  // sorted by material; .fraction = volume

void add_volume(CellVolumes& cell, MaterialId m, double v) {
  auto it =
      std::lower_bound(cell.begin(), cell.end(), m,
                       [](const MaterialFraction& e, MaterialId x) { return e.material < x; });
  if (it != cell.end() && it->material == m)
    it->fraction += v;
  else
    cell.insert(it, {m, v});
}

double volume_of(const CellVolumes& cell, MaterialId m) {
  for (const auto& e : cell)
    if (e.material == m) return e.fraction;
  return 0;
}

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

// One face of the moving vertex: its other vertices (see Opposite) and the box of its sweep.
struct SweptFace {
  std::uint32_t a = 0, b = 0;
  bool v_is_head = false;
  Box box;
};

struct Scratch {
  std::vector<std::uint32_t> candidates;
  std::vector<MaterialId> materials;
  std::vector<SweptFace> swept;
  std::vector<Vec3> normals_before, normals_after;  // the fold test's fan normals
  std::vector<std::uint32_t> ring_mark;  // per vertex: the stamp of the last query it was in
  std::uint32_t stamp = 0;
};

// The vertices of `face` other than v, in the order that keeps the face's orientation:
// 3D (a, b) with (a, b, v) a rotation of the face; 2D the other end and whether v is the head.
struct Opposite {
  std::uint32_t a = 0, b = 0;
  bool v_is_head = false;  // 2D: the segment is a -> v
};

Opposite opposite(const Face& f, std::uint32_t v, int dimension) {
  if (dimension == 2)
    return f.vertex[1] == v ? Opposite{f.vertex[0], 0, true} : Opposite{f.vertex[1], 0, false};
  const int k = f.vertex[0] == v ? 0 : (f.vertex[1] == v ? 1 : 2);
  return {f.vertex[(k + 1) % 3], f.vertex[(k + 2) % 3], false};
}

bool has_vertex(const Face& f, std::uint32_t v, int dimension) {
  return f.vertex[0] == v || f.vertex[1] == v || (dimension == 3 && f.vertex[2] == v);
}

}  // namespace

struct ActiveInterface::State {
  const Problem& problem;
  const Grid& grid;
  ActiveInterfaceOptions options;
  Reconstruction mesh;
  InterfaceMesh topology;
  std::vector<std::uint32_t> movable;                  // ascending (see movable_vertices)
  bool topology_current = false;                       // topology and movable describe the mesh
  tbb::enumerable_thread_specific<Scratch> scratches;  // kept across sweeps: no reallocation
  FaceHash hash;
  std::vector<CellVolumes> volumes;
  std::vector<CellIndex> mixed_cells;
  Box domain;
  Vec3 max_edge, split_extent;
  double max_step = 0;    // the longest move, world units, in every direction
  double cell_width = 1;  // mean cell size, world units
  double min_face_size = 0;
  double max_face_size = 0;   // tau in world units
  double smallest_width = 1;  // the smallest cell width over all axes, world units
  int sweeps = 0;
  std::vector<char> dead_faces;  // during coarsening: faces a collapse removed

  State(const Problem& p, Reconstruction seed_mesh, const ActiveInterfaceOptions& o)
      : problem(p),
        grid(p.grid),
        options(o),
        mesh(std::move(seed_mesh)),
        hash(p.grid.bounds(), smallest_widths(p.grid) * hash_bin_size, p.grid.dimension,
             8 * p.grid.cell_count()) {
    domain = grid.bounds();
    const Vec3 h_min = smallest_widths(grid);
    max_edge = h_min * edge_extent_limit;
    split_extent = h_min * subdivision_extent;
    if (grid.dimension == 2) max_edge.z = split_extent.z = 1e300;
    cell_width = std::pow(grid.domain_volume() / double(grid.cell_count()), 1.0 / grid.dimension);
    smallest_width = std::min(h_min.x, h_min.y);
    if (grid.dimension == 3) smallest_width = std::min(smallest_width, h_min.z);
    max_step = step_limit * smallest_width;
    max_face_size = options.tau * (grid.dimension == 3 ? cell_width * cell_width : cell_width);
    min_face_size =
        options.min_face_size * (grid.dimension == 3 ? cell_width * cell_width : cell_width);
    snap_to_domain(
        mesh, domain,
        snap_tolerance * std::min({h_min.x, h_min.y, grid.dimension == 3 ? h_min.z : h_min.x}));
    subdivide_mesh();
    update_topology();
    initialize_volumes();
    for (CellIndex c = 0; c < grid.cell_count(); ++c)
      if (is_mixed(problem.fractions.cell(c))) mixed_cells.push_back(c);
  }

  static Vec3 smallest_widths(const Grid& g) {
    Vec3 h{1e300, 1e300, 1e300};
    for (int a = 0; a < 3; ++a)
      for (std::size_t i = 0; i + 1 < g.nodes[a].size(); ++i)
        h[a] = std::min(h[a], g.width(a, int(i)));
    return h;
  }

  int subdivide_mesh() {
    SubdivisionOptions s;
    s.max_face_size = max_face_size;
    s.max_edge_extent = split_extent;
    const int splits = vamir::mesh::subdivide(mesh, s);
    topology_current = topology_current && splits == 0;
    return splits;
  }

  // The connectivity is rebuilt when it is next needed, so that a coarsening pass followed by a
  // subdivision pass costs one rebuild.
  void update_topology() {
    if (topology_current) return;
    topology = interface_mesh(mesh, domain);
    movable = movable_vertices();
    topology_current = true;
  }

  // The vertices a sweep updates: those within idle_rings rings of a vertex on an interface face
  // or between faces of different materials, unless fixed. The rest lie in the domain boundary
  // inside one material, where a move sweeps no volume and only reshapes faces in the plane.
  std::vector<std::uint32_t> movable_vertices() const {
    const std::size_t count = mesh.points.size();
    std::vector<char> near(count, 0);
    std::vector<std::uint32_t> front;
    for (std::uint32_t v = 0; v < count; ++v) {
      MaterialId first = -1;
      bool source = false;
      for (const std::uint32_t f : topology.vertex_faces[v]) {
        const Face& face = mesh.faces[f];
        const MaterialId inside = face.front >= 0 ? face.front : face.back;
        source = source || (face.front >= 0 && face.back >= 0) || (first >= 0 && inside != first);
        first = inside;
      }
      if (source) near[v] = 1, front.push_back(v);
    }
    for (int ring = 0; ring < idle_rings; ++ring) {
      std::vector<std::uint32_t> next;
      for (const std::uint32_t v : front)
        for (const std::uint32_t u : topology.neighbours[v])
          if (!near[u]) near[u] = 1, next.push_back(u);
      front = std::move(next);
    }
    std::vector<std::uint32_t> result;
    for (std::uint32_t v = 0; v < count; ++v)
      if (near[v] && topology.held_axes[v] != 7) result.push_back(v);
    return result;
  }

  void initialize_volumes() {
    const RegionVolumes initial = region_volumes(grid, mesh);
    volumes.assign(std::size_t(grid.cell_count()), {});
    for (CellIndex c = 0; c < grid.cell_count(); ++c) {
      const auto entries = initial.cell(c);
      volumes[c].assign(entries.begin(), entries.end());
    }
  }

  CellCoord cell_holding(const Vec3& p) const {
    return {grid.locate(0, p.x), grid.locate(1, p.y),
            grid.dimension == 3 ? grid.locate(2, p.z) : 0};
  }

  double fraction_error(CellIndex c, MaterialId m) const {
    return volume_of(volumes[c], m) / grid.cell_volume(c) - problem.fractions.of(c, m);
  }

  double error() const {
    double sum = 0;
    for (const CellIndex c : mixed_cells) {
      double worst = 0;
      for (const auto& e : volumes[c])
        worst = std::max(worst, std::abs(fraction_error(c, e.material)));
      for (const auto& g : problem.fractions.cell(c))
        worst = std::max(worst, std::abs(fraction_error(c, g.material)));
      sum += worst;
    }
    return mixed_cells.empty() ? 0 : sum / double(mixed_cells.size());
  }

  Vec3 unit_normal(const Face& f) const {
    const Vec3& p0 = mesh.points[f.vertex[0]];
    const Vec3& p1 = mesh.points[f.vertex[1]];
    Vec3 n = grid.dimension == 3 ? cross(p1 - p0, mesh.points[f.vertex[2]] - p0)
                                 : Vec3{p1.y - p0.y, p0.x - p1.x, 0};
    const double l = norm(n);
    return l > 0 ? n * (1 / l) : Vec3{};
  }

  // F_int = d - p over the smoothing neighbours (section 5).
  Vec3 internal_force(std::uint32_t v) const {
    const auto ring = topology.smoothing[v];
    if (ring.empty()) return {};
    Vec3 d;
    for (const std::uint32_t u : ring) d += mesh.points[u];
    return d * (1.0 / double(ring.size())) - mesh.points[v];
  }

  // F_ext(A) = eps(c, A) (mean unit normal into A) with each component scaled by c's width along
  // its axis, world units (see the header).
  Vec3 external_force(std::uint32_t v, MaterialId material, CellIndex c) const {
    Vec3 n;
    int count = 0;
    for (const std::uint32_t f : topology.vertex_faces[v]) {
      const Face& face = mesh.faces[f];
      if (face.front == face.back) continue;
      if (face.front == material) n += unit_normal(face), ++count;
      if (face.back == material) n -= unit_normal(face), ++count;
    }
    if (count == 0) return {};
    const CellCoord cell = grid.coord(c);
    const double scale = fraction_error(c, material) / double(count);
    Vec3 force;
    for (int a = 0; a < grid.dimension; ++a) force[a] = n[a] * grid.width(a, cell[a]) * scale;
    return force;
  }

  // `collapsing_onto`: in an edge collapse, the vertex v merges with; its faces with v vanish.
  bool face_stays_valid(std::uint32_t v, const Vec3& q,
                        std::uint32_t collapsing_onto = no_vertex) const {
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

  bool stays_in_domain(std::uint32_t v, const Vec3& q) const {
    for (int a = 0; a < grid.dimension; ++a) {
      if (topology.held_axes[v] & (1u << a)) continue;
      if (!(q[a] > domain.lo[a] && q[a] < domain.hi[a])) return false;
    }
    return true;
  }

  bool edges_stay_short(std::uint32_t v, const Vec3& q) const {
    for (const std::uint32_t u : topology.neighbours[v]) {
      const Vec3& w = mesh.points[u];
      if (std::abs(q.x - w.x) >= max_edge.x || std::abs(q.y - w.y) >= max_edge.y ||
          std::abs(q.z - w.z) >= max_edge.z)
        return false;
    }
    return true;
  }

  Box face_box(const Face& g) const {
    Box b = bounds_of({mesh.points[g.vertex[0]], mesh.points[g.vertex[1]]});
    if (grid.dimension == 3) grow(b, mesh.points[g.vertex[2]]);
    return b;
  }

  // 3D: whether face g provably meets the swept tetrahedron T = (a, b, p, q) at most in the
  // vertices they share: some plane of T has every vertex of g outside it or, for a shared vertex,
  // on it. A fast exit before the exact tests (a face that meets neither T nor its new face
  // cannot be crossed by the move); false for a flat T.
  bool separated(const Vec3& a, const Vec3& b, const Vec3& p, const Vec3& q, const Face& g,
                 const SweptFace& o, std::uint32_t q_vertex) const {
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
  bool crosses_3d(std::uint32_t v, const Vec3& q, std::uint32_t q_vertex, const Face& g,
                  const Box& gbox, const Scratch& scratch) const {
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
  bool crosses_2d(std::uint32_t v, const Vec3& q, std::uint32_t q_vertex, const Face& g,
                  const Box& gbox, const Scratch& scratch) const {
    const Vec3& p = mesh.points[v];
    const Vec3 &g0 = mesh.points[g.vertex[0]], &g1 = mesh.points[g.vertex[1]];
    const bool shares_q = has_vertex(g, q_vertex, 2);
    if (!shares_q && overlap(bounds_of({p, q}), gbox) && segments_meet_2d(p, q, g0, g1))
      return true;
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

  bool ring_swept_over(std::uint32_t v, const Vec3& q, const Scratch& scratch) const {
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

  bool crosses_nearby_faces(std::uint32_t v, const Vec3& q, Scratch& scratch,
                            std::uint32_t q_vertex = no_vertex) const {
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
  Vec3 oriented_normal(std::uint32_t f, std::uint32_t v, const Vec3& pv) const {
    const Face& face = mesh.faces[f];
    const auto at = [&](int k) -> const Vec3& {
      return face.vertex[k] == v ? pv : mesh.points[face.vertex[k]];
    };
    const Vec3 n = cross(at(1) - at(0), at(2) - at(0));
    return face.front < face.back ? n : -n;
  }

  // Whether the oriented normals x and y of two faces on an edge turn further apart than the fold
  // limit after a move (x, y) than before (x0, y0): cos(x, y) < fold_cosine and cos(x, y) <
  // cos(x0, y0), compared without square roots.
  static bool bent(const Vec3& x0, const Vec3& y0, const Vec3& x, const Vec3& y) {
    const double after = dot(x, y), lengths = dot(x, x) * dot(y, y);
    if (!(after < 0 && after * after > fold_cosine * fold_cosine * lengths)) return false;
    const double before = dot(x0, y0), lengths0 = dot(x0, x0) * dot(y0, y0);
    // A zero normal counts as cosine 1; otherwise after / sqrt(lengths) < before / sqrt(lengths0)
    // with after < 0.
    if (lengths0 == 0 || before >= 0) return true;
    return after * after * lengths0 > before * before * lengths;
  }

  // 3D sheet vertex: whether moving v to q folds an edge of its fan (the faces on either side of
  // a fan edge, or of an outer edge of the fan, would turn their oriented normals more than
  // max_dihedral apart, and more than before). Faces through `skip` (a collapse) are ignored.
  // Every edge at a sheet vertex joins two fan faces, found across it (face_across).
  bool folds(std::uint32_t v, const Vec3& q, std::uint32_t skip, Scratch& scratch) const {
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
        const std::size_t j =
            std::size_t(std::lower_bound(fan.begin(), fan.end(), g) - fan.begin());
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

  bool acceptable(std::uint32_t v, const Vec3& q, Scratch& scratch) const {
    if (!stays_in_domain(v, q) || !edges_stay_short(v, q) || !face_stays_valid(v, q)) return false;
    if (topology.role[v] == VertexRole::boundary_patch) return true;
    return !crosses_nearby_faces(v, q, scratch);
  }

  // Moves v to q and updates the volumes of the cells its faces sweep (section 5, Fig. 5c).
  void apply(std::uint32_t v, const Vec3& q, const CellCoord& block) {
    const Vec3 p = mesh.points[v];
    if (topology.role[v] != VertexRole::boundary_patch) {
      for (const std::uint32_t f : topology.vertex_faces[v]) {
        const Face& face = mesh.faces[f];
        const Opposite o = opposite(face, v, grid.dimension);
        const auto visit = [&](CellIndex c, double volume) {
          assert(within_block_neighbourhood(c, block));
          if (face.back >= 0) add_volume(volumes[c], face.back, volume);
          if (face.front >= 0) add_volume(volumes[c], face.front, -volume);
        };
        if (grid.dimension == 3) {
          clip_tetrahedron(grid, {mesh.points[o.a], mesh.points[o.b], p, q}, visit);
        } else {
          const Vec3& a = mesh.points[o.a];
          clip_triangle(grid,
                        o.v_is_head ? std::array<Vec3, 3>{a, q, p} : std::array<Vec3, 3>{p, q, a},
                        visit);
        }
      }
    }
    mesh.points[v] = q;
  }

  bool within_block_neighbourhood(CellIndex c, const CellCoord& block) const {
    const CellCoord cell = grid.coord(c);
    for (int a = 0; a < grid.dimension; ++a)
      if (cell[a] < 2 * block[a] - 1 || cell[a] > 2 * block[a] + 2) return false;
    return true;
  }

  // One update of control point v (section 5): a random material, F, p' = p + F.
  bool update_vertex(std::uint32_t v, RandomStream& random, double alpha, double beta,
                     const CellCoord& block, Scratch& scratch) {
    auto& materials = scratch.materials;
    materials.clear();
    for (const std::uint32_t f : topology.vertex_faces[v]) {
      if (mesh.faces[f].front >= 0) materials.push_back(mesh.faces[f].front);
      if (mesh.faces[f].back >= 0) materials.push_back(mesh.faces[f].back);
    }
    std::sort(materials.begin(), materials.end());
    materials.erase(std::unique(materials.begin(), materials.end()), materials.end());
    if (materials.empty()) return false;
    const MaterialId chosen = materials[random.next() % materials.size()];

    const Vec3& p = mesh.points[v];
    const CellIndex c = grid.index(cell_holding(p));
    Vec3 force = alpha * internal_force(v) + beta * external_force(v, chosen, c);
    for (int a = 0; a < 3; ++a)
      if (topology.held_axes[v] & (1u << a)) force[a] = 0;
    // A length limit, not one per axis: capping each axis separately would let faces whose
    // normal lies along a wide axis outrun their neighbours on a grid of flat cells, and fold.
    if (const double length = norm(force); length > max_step) force *= max_step / length;
    if (norm(force) <= negligible_step * cell_width) return false;
    for (int attempt = 0; attempt < move_attempts; ++attempt, force *= 0.5) {
      Vec3 q = p + force;
      for (int a = 0; a < 3; ++a)
        if (topology.held_axes[v] & (1u << a)) q[a] = p[a];
      if (acceptable(v, q, scratch)) {
        apply(v, q, block);
        return true;
      }
    }
    return false;
  }

  SweepStatistics sweep(double alpha, double beta) {
    update_topology();
    const Vec3 reach{max_step, max_step, grid.dimension == 3 ? max_step : 0};
    hash.build(mesh, reach, [](const Face& f) { return f.front >= 0 && f.back >= 0; });

    // Every vertex's block (of the cell holding it now), colour and random rank.
    const CellCoord cells = grid.cells();
    const CellCoord blocks{(cells[0] + 1) / 2, (cells[1] + 1) / 2, (cells[2] + 1) / 2};
    struct Item {
      std::uint64_t group;  // colour, then block index
      std::uint64_t rank;
      std::uint32_t vertex;
    };
    std::vector<Item> items(movable.size());
    tbb::parallel_for(std::size_t(0), movable.size(), [&](std::size_t i) {
      const std::uint32_t v = movable[i];
      const CellCoord c = cell_holding(mesh.points[v]);
      const CellCoord b{c[0] / 2, c[1] / 2, c[2] / 2};
      const std::uint64_t colour = (b[0] & 1) | ((b[1] & 1) << 1) | ((b[2] & 1) << 2);
      const std::uint64_t index =
          b[0] + std::uint64_t(blocks[0]) * (b[1] + std::uint64_t(blocks[1]) * b[2]);
      items[i] = {(colour << 56) | index,
                  RandomStream(options.random_seed, std::uint64_t(sweeps), v).next(), v};
    });
    tbb::parallel_sort(items.begin(), items.end(), [](const Item& x, const Item& y) {
      return std::tie(x.group, x.rank, x.vertex) < std::tie(y.group, y.rank, y.vertex);
    });

    // Runs of one block, then runs of blocks of one colour.
    std::vector<std::size_t> block_start;
    for (std::size_t i = 0; i < items.size(); ++i)
      if (i == 0 || items[i].group != items[i - 1].group) block_start.push_back(i);
    block_start.push_back(items.size());

    std::atomic<std::int64_t> attempted{0}, accepted{0};
    std::size_t first = 0;
    while (first + 1 < block_start.size()) {
      const std::uint64_t colour = items[block_start[first]].group >> 56;
      std::size_t last = first;
      while (last + 1 < block_start.size() && (items[block_start[last]].group >> 56) == colour)
        ++last;
      tbb::parallel_for(tbb::blocked_range<std::size_t>(first, last), [&](const auto& range) {
        Scratch& scratch = scratches.local();
        std::int64_t tried = 0, moved = 0;
        for (std::size_t blk = range.begin(); blk != range.end(); ++blk) {
          const std::uint64_t index =
              items[block_start[blk]].group & ((std::uint64_t(1) << 56) - 1);
          const CellCoord block{int(index % blocks[0]), int((index / blocks[0]) % blocks[1]),
                                int(index / (std::uint64_t(blocks[0]) * blocks[1]))};
          for (std::size_t i = block_start[blk]; i < block_start[blk + 1]; ++i) {
            const std::uint32_t v = items[i].vertex;
            RandomStream random(options.random_seed, std::uint64_t(sweeps), v);
            random.next();  // the rank drawn above
            ++tried;
            moved += update_vertex(v, random, alpha, beta, block, scratch);
          }
        }
        attempted += tried;
        accepted += moved;
      });
      first = last;
    }
    ++sweeps;
    return {attempted.load(), accepted.load()};
  }

  // Edge collapse (the opposite of subdivision): v merges into its neighbour u, which is the move
  // v -> u with its volume swept exactly, after which the two faces on edge (u, v) are empty and
  // removed. Only vertices inside a two-material sheet or a flat boundary patch are merged, over
  // regular edges that satisfy the link condition, so junctions, domain edges and the topology
  // are kept.
  bool collapsible(std::uint32_t v) const {
    const std::uint8_t free_mask = grid.dimension == 2 ? 4 : 0;
    if (topology.role[v] == VertexRole::interface) return topology.held_axes[v] == free_mask;
    if (topology.role[v] != VertexRole::boundary_patch) return false;
    return std::popcount(unsigned(topology.held_axes[v] & ~free_mask)) == 1;
  }

  bool link_condition(std::uint32_t v, std::uint32_t u) const {
    std::vector<std::uint32_t> opposite_vertices;
    int shared = 0;
    for (const std::uint32_t f : topology.vertex_faces[v]) {
      const Face& face = mesh.faces[f];
      if (!has_vertex(face, u, grid.dimension)) continue;
      ++shared;
      if (grid.dimension == 3)
        for (int k = 0; k < 3; ++k)
          if (face.vertex[k] != u && face.vertex[k] != v)
            opposite_vertices.push_back(face.vertex[k]);
    }
    if (shared != (grid.dimension == 3 ? 2 : 1)) return false;
    std::sort(opposite_vertices.begin(), opposite_vertices.end());
    const auto nv = topology.neighbours[v], nu = topology.neighbours[u];
    std::vector<std::uint32_t> common;
    std::set_intersection(nv.begin(), nv.end(), nu.begin(), nu.end(), std::back_inserter(common));
    return common == opposite_vertices;
  }

  bool collapse_allowed(std::uint32_t v, std::uint32_t u, Scratch& scratch) const {
    const Vec3 &p = mesh.points[v], &q = mesh.points[u];
    for (int a = 0; a < grid.dimension; ++a)
      if ((topology.held_axes[v] & (1u << a)) && q[a] != p[a]) return false;
    if (!link_condition(v, u)) return false;
    const double longest = coarsening_edge_limit * smallest_width;
    for (const std::uint32_t w : topology.neighbours[v]) {
      if (w == u) continue;
      const Vec3 e = q - mesh.points[w];
      if (dot(e, e) > longest * longest) return false;
    }
    if (grid.dimension == 3)
      for (const std::uint32_t f : topology.vertex_faces[v]) {
        if (has_vertex(mesh.faces[f], u, 3)) continue;
        const Opposite o = opposite(mesh.faces[f], v, 3);
        const Vec3 &a = mesh.points[o.a], &b = mesh.points[o.b];
        if (0.5 * norm(cross(b - a, q - a)) > max_face_size) return false;
      }
    else
      for (const std::uint32_t w : topology.neighbours[v])
        if (w != u && norm(q - mesh.points[w]) > max_face_size) return false;
    if (!edges_stay_short(v, q) || !face_stays_valid(v, q, u)) return false;
    // A flat fan that no face flips covers the same polygon after the collapse: nothing moves.
    if (topology.role[v] == VertexRole::boundary_patch || flat_fan(v)) return true;
    return !crosses_nearby_faces(v, q, scratch, u);
  }

  // Whether all of v's faces lie exactly in one plane (the flat parts of a blocky seed mesh).
  bool flat_fan(std::uint32_t v) const {
    const auto fan = topology.vertex_faces[v];
    if (grid.dimension != 3 || fan.empty()) return false;
    const Face& first = mesh.faces[fan[0]];
    const Vec3 &a = mesh.points[first.vertex[0]], &b = mesh.points[first.vertex[1]],
               &c = mesh.points[first.vertex[2]];
    for (const std::uint32_t u : topology.neighbours[v])
      if (orient3d(a, b, c, mesh.points[u]) != 0) return false;
    return orient3d(a, b, c, mesh.points[v]) == 0;
  }

  void collapse(std::uint32_t v, std::uint32_t u) {
    const CellCoord c = cell_holding(mesh.points[v]);
    apply(v, mesh.points[u], {c[0] / 2, c[1] / 2, c[2] / 2});
    for (const std::uint32_t f : topology.vertex_faces[v]) {
      Face& face = mesh.faces[f];
      if (has_vertex(face, u, grid.dimension)) {
        dead_faces[f] = 1;
        continue;
      }
      for (auto& k : face.vertex)
        if (k == v) k = u;
    }
  }

  // Drops removed faces and unused points, keeping the order of the rest.
  void compact() {
    std::vector<Face> faces;
    faces.reserve(mesh.faces.size());
    for (std::size_t f = 0; f < mesh.faces.size(); ++f)
      if (!dead_faces[f]) faces.push_back(mesh.faces[f]);
    std::vector<std::uint32_t> index(mesh.points.size(), no_vertex);
    for (const Face& f : faces)
      for (const std::uint32_t k : f.vertex) index[k] = 0;
    std::vector<Vec3> points;
    for (std::size_t v = 0; v < mesh.points.size(); ++v)
      if (index[v] == 0) index[v] = std::uint32_t(points.size()), points.push_back(mesh.points[v]);
    for (Face& f : faces)
      for (auto& k : f.vertex) k = index[k];
    mesh.points = std::move(points);
    mesh.faces = std::move(faces);
    dead_faces.clear();
  }

  // One pass of edge collapses: every collapsible vertex merges into its nearest neighbour closer
  // than options.coarsening mean cell widths, where allowed; a merge locks the vertices around it
  // for the rest of the pass, so the connectivity it reads is current. Returns the merges made.
  int coarsen() {
    const double shorter_than = options.coarsening * cell_width;
    if (shorter_than <= 0) return 0;
    update_topology();
    const Vec3 margin = grid.dimension == 3 ? Vec3{shorter_than, shorter_than, shorter_than}
                                            : Vec3{shorter_than, shorter_than, 0};
    hash.build(mesh, margin, [](const Face& f) { return f.front >= 0 && f.back >= 0; });
    dead_faces.assign(mesh.faces.size(), 0);
    std::vector<char> locked(mesh.points.size(), 0);
    Scratch& scratch = scratches.local();
    std::vector<std::pair<double, std::uint32_t>> nearest;
    int merges = 0;
    for (std::uint32_t v = 0; v < mesh.points.size(); ++v) {
      if (locked[v] || !collapsible(v)) continue;
      nearest.clear();
      for (const std::uint32_t u : topology.neighbours[v]) {
        const Vec3 e = mesh.points[u] - mesh.points[v];
        if (!locked[u] && dot(e, e) < shorter_than * shorter_than)
          nearest.emplace_back(dot(e, e), u);
      }
      std::sort(nearest.begin(), nearest.end());
      for (const auto& [length, u] : nearest) {
        if (!collapse_allowed(v, u, scratch)) continue;
        for (const std::uint32_t w : topology.neighbours[v]) locked[w] = 1;
        for (const std::uint32_t w : topology.neighbours[u]) locked[w] = 1;
        locked[v] = locked[u] = 1;
        collapse(v, u);
        ++merges;
        break;
      }
    }
    compact();
    topology_current = false;
    return merges;
  }

  RegionVolumes region_volume_table() const {
    RegionVolumes result;
    for (const auto& cell : volumes) {
      for (const auto& e : cell)
        if (e.fraction != 0) result.entries_.push_back(e);
      result.offsets_.push_back(std::int64_t(result.entries_.size()));
    }
    return result;
  }
};

namespace {

void check_options(const Problem& problem, const Reconstruction& mesh,
                   const ActiveInterfaceOptions& o) {
  if (mesh.dimension != problem.grid.dimension)
    throw UsageError("The seed mesh is " + std::to_string(mesh.dimension) + "D but the grid is " +
                     std::to_string(problem.grid.dimension) + "D.");
  const auto require = [](bool ok, const std::string& what) {
    if (!ok) throw UsageError("Active interface: " + what + ".");
  };
  require(std::isfinite(o.alpha) && o.alpha >= 0, "alpha must be a finite number >= 0");
  require(std::isfinite(o.beta) && o.beta >= 0, "beta must be a finite number >= 0");
  require(o.tau > 0, "tau must be > 0");
  require(std::isfinite(o.tolerance) && o.tolerance >= 0 && std::isfinite(o.tolerance_2d) &&
              o.tolerance_2d >= 0,
          "the tolerances must be >= 0");
  require(o.max_sweeps >= 0, "max_sweeps must be >= 0");
  require(o.stall_sweeps >= 1, "stall_sweeps must be >= 1");
  require(o.smoothing_sweeps >= 0, "smoothing_sweeps must be >= 0");
  require(o.anneal_factor > 0 && o.anneal_factor < 1, "anneal_factor must be in (0, 1)");
  require(o.alpha_anneal_factor >= 0 && o.alpha_anneal_factor < 1,
          "alpha_anneal_factor must be in [0, 1)");
  require(o.max_anneals >= 0, "max_anneals must be >= 0");
  require(o.subdivision_interval >= 1, "subdivision_interval must be >= 1");
  require(o.min_face_size >= 0 && o.min_quality >= 0, "min_face_size and min_quality must be >= 0");
  require(o.coarsening >= 0 && o.coarsen_after >= 0, "coarsening and coarsen_after must be >= 0");
}

}  // namespace

ActiveInterface::ActiveInterface(const Problem& problem, Reconstruction seed_mesh,
                                 const ActiveInterfaceOptions& options) {
  check_options(problem, seed_mesh, options);
  state_ = std::make_unique<State>(problem, std::move(seed_mesh), options);
}

ActiveInterface::~ActiveInterface() = default;

SweepStatistics ActiveInterface::sweep(double alpha, double beta) {
  return state_->sweep(alpha, beta);
}
int ActiveInterface::subdivide() { return state_->subdivide_mesh(); }
int ActiveInterface::coarsen() { return state_->coarsen(); }
double ActiveInterface::error() const { return state_->error(); }
const Reconstruction& ActiveInterface::mesh() const { return state_->mesh; }
RegionVolumes ActiveInterface::volumes() const { return state_->region_volume_table(); }
int ActiveInterface::sweeps() const { return state_->sweeps; }

namespace {

// Mean over the mixed cells of the longest over the shortest cell width (1 on cubic cells).
double mean_mixed_aspect(const Problem& problem) {
  const Grid& grid = problem.grid;
  double sum = 0;
  std::int64_t mixed = 0;
  for (CellIndex c = 0; c < grid.cell_count(); ++c) {
    if (!is_mixed(problem.fractions.cell(c))) continue;
    const CellCoord cell = grid.coord(c);
    double shortest = 1e300, longest = 0;
    for (int a = 0; a < grid.dimension; ++a) {
      shortest = std::min(shortest, grid.width(a, cell[a]));
      longest = std::max(longest, grid.width(a, cell[a]));
    }
    sum += longest / shortest;
    ++mixed;
  }
  return mixed > 0 ? sum / double(mixed) : 1.0;
}

// Coarsening passes until one merges fewer than 1% of the vertices.
void coarsen_fully(ActiveInterface& interface, const RunControl& control) {
  constexpr int max_passes = 8;
  for (int pass = 0; pass < max_passes; ++pass) {
    const std::size_t before = interface.mesh().points.size();
    if (interface.coarsen() * 100 < int(before)) break;
    control.check();
  }
}

}  // namespace

ActiveInterfaceResult evolve_active_interface(const Problem& problem, Reconstruction seed_mesh,
                                              const ActiveInterfaceOptions& options,
                                              const RunControl& control) {
  ActiveInterface interface(problem, std::move(seed_mesh), options);
  control.check();
  ActiveInterfaceResult result;
  AnnealingSchedule schedule({.stall_sweeps = options.stall_sweeps,
                              .stall_improvement = options.stall_improvement,
                              .alpha_factor = options.alpha_anneal_factor,
                              .beta_factor = options.anneal_factor,
                              .max_anneals = options.max_anneals},
                             options.alpha, options.beta, interface.error());
  const bool coarsening = problem.grid.dimension == 3 && options.coarsening > 0;
  const double tolerance = problem.grid.dimension == 3 ? options.tolerance : options.tolerance_2d;
  const double aspect = mean_mixed_aspect(problem);
  result.smoothing_sweeps = int(std::lround(
      std::min(double(max_smoothing_sweeps), options.smoothing_sweeps * aspect * aspect)));
  while (interface.sweeps() < options.max_sweeps && schedule.best() > tolerance) {
    if (coarsening && interface.sweeps() == options.coarsen_after) coarsen_fully(interface, control);
    const bool smoothing_only = interface.sweeps() < result.smoothing_sweeps;
    const SweepStatistics s =
        interface.sweep(schedule.alpha(), smoothing_only ? 0.0 : schedule.beta());
    result.attempted += s.attempted;
    result.accepted += s.accepted;
    const double e = interface.error();
    result.trace.push_back({interface.sweeps(), e});
    control.report(result.trace.back());
    if (smoothing_only) {
      schedule.restart_from(e);  // the schedule judges the volume force, which starts after these
    } else if (e <= tolerance || !schedule.next(e)) {
      break;
    }
    if (interface.sweeps() % options.subdivision_interval == 0) {
      if (coarsening && interface.sweeps() > options.coarsen_after) interface.coarsen();
      control.check();
      interface.subdivide();
      control.check();
    }
  }
  result.sweeps = interface.sweeps();
  result.final_alpha = schedule.alpha();
  result.final_beta = schedule.beta();
  result.mesh = interface.mesh();
  result.mesh.materials = problem.materials;
  return result;
}

}  // namespace vamir::mesh
