#include "vamir/truth/detail/face_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vamir::inline truth::detail {
namespace {

constexpr std::uint32_t leaf_size = 4;

Vec3 centroid(const TreeFace& f) { return (f.a + f.b + f.c) * (1.0 / 3); }

double squared(const Vec3& v) { return dot(v, v); }

double segment_distance_squared(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double length2 = dot(ab, ab);
  const double t = length2 > 0 ? std::clamp(dot(p - a, ab) / length2, 0.0, 1.0) : 0.0;
  return squared(p - (a + t * ab));
}

// The closest point of a triangle by its Voronoi regions (Ericson, Real-Time Collision Detection,
// section 5.1.5); degenerate triangles fall back to their edges.
double triangle_distance_squared(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return squared(ap);
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return squared(bp);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return squared(ap - (d1 / (d1 - d3)) * ab);
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return squared(cp);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return squared(ap - (d2 / (d2 - d6)) * ac);
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return squared(bp - ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b));
  const double sum = va + vb + vc;
  const double inside = sum > 0 ? squared(ap - (vb / sum) * ab - (vc / sum) * ac)
                                : std::numeric_limits<double>::quiet_NaN();
  if (std::isfinite(inside)) return inside;
  return std::min({segment_distance_squared(p, a, b), segment_distance_squared(p, b, c),
                   segment_distance_squared(p, c, a)});
}

double face_distance_squared(const Vec3& p, const TreeFace& f) {
  return f.c == f.b ? segment_distance_squared(p, f.a, f.b)
                    : triangle_distance_squared(p, f.a, f.b, f.c);
}

double box_distance_squared(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  double d = 0;
  for (int a = 0; a < 3; ++a) {
    const double out = std::max({lo[a] - p[a], 0.0, p[a] - hi[a]});
    d += out * out;
  }
  return d;
}

}  // namespace

double face_distance(const Vec3& p, const TreeFace& f) {
  return std::sqrt(face_distance_squared(p, f));
}

FaceTree::FaceTree(std::vector<TreeFace> faces) : faces_(std::move(faces)) {
  if (faces_.empty()) return;
  nodes_.reserve(2 * faces_.size() / leaf_size + 2);
  build(0, std::uint32_t(faces_.size()));
}

std::uint32_t FaceTree::build(std::uint32_t begin, std::uint32_t end) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Node node{{inf, inf, inf}, {-inf, -inf, -inf}};
  Vec3 clo = node.lo, chi = node.hi;
  for (std::uint32_t i = begin; i < end; ++i) {
    const TreeFace& f = faces_[i];
    const Vec3 m = centroid(f);
    for (int a = 0; a < 3; ++a) {
      node.lo[a] = std::min({node.lo[a], f.a[a], f.b[a], f.c[a]});
      node.hi[a] = std::max({node.hi[a], f.a[a], f.b[a], f.c[a]});
      clo[a] = std::min(clo[a], m[a]);
      chi[a] = std::max(chi[a], m[a]);
    }
  }
  const auto index = std::uint32_t(nodes_.size());
  nodes_.push_back(node);
  if (end - begin <= leaf_size) {
    nodes_[index].first = begin;
    nodes_[index].count = end - begin;
    return index;
  }
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (chi[a] - clo[a] > chi[axis] - clo[axis]) axis = a;
  const std::uint32_t middle = begin + (end - begin) / 2;
  std::nth_element(faces_.begin() + begin, faces_.begin() + middle, faces_.begin() + end,
                   [axis](const TreeFace& x, const TreeFace& y) {
                     return centroid(x)[axis] < centroid(y)[axis];
                   });
  build(begin, middle);
  const std::uint32_t second = build(middle, end);
  nodes_[index].first = second;
  return index;
}

double FaceTree::distance(const Vec3& p) const {
  double best = std::numeric_limits<double>::infinity();
  if (nodes_.empty()) return best;
  std::uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const std::uint32_t n = stack[--top];
    const Node& node = nodes_[n];
    if (box_distance_squared(p, node.lo, node.hi) >= best) continue;
    if (node.count > 0) {
      for (std::uint32_t i = node.first; i < node.first + node.count; ++i)
        best = std::min(best, face_distance_squared(p, faces_[i]));
      continue;
    }
    const std::uint32_t left = n + 1, right = node.first;
    const double dl = box_distance_squared(p, nodes_[left].lo, nodes_[left].hi);
    const double dr = box_distance_squared(p, nodes_[right].lo, nodes_[right].hi);
    // Push the farther child first so the nearer one is searched first and tightens `best`.
    if (dl < dr) {
      stack[top++] = right;
      stack[top++] = left;
    } else {
      stack[top++] = left;
      stack[top++] = right;
    }
  }
  return std::sqrt(best);
}

}  // namespace vamir::inline truth::detail
