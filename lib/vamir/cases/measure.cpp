#include "vamir/cases/measure.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <numbers>
#include <vector>

namespace vamir::inline cases {
namespace {

// Extended precision: the eight corner terms of a small box are each as large as the ball, so
// their sum loses (radius / edge)^3 in relative accuracy.
using Real = long double;
constexpr Real pi_real = std::numbers::pi_v<long double>;

// Volume of the unit ball beyond the planes x = a, y = b, z = c, for a, b, c >= 0. It is the
// integral over z in [c, Z], Z = sqrt(1 - a^2 - b^2), of the area of the disk of radius
// rho = sqrt(1 - z^2) beyond x = a and y = b,
//   Q = rho^2 / 2 (acos(b / rho) + acos(a / rho) - pi / 2) - (b X + a Y) / 2 + a b,
// X = sqrt(rho^2 - b^2), Y = sqrt(rho^2 - a^2). Integrating by parts gives the antiderivative
//   F(z) = P/2 (acos(b/rho) + acos(a/rho) - pi/2) + a b z
//          - sum over (u, U) in {(b, X), (a, Y)} of [u (3 - u^2) / 6 asin(z / sqrt(1 - u^2))
//                                                   + u z U / 3 - atan(u z / U) / 3],
// P = z - z^3 / 3. Angles are written with atan2 so that no ratio near 1 enters an acos, and
// acos(b / rho) + acos(a / rho) - pi / 2 = atan2(X Y - a b, a X + b Y).
Real unit_ball_corner(Real a, Real b, Real c) {
  if (a * a + b * b + c * c >= 1) return 0;
  const auto p = [](Real z) { return z - z * z * z / 3; };
  if (a == 0 && b == 0) return pi_real / 4 * (p(1) - p(c));
  // At z = Z: X = a, Y = b and the acos terms sum to pi / 2.
  const Real top = std::sqrt(1 - a * a - b * b);
  // Sums of two angles are single atan2 of the product of their complex numbers (the sums stay
  // below pi): atan(bZ/a) + atan(aZ/b) = atan2(Z, ab) since 1 - Z^2 = a^2 + b^2.
  const Real upper = -b * (3 - b * b) / 6 * std::atan2(top, a) -
                     a * (3 - a * a) / 6 * std::atan2(top, b) + std::atan2(top, a * b) / 3 +
                     a * b * top / 3;
  const Real x = std::sqrt(1 - b * b - c * c), y = std::sqrt(1 - a * a - c * c);
  const Real lower = p(c) / 2 * std::atan2(x * y - a * b, a * x + b * y) -
                     b * (3 - b * b) / 6 * std::atan2(c, x) -
                     a * (3 - a * a) / 6 * std::atan2(c, y) - c * (b * x + a * y) / 3 +
                     std::atan2(c * (a * x + b * y), x * y - a * b * c * c) / 3 + a * b * c;
  return upper - lower;
}

// The same for planes on either side of the centre: beyond x = -a equals the whole half-ball
// slab (twice beyond x = 0, by symmetry) minus beyond x = a.
Real unit_ball_beyond(Real a, Real b, Real c) {
  if (a < 0) return 2 * unit_ball_beyond(0, b, c) - unit_ball_beyond(-a, b, c);
  if (b < 0) return 2 * unit_ball_beyond(a, 0, c) - unit_ball_beyond(a, -b, c);
  if (c < 0) return 2 * unit_ball_beyond(a, b, 0) - unit_ball_beyond(a, b, -c);
  return unit_ball_corner(a, b, c);
}

double box_volume(const Box& box) {
  return (box.hi.x - box.lo.x) * (box.hi.y - box.lo.y) * (box.hi.z - box.lo.z);
}

// A disk in coordinates local to the rectangle's lower-left corner.
struct LocalDisk {
  double x, y, r;
};

bool inside(const LocalDisk& d, double x, double y) {
  const double dx = x - d.x, dy = y - d.y;
  return dx * dx + dy * dy <= d.r * d.r;
}

// sqrt(r^2 - d^2) without the cancellation of r^2 - d^2.
double half_chord(double r, double d) { return std::sqrt(std::max(0.0, (r - d) * (r + d))); }

// Angles where circle k crosses the rectangle's edge lines and the other circles.
std::vector<double> breakpoints(const std::vector<LocalDisk>& disks, std::size_t k, double w,
                                double h) {
  const LocalDisk& d = disks[k];
  std::vector<double> angles;
  for (const double line_x : {0.0, w}) {
    const double dx = line_x - d.x;
    if (std::abs(dx) > d.r) continue;
    const double s = half_chord(d.r, std::abs(dx));
    angles.push_back(std::atan2(s, dx));
    angles.push_back(std::atan2(-s, dx));
  }
  for (const double line_y : {0.0, h}) {
    const double dy = line_y - d.y;
    if (std::abs(dy) > d.r) continue;
    const double s = half_chord(d.r, std::abs(dy));
    angles.push_back(std::atan2(dy, s));
    angles.push_back(std::atan2(dy, -s));
  }
  for (std::size_t j = 0; j < disks.size(); ++j) {
    if (j == k) continue;
    const LocalDisk& o = disks[j];
    const double dx = o.x - d.x, dy = o.y - d.y, dist = std::hypot(dx, dy);
    if (dist >= d.r + o.r || dist <= std::abs(d.r - o.r)) continue;
    const double along = (dist * dist + d.r * d.r - o.r * o.r) / (2 * dist);
    const double base = std::atan2(dy, dx), half = std::atan2(half_chord(d.r, along), along);
    // Back into atan2's range, so that the sorted angles wrap around once.
    angles.push_back(std::remainder(base + half, 2 * std::numbers::pi));
    angles.push_back(std::remainder(base - half, 2 * std::numbers::pi));
  }
  std::sort(angles.begin(), angles.end());
  return angles;
}

// Integral of x dy along the counter-clockwise arc [ta, tb] of circle d: with
// x = d.x + r cos t, y = d.y + r sin t it is d.x r (sin tb - sin ta) + r^2/2 (tb - ta +
// (sin 2tb - sin 2ta) / 2), written with half-angle products to keep short arcs accurate.
double arc_integral(const LocalDisk& d, double ta, double tb) {
  const double span = tb - ta, mid = 0.5 * (ta + tb);
  return d.x * d.r * 2 * std::cos(mid) * std::sin(span / 2) +
         d.r * d.r / 2 * (span + std::cos(2 * mid) * std::sin(span));
}

// The part of circle k inside the rectangle [0, w] x [0, h] and every other disk.
double circle_contribution(const std::vector<LocalDisk>& disks, std::size_t k, double w, double h) {
  const LocalDisk& d = disks[k];
  const auto keeps = [&](double t) {
    const double x = d.x + d.r * std::cos(t), y = d.y + d.r * std::sin(t);
    if (x < 0 || x > w || y < 0 || y > h) return false;
    for (std::size_t j = 0; j < disks.size(); ++j)
      if (j != k && !inside(disks[j], x, y)) return false;
    return true;
  };
  const std::vector<double> angles = breakpoints(disks, k, w, h);
  if (angles.empty()) return keeps(0) ? std::numbers::pi * d.r * d.r : 0.0;
  double sum = 0;
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const double ta = angles[i];
    const double tb = i + 1 < angles.size() ? angles[i + 1] : angles[0] + 2 * std::numbers::pi;
    if (tb > ta && keeps(0.5 * (ta + tb))) sum += arc_integral(d, ta, tb);
  }
  return sum;
}

// The rectangle's edges: with the origin at its lower-left corner only the right edge (x = w,
// traversed upwards) has x dy != 0.
double right_edge_contribution(const std::vector<LocalDisk>& disks, double w, double h) {
  double lo = 0, hi = h;
  for (const LocalDisk& d : disks) {
    const double dx = w - d.x;
    if (std::abs(dx) > d.r) return 0;
    const double s = half_chord(d.r, std::abs(dx));
    lo = std::max(lo, d.y - s);
    hi = std::min(hi, d.y + s);
  }
  return hi > lo ? w * (hi - lo) : 0.0;
}

}  // namespace

