#include "vamir/truth/detail/tessellation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

namespace vamir::inline truth::detail {
namespace {

constexpr double tau = 2 * std::numbers::pi;

std::uint32_t add_point(Reconstruction& mesh, const Vec3& p) {
  mesh.points.push_back(p);
  return std::uint32_t(mesh.points.size() - 1);
}

// Appends the triangle, its longest edge halved until no edge exceeds `longest`: the distance's
// sampler cuts a face by its longest edge (detail/surface_samples.h), so a sliver would cost the
// square of its length in samples.
void add_triangle(Reconstruction& mesh, const Vec3& a, const Vec3& b, const Vec3& c, double longest,
                  MaterialId front, MaterialId back) {
  const double ab = norm(b - a), bc = norm(c - b), ca = norm(a - c);
  if (std::max({ab, bc, ca}) <= longest) {
    mesh.faces.push_back(
        {{add_point(mesh, a), add_point(mesh, b), add_point(mesh, c)}, front, back});
    return;
  }
  // Halve the longest edge, keeping the orientation.
  if (ab >= bc && ab >= ca) {
    add_triangle(mesh, a, (a + b) * 0.5, c, longest, front, back);
    add_triangle(mesh, (a + b) * 0.5, b, c, longest, front, back);
  } else if (bc >= ca) {
    add_triangle(mesh, b, (b + c) * 0.5, a, longest, front, back);
    add_triangle(mesh, (b + c) * 0.5, c, a, longest, front, back);
  } else {
    add_triangle(mesh, c, (c + a) * 0.5, b, longest, front, back);
    add_triangle(mesh, (c + a) * 0.5, a, b, longest, front, back);
  }
}

// Two triangles of the quad p00, p10, p11, p01 (in that order around it).
void add_quad(Reconstruction& mesh, const Vec3& p00, const Vec3& p10, const Vec3& p11,
              const Vec3& p01, double longest, MaterialId front, MaterialId back) {
  add_triangle(mesh, p00, p10, p11, longest, front, back);
  add_triangle(mesh, p00, p11, p01, longest, front, back);
}

Vec3 unit(const Vec3& v) { return v * (1 / norm(v)); }

double cross2(const Vec3& a, const Vec3& b) { return a.x * b.y - a.y * b.x; }

// The distance from `from` along the horizontal unit vector u to the boundary of the convex
// polygon containing `from`.
double ray_exit(const std::vector<Vec3>& polygon, const Vec3& from, const Vec3& u) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Vec3& a = polygon[k];
    const Vec3 d = polygon[(k + 1) % polygon.size()] - a;
    const double denominator = cross2(u, d);
    if (denominator == 0) continue;
    const double t = cross2(a - from, d) / denominator, s = cross2(a - from, u) / denominator;
    if (t > 0 && s >= -1e-12 && s <= 1 + 1e-12) best = std::min(best, t);
  }
  return best;
}

}  // namespace

std::vector<Vec3> clip_polygon(const std::vector<Vec3>& polygon, const HalfSpace& half_space) {
  std::vector<Vec3> kept;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Vec3& p = polygon[k];
    const Vec3& q = polygon[(k + 1) % polygon.size()];
    const double dp = dot(half_space.normal, p) - half_space.offset;
    const double dq = dot(half_space.normal, q) - half_space.offset;
    if (dp <= 0) kept.push_back(p);
    if ((dp < 0 && dq > 0) || (dp > 0 && dq < 0)) kept.push_back(p + (dp / (dp - dq)) * (q - p));
  }
  return kept;
}

std::vector<Vec3> polytope_face(const std::vector<HalfSpace>& half_spaces, std::size_t k,
                                const Vec3& centre, double extent) {
  const HalfSpace& plane = half_spaces[k];
  const Vec3 n = unit(plane.normal);
  const double height = (plane.offset - dot(plane.normal, centre)) / norm(plane.normal);
  if (std::abs(height) > extent) return {};
  const Vec3 foot = centre + height * n;
  // A square on the plane covering the polytope, counter-clockwise about n (u x v = n).
  const Vec3 axis = std::abs(n.x) < 0.6 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 u = unit(cross(n, axis)), v = cross(n, u);
  const double s = 2 * extent;
  std::vector<Vec3> face = {foot - s * u - s * v, foot + s * u - s * v, foot + s * u + s * v,
                            foot - s * u + s * v};
  for (std::size_t j = 0; j < half_spaces.size() && face.size() >= 3; ++j)
    if (j != k) face = clip_polygon(face, half_spaces[j]);
  if (face.size() < 3) return {};
  return face;
}

