#include "vamir/truth/detail/model_truths.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "vamir/cases/models.h"
#include "vamir/truth/detail/tessellation.h"

namespace vamir::inline truth::detail {
namespace {

using models::SwirlerBlade;
using models::SwirlerModel;

constexpr double pi = std::numbers::pi;

// A point of the plane of `axis` at `level`, (b, c) the next two axes in cyclic order.
Vec3 on_plane(int axis, double level, double b, double c) {
  Vec3 p;
  p[axis] = level;
  p[(axis + 1) % 3] = b;
  p[(axis + 2) % 3] = c;
  return p;
}

// The unit cube's six half-spaces.
std::vector<HalfSpace> unit_cube() {
  std::vector<HalfSpace> cube;
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 n;
    n[axis] = 1;
    cube.push_back({n, 1});
    cube.push_back({-n, 0});
  }
  return cube;
}

// The half-spaces of site i's Voronoi region: the cube's, then the bisectors towards every other
// site in index order (the generator's region_volume cuts by the same planes).
std::vector<HalfSpace> voronoi_region(const std::vector<Vec3>& sites, int i) {
  std::vector<HalfSpace> region = unit_cube();
  for (int j = 0; j < int(sites.size()); ++j) {
    if (j == i) continue;
    const Vec3 normal = sites[j] - sites[i];
    region.push_back({normal, dot(normal, (sites[i] + sites[j]) * 0.5)});
  }
  return region;
}

// The angles in [0, 2 pi) at which the circle of `disk` crosses the lines x = 0, x = 1, y = 0,
// y = 1 and the circle of `other`.
std::vector<double> circle_events(const Disk& disk, const Disk& other) {
  std::vector<double> angles{0};
  const auto add = [&](double phi) { angles.push_back(std::fmod(phi + 4 * pi, 2 * pi)); };
  for (const double level : {0.0, 1.0}) {
    if (const double c = (level - disk.x) / disk.radius; std::abs(c) <= 1) {
      add(std::acos(c));
      add(-std::acos(c));
    }
    if (const double s = (level - disk.y) / disk.radius; std::abs(s) <= 1) {
      add(std::asin(s));
      add(pi - std::asin(s));
    }
  }
  const double dx = other.x - disk.x, dy = other.y - disk.y, d = std::hypot(dx, dy);
  const double a = (d * d + disk.radius * disk.radius - other.radius * other.radius) / (2 * d);
  if (std::abs(a) <= disk.radius) {
    add(std::atan2(dy, dx) + std::acos(a / disk.radius));
    add(std::atan2(dy, dx) - std::acos(a / disk.radius));
  }
  std::sort(angles.begin(), angles.end());
  return angles;
}

bool in_disk(const Disk& d, double x, double y) { return std::hypot(x - d.x, y - d.y) < d.radius; }

MaterialId junction_material(const std::array<Disk, 2>& disks, double x, double y) {
  return MaterialId(int(in_disk(disks[0], x, y)) + 2 * int(in_disk(disks[1], x, y)));
}

void add_segment(Reconstruction& mesh, const Vec3& p, const Vec3& q, MaterialId front,
                 MaterialId back) {
  mesh.points.push_back(p);
  mesh.points.push_back(q);
  const auto b = std::uint32_t(mesh.points.size() - 1);
  mesh.faces.push_back({{b - 1, b, b}, front, back});
}

// Circle k's arcs inside the square, counter-clockwise, so the front (right) is outside it.
void add_junction_circle(Reconstruction& mesh, const std::array<Disk, 2>& disks, int k,
                         double tolerance) {
  const Disk& disk = disks[k];
  const std::vector<double> events = circle_events(disk, disks[1 - k]);
  for (std::size_t e = 0; e < events.size(); ++e) {
    const double a = events[e], b = e + 1 < events.size() ? events[e + 1] : 2 * pi;
    if (b - a < 1e-15) continue;
    const double mx = disk.x + disk.radius * std::cos(0.5 * (a + b));
    const double my = disk.y + disk.radius * std::sin(0.5 * (a + b));
    if (mx < 0 || mx > 1 || my < 0 || my > 1) continue;
    // Material bit k is disk k's: inside this circle bit k is set, on both sides the other's.
    const MaterialId bit = MaterialId(1 << k);
    const MaterialId other_bit = in_disk(disks[1 - k], mx, my) ? MaterialId(1 << (1 - k)) : 0;
    std::vector<Vec3> arc;
    append_arc(arc, {disk.x, disk.y, 0}, disk.radius, a, b,
               arc_steps(disk.radius, b - a, tolerance));
    for (std::size_t i = 0; i + 1 < arc.size(); ++i)
      add_segment(mesh, arc[i], arc[i + 1], other_bit, MaterialId(bit | other_bit));
  }
}

// The square's edges, counter-clockwise (inside on the left, the back), split where the circles
// cross them.
void add_square_edges(Reconstruction& mesh, const std::array<Disk, 2>& disks) {
  const std::array<Vec3, 4> corners = {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{0, 1, 0}};
  for (int s = 0; s < 4; ++s) {
    const Vec3 p = corners[s], q = corners[(s + 1) % 4];
    std::vector<double> cuts{0, 1};
    for (const Disk& d : disks) {
      // |p + t (q - p) - c|^2 = r^2 on the unit-length edge.
      const Vec3 u = q - p, w = p - Vec3{d.x, d.y, 0};
      const double b = dot(u, w), disc = b * b - (dot(w, w) - d.radius * d.radius);
      if (disc < 0) continue;
      for (const double t : {-b - std::sqrt(disc), -b + std::sqrt(disc)})
        if (t > 0 && t < 1) cuts.push_back(t);
    }
    std::sort(cuts.begin(), cuts.end());
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
      const Vec3 a = p + cuts[i] * (q - p), b = p + cuts[i + 1] * (q - p), m = (a + b) * 0.5;
      add_segment(mesh, a, b, outside_material, junction_material(disks, m.x, m.y));
    }
  }
}

