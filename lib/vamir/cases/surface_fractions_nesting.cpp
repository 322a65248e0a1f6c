#include "vamir/cases/detail/surface_fractions_nesting.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <sstream>

#include "vamir/error.h"

namespace vamir::inline cases::detail {
namespace {

double orient(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return dot(b - a, cross(c - a, d - a));
}

// Whether segment pq meets triangle abc, touching included: p and q not strictly on one side of
// the triangle's plane, and the line pq passing the three edges on one side (zeros allowed). A
// segment in the triangle's plane counts as meeting it when their boxes overlap (a touch).
bool segment_meets_triangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b,
                            const Vec3& c) {
  const double dp = orient(a, b, c, p), dq = orient(a, b, c, q);
  if ((dp > 0 && dq > 0) || (dp < 0 && dq < 0)) return false;
  if (dp == 0 && dq == 0) {
    for (int axis = 0; axis < 3; ++axis)
      if (std::max(p[axis], q[axis]) < std::min({a[axis], b[axis], c[axis]}) ||
          std::min(p[axis], q[axis]) > std::max({a[axis], b[axis], c[axis]}))
        return false;
    return true;
  }
  const double s0 = orient(p, q, a, b), s1 = orient(p, q, b, c), s2 = orient(p, q, c, a);
  return (s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0);
}

// A uniform grid of buckets over one surface's triangles (by their boxes), about one triangle per
// bucket, for the crossing test.
class TriangleBuckets {
 public:
  explicit TriangleBuckets(const Reconstruction& mesh) : mesh_(mesh) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    lo_ = {inf, inf, inf};
    Vec3 hi{-inf, -inf, -inf};
    for (const Vec3& p : mesh.points)
      for (int a = 0; a < 3; ++a) lo_[a] = std::min(lo_[a], p[a]), hi[a] = std::max(hi[a], p[a]);
    n_ = std::clamp(int(std::cbrt(double(mesh.faces.size()))), 1, 128);
    for (int a = 0; a < 3; ++a) size_[a] = std::max((hi[a] - lo_[a]) / n_, 1e-300);
    buckets_.resize(std::size_t(n_) * n_ * n_);
    for (std::uint32_t f = 0; f < mesh.faces.size(); ++f) {
      const auto& v = mesh.faces[f].vertex;
      visit(box_of({mesh.points[v[0]], mesh.points[v[1]], mesh.points[v[2]]}),
            [&](std::vector<std::uint32_t>& bucket) { bucket.push_back(f); });
    }
    seen_.assign(mesh.faces.size(), 0);
  }

  // The first face that segment pq meets, or -1.
  std::int64_t first_met(const Vec3& p, const Vec3& q) {
    ++stamp_;
    std::int64_t met = -1;
    visit(box_of({p, q}), [&](std::vector<std::uint32_t>& bucket) {
      for (const std::uint32_t f : bucket) {
        if (met >= 0 || seen_[f] == stamp_) continue;
        seen_[f] = stamp_;
        const auto& v = mesh_.faces[f].vertex;
        if (segment_meets_triangle(p, q, mesh_.points[v[0]], mesh_.points[v[1]],
                                   mesh_.points[v[2]]))
          met = f;
      }
    });
    return met;
  }

 private:
  struct Range {
    std::array<int, 3> lo, hi;
  };
  Range box_of(std::initializer_list<Vec3> points) const {
    Range r{{n_, n_, n_}, {-1, -1, -1}};
    for (const Vec3& p : points)
      for (int a = 0; a < 3; ++a) {
        const int i = std::clamp(int(std::floor((p[a] - lo_[a]) / size_[a])), 0, n_ - 1);
        r.lo[a] = std::min(r.lo[a], i), r.hi[a] = std::max(r.hi[a], i);
      }
    return r;
  }
  template <class F>
  void visit(const Range& r, F&& f) {
    for (int k = r.lo[2]; k <= r.hi[2]; ++k)
      for (int j = r.lo[1]; j <= r.hi[1]; ++j)
        for (int i = r.lo[0]; i <= r.hi[0]; ++i) f(buckets_[(std::size_t(k) * n_ + j) * n_ + i]);
  }

  const Reconstruction& mesh_;
  Vec3 lo_, size_;
  int n_ = 1;
  std::vector<std::vector<std::uint32_t>> buckets_;
  std::vector<std::uint32_t> seen_;
  std::uint32_t stamp_ = 0;
};