void add_polygon(Reconstruction& mesh, const std::vector<Vec3>& polygon, const Tessellation& t,
                 MaterialId front, MaterialId back) {
  for (std::size_t k = 1; k + 1 < polygon.size(); ++k)
    add_triangle(mesh, polygon[0], polygon[k], polygon[k + 1], t.longest, front, back);
}

int arc_steps(double radius, double angle, double tolerance) {
  const double step = 2 * std::acos((radius - tolerance) / (radius + tolerance));
  return std::max(1, int(std::ceil(std::abs(angle) / step)));
}

double straddle_radius(double radius, double step) { return 2 * radius / (1 + std::cos(step / 2)); }

void append_arc(std::vector<Vec3>& points, const Vec3& centre, double radius, double from,
                double to, int steps) {
  const double r = straddle_radius(radius, std::abs(to - from) / steps);
  for (int k = 0; k <= steps; ++k) {
    const double phi = from + (to - from) * k / steps;
    points.push_back(centre + Vec3{r * std::cos(phi), r * std::sin(phi), 0});
  }
}

void add_cylinder(Reconstruction& mesh, const CylinderPatch& patch, const Tessellation& t,
                  MaterialId front, MaterialId back) {
  const double angle = patch.phi1 - patch.phi0;
  const int steps = arc_steps(patch.radius, angle, t.tolerance);
  const double step = angle / steps, r = straddle_radius(patch.radius, step);
  const double height = std::max(r * step, t.longest / 2);
  const int layers = std::max(1, int(std::ceil((patch.z1 - patch.z0) / height)));
  const auto at = [&](int i, int j) {
    const double phi = patch.phi0 + step * i;
    return Vec3{patch.axis.x + r * std::cos(phi), patch.axis.y + r * std::sin(phi),
                patch.z0 + (patch.z1 - patch.z0) * j / layers};
  };
  for (int j = 0; j < layers; ++j)
    for (int i = 0; i < steps; ++i)
      add_quad(mesh, at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1), t.longest, front,
               back);
}

void add_annulus(Reconstruction& mesh, const AnnulusPatch& patch, const Tessellation& t,
                 MaterialId front, MaterialId back) {
  const double angle = patch.phi1 - patch.phi0;
  const int steps = arc_steps(patch.outer, angle, t.tolerance);
  const double step = angle / steps;
  const double inner = straddle_radius(patch.inner, step);
  const double outer = straddle_radius(patch.outer, step);
  const double width = std::max(outer * step, t.longest / 2);
  const int rings = std::max(1, int(std::ceil((outer - inner) / width)));
  const auto at = [&](int i, int j) {
    const double phi = patch.phi0 + step * i, r = inner + (outer - inner) * j / rings;
    return Vec3{r * std::cos(phi), r * std::sin(phi), patch.z};
  };
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < steps; ++i)
      add_quad(mesh, at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j), t.longest, front,
               back);
}

void add_polygon_minus_disk(Reconstruction& mesh, const std::vector<Vec3>& polygon,
                            const Vec3& hole, double radius, const Tessellation& t,
                            MaterialId front, MaterialId back) {
  const double tolerance = t.tolerance;
  const int steps = arc_steps(radius, tau, tolerance);
  const double r = straddle_radius(radius, tau / steps);
  // The circle's angles and the polygon's corners, so the outer boundary is the polygon's.
  std::vector<double> angles;
  for (int k = 0; k < steps; ++k) angles.push_back(tau * k / steps);
  for (const Vec3& p : polygon) {
    const double phi = std::atan2(p.y - hole.y, p.x - hole.x);
    angles.push_back(phi < 0 ? phi + tau : phi);
  }
  std::sort(angles.begin(), angles.end());
  angles.erase(
      std::unique(angles.begin(), angles.end(), [](double a, double b) { return b - a < 1e-12; }),
      angles.end());
  const Vec3 centre{hole.x, hole.y, polygon.front().z};
  const auto inner = [&](double phi) { return centre + r * Vec3{std::cos(phi), std::sin(phi), 0}; };
  const auto outer = [&](double phi) {
    const Vec3 u{std::cos(phi), std::sin(phi), 0};
    return centre + ray_exit(polygon, centre, u) * u;
  };
  for (std::size_t k = 0; k < angles.size(); ++k) {
    const double a = angles[k], b = k + 1 < angles.size() ? angles[k + 1] : angles[0] + tau;
    add_quad(mesh, inner(a), outer(a), outer(b), inner(b), t.longest, front, back);
  }
}

}  // namespace vamir::inline truth::detail