// The screen's top or bottom face: the quarter disk r < ring_inner minus the holes, one lattice
// square (of the holes' pitch) at a time, each clipped by the disk's straddling polygon.
void add_screen_face(Reconstruction& mesh, const SwirlerModel& m, const std::vector<Disk>& holes,
                     double z, MaterialId front, MaterialId back, const Tessellation& t) {
  const int steps = arc_steps(m.ring_inner, pi / 2, t.tolerance);
  const double step = pi / 2 / steps, r = straddle_radius(m.ring_inner, step);
  std::vector<HalfSpace> disk;
  for (int k = 0; k < steps; ++k) {
    const double phi = (k + 0.5) * step;
    disk.push_back({{std::cos(phi), std::sin(phi), 0}, r * std::cos(step / 2)});
  }
  const double p = m.hole_pitch;
  for (int j = 0; j * p < r; ++j)
    for (int i = 0; i * p < r; ++i) {
      std::vector<Vec3> square = {{i * p, j * p, z},
                                  {(i + 1) * p, j * p, z},
                                  {(i + 1) * p, (j + 1) * p, z},
                                  {i * p, (j + 1) * p, z}};
      for (const HalfSpace& h : disk)
        if (square.size() >= 3) square = clip_polygon(square, h);
      if (square.size() < 3) continue;
      const Vec3 centre{(i + 0.5) * p, (j + 0.5) * p, z};
      const auto hole = std::find_if(holes.begin(), holes.end(), [&](const Disk& d) {
        return std::abs(d.x - centre.x) < 1e-12 && std::abs(d.y - centre.y) < 1e-12;
      });
      if (hole == holes.end())
        add_polygon(mesh, square, t, front, back);
      else
        add_polygon_minus_disk(mesh, square, centre, hole->radius, t, front, back);
    }
}