double ball_box_volume(const Vec3& centre, double radius, const Box& box) {
  if (!(radius > 0)) return 0;
  // Unit-ball coordinates; each axis reflected so its interval's larger end is the positive one,
  // which keeps corners on one side of the centre (no sign reduction) for most boxes.
  std::array<Real, 3> lo{}, hi{};
  Real nearest = 0, farthest = 0;
  for (int axis = 0; axis < 3; ++axis) {
    Real l = (Real(box.lo[axis]) - centre[axis]) / radius;
    Real u = (Real(box.hi[axis]) - centre[axis]) / radius;
    if (l + u < 0) {
      const Real reflected_hi = -l;
      l = -u;
      u = reflected_hi;
    }
    const Real near = std::max<Real>(l, 0);
    nearest += near * near;
    farthest += std::max(l * l, u * u);
    lo[axis] = std::max<Real>(l, -1);
    hi[axis] = std::min<Real>(u, 1);
  }
  if (nearest >= 1) return 0;
  if (farthest <= 1) return box_volume(box);
  Real sum = 0;
  for (int corner = 0; corner < 8; ++corner) {
    const Real a = corner & 1 ? hi[0] : lo[0];
    const Real b = corner & 2 ? hi[1] : lo[1];
    const Real c = corner & 4 ? hi[2] : lo[2];
    const Real term = unit_ball_beyond(a, b, c);
    sum += std::popcount(unsigned(corner)) % 2 ? -term : term;
  }
  const double volume = double(sum * radius * radius * radius);
  return std::clamp(volume, 0.0, box_volume(box));
}

double disks_rectangle_area(const Rect& rect, std::span<const Disk> disks) {
  const double w = rect.x1 - rect.x0, h = rect.y1 - rect.y0;
  std::vector<LocalDisk> local;
  local.reserve(disks.size());
  bool covers = true;
  for (const Disk& d : disks) {
    const LocalDisk l{d.x - rect.x0, d.y - rect.y0, d.radius};
    const double nx = std::clamp(l.x, 0.0, w), ny = std::clamp(l.y, 0.0, h);
    if (!(l.r > 0) || !inside(l, nx, ny)) return 0;
    covers = covers && inside(l, 0, 0) && inside(l, w, 0) && inside(l, 0, h) && inside(l, w, h);
    local.push_back(l);
  }
  if (covers) return w * h;
  double area = right_edge_contribution(local, w, h);
  for (std::size_t k = 0; k < local.size(); ++k) area += circle_contribution(local, k, w, h);
  return std::clamp(area, 0.0, w * h);
}

double disk_rectangle_area(const Rect& rect, const Disk& disk) {
  return disks_rectangle_area(rect, std::span<const Disk>(&disk, 1));
}

}  // namespace vamir::cases
