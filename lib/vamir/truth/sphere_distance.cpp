#include <algorithm>
#include <cmath>
#include <limits>

#include "vamir/truth/truth_surface.h"

namespace vamir::inline truth {
namespace {

// Whether the direction d from the centre lies in the piece (on the allowed side of every
// clipped axis; a direction on an axis plane counts as on both sides).
bool in_piece(const TruthSphere& s, const Vec3& d) {
  for (int a = 0; a < 3; ++a)
    if (s.octant[a] * d[a] < 0) return false;
  return true;
}

// The nearest point to direction d on the piece's edge in the plane of axis `a`: the piece's arc
// of the great circle there, the direction's projection when that is on the arc, else the arc's
// nearer end (for a point outside an arc, the distance to the circle's points grows with their
// angle from it).
double edge_distance(const TruthSphere& s, const Vec3& d, int a) {
  Vec3 q = d;
  q[a] = 0;
  double best = std::numeric_limits<double>::infinity();
  const auto consider = [&](const Vec3& u) {
    Vec3 onto = u;
    for (int b = 0; b < 3; ++b)
      if (s.octant[b] * u[b] < -1e-15) return;  // not on the arc
    best = std::min(best, norm(d - s.radius * onto));
  };
  if (const double length = norm(q); length > 0) consider(q * (1 / length));
  // The arc's ends: the unit vectors along the other axes, on their allowed sides.
  for (int b = 0; b < 3; ++b) {
    if (b == a) continue;
    for (const int side : {-1, 1}) {
      Vec3 u;
      u[b] = side;
      consider(u);
    }
  }
  return best;
}

}  // namespace

double sphere_distance(const TruthSphere& s, const Vec3& p) {
  const Vec3 d = p - s.centre;
  if (in_piece(s, d)) return std::abs(norm(d) - s.radius);
  double best = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a)
    if (s.octant[a] != 0) best = std::min(best, edge_distance(s, d, a));
  return best;
}

}  // namespace vamir::inline truth