// The part of a face in the quadrant x, y >= 0 of the domain (the blades of the full circle
// outside it are not the case's).
void add_in_quadrant(Reconstruction& mesh, std::vector<Vec3> face, const Tessellation& t,
                     MaterialId front, MaterialId back) {
  for (const HalfSpace& h : {HalfSpace{{-1, 0, 0}, 0}, HalfSpace{{0, -1, 0}, 0}})
    if (face.size() >= 3) face = clip_polygon(face, h);
  if (face.size() >= 3) add_polygon(mesh, face, t, front, back);
}

// One blade: its hull's faces outside the ring's polygon, each cut into the convex pieces of the
// polygon's complement (outside side i and inside sides 0 .. i - 1), and the polygon's sides
// inside the hull. Gas (0) in front.
void add_blade(Reconstruction& mesh, const SwirlerBlade& blade, const Tessellation& t) {
  const Vec3 centre = (blade.bounds.lo + blade.bounds.hi) * 0.5;
  const double extent = norm(blade.bounds.hi - blade.bounds.lo);
  const auto& sides = blade.ring_sides;
  for (std::size_t k = 0; k < blade.hull.size(); ++k) {
    const std::vector<Vec3> face = polytope_face(blade.hull, k, centre, extent);
    for (std::size_t i = 0; i < sides.size() && face.size() >= 3; ++i) {
      std::vector<Vec3> piece = clip_polygon(face, {-sides[i].normal, -sides[i].offset});
      for (std::size_t j = 0; j < i && piece.size() >= 3; ++j)
        piece = clip_polygon(piece, sides[j]);
      add_in_quadrant(mesh, piece, t, 0, 1);
    }
  }
  for (std::size_t i = 0; i < sides.size(); ++i) {
    std::vector<HalfSpace> inner = blade.hull;
    inner.insert(inner.end(), sides.begin(), sides.end());
    const std::vector<Vec3> side = polytope_face(inner, blade.hull.size() + i, centre, extent);
    // The side's normal points out of the polygon, into the blade: the solid is in front.
    add_in_quadrant(mesh, side, t, 1, 0);
  }
}

}  // namespace

TruthSurface sphere_box_truth(const Tessellation& t) {
  using namespace models;
  constexpr MaterialId empty = 0, box = 1, sphere = 2;
  TruthSurface truth;
  const Vec3 c = sphere_box_centre;
  const double r = sphere_box_radius;
  // The box's high faces pass through the centre, so its part of the sphere is one octant.
  for (int octant = 0; octant < 8; ++octant)
    truth.spheres.push_back({c,
                             r,
                             sphere,
                             octant == 0 ? box : empty,
                             {octant & 1 ? 1 : -1, octant & 2 ? 1 : -1, octant & 4 ? 1 : -1}});
  const Box& b = sphere_box_box;
  const int steps = arc_steps(r, pi / 2, t.tolerance);
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    // The low face, counter-clockwise about -axis, whole: the ball does not reach it.
    add_polygon(
        truth.mesh,
        {on_plane(axis, b.lo[axis], b.lo[u], b.lo[v]), on_plane(axis, b.lo[axis], b.lo[u], b.hi[v]),
         on_plane(axis, b.lo[axis], b.hi[u], b.hi[v]),
         on_plane(axis, b.lo[axis], b.hi[u], b.lo[v])},
        t, empty, box);
    // The high face through the ball's centre, counter-clockwise about +axis, minus the quarter
    // disk about its corner (the centre), a fan from the opposite corner.
    std::vector<Vec3> face = {on_plane(axis, b.hi[axis], b.lo[u], b.lo[v]),
                              on_plane(axis, b.hi[axis], b.hi[u], b.lo[v])};
    std::vector<Vec3> arc;
    append_arc(arc, {c[u], c[v], 0}, r, -pi / 2, -pi, steps);
    for (const Vec3& q : arc) face.push_back(on_plane(axis, b.hi[axis], q.x, q.y));
    face.push_back(on_plane(axis, b.hi[axis], b.lo[u], b.hi[v]));
    add_polygon(truth.mesh, face, t, empty, box);
  }
  return truth;
}