std::string point_text(const Vec3& p) {
  std::ostringstream out;
  out.precision(17);
  out << "(" << p.x << ", " << p.y << ", " << p.z << ")";
  return out.str();
}

// Refuses surfaces `a` and `b` where an edge of one meets a face of the other: for closed
// surfaces every crossing curve starts where an edge of one pierces a face of the other.
void check_apart(const NamedSurface& a, const NamedSurface& b) {
  for (const auto& [from, to] : {std::pair{&a, &b}, std::pair{&b, &a}}) {
    TriangleBuckets buckets(to->mesh);
    for (const Face& f : from->mesh.faces)
      for (int e = 0; e < 3; ++e) {
        const std::uint32_t u = f.vertex[e], v = f.vertex[(e + 1) % 3];
        if (u > v) continue;  // each edge once (closed: it is also used as v -> u)
        const Vec3 &p = from->mesh.points[u], &q = from->mesh.points[v];
        if (buckets.first_met(p, q) >= 0)
          throw InputError(a.source + " and " + b.source + ": the surfaces cross or touch near " +
                           point_text(p) +
                           "; later solids win only where one lies wholly "
                           "inside another (the rule is nested or disjoint surfaces)");
      }
  }
}

// The winding number of a closed outward surface about p: 1 inside, 0 outside (the sum of its
// triangles' solid angles, Van Oosterom and Strackee 1983, over 4 pi).
double winding_number(const Reconstruction& mesh, const Vec3& p) {
  double sum = 0;
  for (const Face& f : mesh.faces) {
    const Vec3 a = mesh.points[f.vertex[0]] - p, b = mesh.points[f.vertex[1]] - p,
               c = mesh.points[f.vertex[2]] - p;
    const double la = norm(a), lb = norm(b), lc = norm(c);
    sum += 2 * std::atan2(dot(a, cross(b, c)),
                          la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la);
  }
  return sum / (4 * std::numbers::pi);
}

// Connected components of a mesh's faces (through shared vertices): a component id per face,
// and the first vertex of each component.
struct Components {
  std::vector<std::uint32_t> of_face;
  std::vector<std::uint32_t> vertex;
};

Components components(const Reconstruction& mesh) {
  std::vector<std::uint32_t> parent(mesh.points.size());
  std::iota(parent.begin(), parent.end(), 0u);
  const auto find = [&](std::uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const Face& f : mesh.faces)
    for (int k = 1; k < 3; ++k) parent[find(f.vertex[k])] = find(f.vertex[0]);
  Components c;
  std::vector<std::int64_t> id(mesh.points.size(), -1);
  for (const Face& f : mesh.faces) {
    const std::uint32_t root = find(f.vertex[0]);
    if (id[root] < 0) {
      id[root] = std::int64_t(c.vertex.size());
      c.vertex.push_back(f.vertex[0]);
    }
    c.of_face.push_back(std::uint32_t(id[root]));
  }
  return c;
}

}  // namespace

Reconstruction later_wins_partition(const std::vector<NamedSurface>& surfaces) {
  for (std::size_t j = 0; j < surfaces.size(); ++j)
    for (std::size_t k = j + 1; k < surfaces.size(); ++k) check_apart(surfaces[j], surfaces[k]);
  Reconstruction all;
  for (std::size_t j = 0; j < surfaces.size(); ++j) {
    const Reconstruction& mesh = surfaces[j].mesh;
    const Components parts = components(mesh);
    // Per component, the latest other solid around it (0: none).
    std::vector<MaterialId> around(parts.vertex.size(), 0);
    for (std::size_t c = 0; c < parts.vertex.size(); ++c)
      for (std::size_t k = 0; k < surfaces.size(); ++k)
        if (k != j && winding_number(surfaces[k].mesh, mesh.points[parts.vertex[c]]) > 0.5)
          around[c] = std::max(around[c], MaterialId(k + 1));
    const auto shift = std::uint32_t(all.points.size());
    all.points.insert(all.points.end(), mesh.points.begin(), mesh.points.end());
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
      const MaterialId outside = around[parts.of_face[f]];
      const MaterialId inside = std::max(outside, MaterialId(j + 1));
      if (inside == outside) continue;
      const auto& v = mesh.faces[f].vertex;
      all.faces.push_back({{v[0] + shift, v[1] + shift, v[2] + shift}, outside, inside});
    }
  }
  return all;
}

}  // namespace vamir::inline cases::detail
