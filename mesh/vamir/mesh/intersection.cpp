#include "vamir/mesh/intersection.h"

#include <algorithm>
#include <cmath>

namespace vamir::mesh {
namespace {

int sign(double x) { return (x > 0) - (x < 0); }

// Whether x, known to lie in the plane of t, lies in the closed triangle: the 2D test in the
// coordinate plane most nearly parallel to t.
bool coplanar_point_in_triangle(const Vec3& x, const std::array<Vec3, 3>& t) {
  const Vec3 n = cross(t[1] - t[0], t[2] - t[0]);
  const double ax = std::abs(n.x), ay = std::abs(n.y), az = std::abs(n.z);
  const int drop = ax >= ay && ax >= az ? 0 : (ay >= az ? 1 : 2);
  const int u = (drop + 1) % 3, v = (drop + 2) % 3;
  auto edge = [&](const Vec3& a, const Vec3& b) {
    return (b[u] - a[u]) * (x[v] - a[v]) - (b[v] - a[v]) * (x[u] - a[u]);
  };
  const int s0 = sign(edge(t[0], t[1])), s1 = sign(edge(t[1], t[2])), s2 = sign(edge(t[2], t[0]));
  const bool has_negative = s0 < 0 || s1 < 0 || s2 < 0;
  const bool has_positive = s0 > 0 || s1 > 0 || s2 > 0;
  return !(has_negative && has_positive);
}

bool on_segment_2d(const Vec3& a, const Vec3& b, const Vec3& x) {
  return std::min(a.x, b.x) <= x.x && x.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= x.y &&
         x.y <= std::max(a.y, b.y);
}

}  // namespace

bool segment_meets_triangle(const Vec3& p0, const Vec3& p1, const std::array<Vec3, 3>& t) {
  const int s0 = sign(orient3d(t[0], t[1], t[2], p0));
  const int s1 = sign(orient3d(t[0], t[1], t[2], p1));
  if (s0 == s1) return false;  // same side, or both in the plane
  if (s0 == 0) return coplanar_point_in_triangle(p0, t);
  if (s1 == 0) return coplanar_point_in_triangle(p1, t);
  const int e0 = sign(orient3d(p0, p1, t[0], t[1]));
  const int e1 = sign(orient3d(p0, p1, t[1], t[2]));
  const int e2 = sign(orient3d(p0, p1, t[2], t[0]));
  const bool has_negative = e0 < 0 || e1 < 0 || e2 < 0;
  const bool has_positive = e0 > 0 || e1 > 0 || e2 > 0;
  return !(has_negative && has_positive);
}

bool point_in_tetrahedron(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c,
                          const Vec3& d) {
  const int s = sign(orient3d(a, b, c, d));
  if (s == 0) return false;
  return sign(orient3d(x, b, c, d)) == s && sign(orient3d(a, x, c, d)) == s &&
         sign(orient3d(a, b, x, d)) == s && sign(orient3d(a, b, c, x)) == s;
}

bool segments_meet_2d(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1) {
  const int d0 = sign(orient2d(a0, a1, b0)), d1 = sign(orient2d(a0, a1, b1));
  const int d2 = sign(orient2d(b0, b1, a0)), d3 = sign(orient2d(b0, b1, a1));
  if (d0 * d1 < 0 && d2 * d3 < 0) return true;
  return (d0 == 0 && on_segment_2d(a0, a1, b0)) || (d1 == 0 && on_segment_2d(a0, a1, b1)) ||
         (d2 == 0 && on_segment_2d(b0, b1, a0)) || (d3 == 0 && on_segment_2d(b0, b1, a1));
}

bool point_in_triangle_2d(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c) {
  const int s = sign(orient2d(a, b, c));
  if (s == 0) return false;
  return sign(orient2d(x, b, c)) == s && sign(orient2d(a, x, c)) == s &&
         sign(orient2d(a, b, x)) == s;
}

}  // namespace vamir::mesh