TruthSurface junction_truth(const Tessellation& t) {
  const std::array<Disk, 2> disks = models::junction_disks();
  TruthSurface truth;
  truth.dimension = truth.mesh.dimension = 2;
  for (int k = 0; k < 2; ++k) add_junction_circle(truth.mesh, disks, k, t.tolerance);
  add_square_edges(truth.mesh, disks);
  return truth;
}

TruthSurface swirler_truth(const Tessellation& t) {
  const SwirlerModel& m = models::swirler_model;
  constexpr MaterialId gas = 0, burner = 1;
  constexpr double quarter = pi / 2;
  TruthSurface truth;
  Reconstruction& mesh = truth.mesh;
  const auto cylinder = [&](double r, double z0, double z1, MaterialId front, MaterialId back) {
    add_cylinder(mesh, {{0, 0, 0}, r, 0, quarter, z0, z1}, t, front, back);
  };
  const auto annulus = [&](double z, double r0, double r1, MaterialId front, MaterialId back) {
    add_annulus(mesh, {z, r0, r1, 0, quarter}, t, front, back);
  };
  // Front is outside a cylinder and above an annulus.
  cylinder(m.shell_outer, m.shell_bottom, m.shell_top, gas, burner);
  cylinder(m.shell_inner, m.shell_bottom, m.shell_top, burner, gas);
  annulus(m.shell_bottom, m.shell_inner, m.shell_outer, burner, gas);
  cylinder(m.ring_outer, m.ring_bottom, m.ring_top, gas, burner);
  cylinder(m.ring_inner, m.ring_bottom, m.screen_bottom, burner, gas);
  cylinder(m.ring_inner, m.screen_top, m.ring_top, burner, gas);
  annulus(m.ring_top, m.ring_inner, m.ring_outer, gas, burner);
  annulus(m.ring_bottom, m.ring_inner, m.ring_outer, burner, gas);
  const std::vector<Disk> holes = models::swirler_holes(m);
  add_screen_face(mesh, m, holes, m.screen_top, gas, burner, t);
  add_screen_face(mesh, m, holes, m.screen_bottom, burner, gas, t);
  for (const Disk& h : holes)
    add_cylinder(mesh, {{h.x, h.y, 0}, h.radius, 0, 2 * pi, m.screen_bottom, m.screen_top}, t,
                 burner, gas);
  for (const SwirlerBlade& blade : models::swirler_blades(m)) add_blade(mesh, blade, t);
  return truth;
}

TruthSurface voronoi_truth(int sites, std::uint64_t seed, const Tessellation& t) {
  const std::vector<Vec3> s = models::voronoi_sites(sites, seed);
  const Vec3 centre{0.5, 0.5, 0.5};
  TruthSurface truth;
  for (int i = 0; i < sites; ++i) {
    const std::vector<HalfSpace> region = voronoi_region(s, i);
    for (std::size_t k = 0; k < region.size(); ++k) {
      // Half-space 6 + n is the bisector towards site n (n < i) or n + 1.
      const int j = k < 6 ? outside_material : int(k) - 6 + (int(k) - 6 >= i);
      if (j != outside_material && j < i) continue;
      add_polygon(truth.mesh, polytope_face(region, k, centre, 1.0), t, MaterialId(j), i);
    }
  }
  return truth;
}

std::vector<double> voronoi_volumes(int sites, std::uint64_t seed) {
  const std::vector<Vec3> s = models::voronoi_sites(sites, seed);
  std::vector<double> volumes;
  for (int i = 0; i < sites; ++i)
    volumes.push_back(clipped_box_volume({{0, 0, 0}, {1, 1, 1}}, voronoi_region(s, i)));
  return volumes;
}

}  // namespace vamir::inline truth::detail
