// swirler: a constructive solid after the paper's low-swirl burner (section 6, Fig. 9), with
// features thinner than a cell. Every part has an exact cell volume and the parts are disjoint,
// so the solid's fraction is their sum: the shell and ring are annuli times height ranges and the
// screen a disk minus its holes times a height range (disks_rectangle_area); each blade is a
// convex polytope minus its part inside the ring's polygon (ConvexPolytope).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "vamir/cases/common.h"
#include "vamir/cases/models.h"
#include "vamir/cases/polytope.h"

namespace vamir::inline cases {
namespace {

double overlap(double lo0, double hi0, double lo1, double hi1) {
  return std::max(0.0, std::min(hi0, hi1) - std::max(lo0, lo1));
}

bool boxes_overlap(const Box& a, const Box& b) {
  for (int axis = 0; axis < 3; ++axis)
    if (a.hi[axis] <= b.lo[axis] || b.hi[axis] <= a.lo[axis]) return false;
  return true;
}

Vec3 horizontal(double angle) { return {std::cos(angle), std::sin(angle), 0}; }

double annulus_area(const Rect& rect, double inner, double outer) {
  return disk_rectangle_area(rect, {0, 0, outer}) - disk_rectangle_area(rect, {0, 0, inner});
}

double blade_volume(const Box& cell, const models::SwirlerBlade& blade) {
  if (!boxes_overlap(cell, blade.bounds)) return 0;
  ConvexPolytope hull(cell);
  for (const HalfSpace& h : blade.hull) {
    hull.clip(h);
    if (hull.empty()) return 0;
  }
  const double whole = hull.volume();
  for (const HalfSpace& h : blade.ring_sides) {
    hull.clip(h);
    if (hull.empty()) return whole;
  }
  return whole - hull.volume();
}

}  // namespace

std::vector<models::SwirlerBlade> models::swirler_blades(const SwirlerModel& m) {
  const double step = 2 * std::numbers::pi / m.wall_polygon_sides;
  const double centre_z = 0.5 * (m.ring_bottom + m.ring_top);
  const double cos_b = std::cos(m.blade_angle), sin_b = std::sin(m.blade_angle);
  // A blade at height z is a strip along its radial line, shifted sideways by tan(angle) (z -
  // centre_z) and t / (2 cos(angle)) wide on each side: `reach` bounds its sideways extent, and
  // at radius r its points lie within asin(reach / r) of its azimuth. Only the polygon sides
  // within that angle (plus one) can cut it.
  const double reach =
      (sin_b * 0.5 * (m.ring_top - m.ring_bottom) + 0.5 * m.blade_thickness) / cos_b;
  const double shell_inradius = m.shell_inner * std::cos(step / 2);
  const double shell_spread = std::asin(std::min(1.0, reach / shell_inradius));
  const double ring_spread = std::asin(std::min(1.0, reach / m.ring_outer));
  std::vector<SwirlerBlade> blades(m.blades);
  for (int k = 0; k < m.blades; ++k) {
    const double azimuth = (k + 0.5) * 2 * std::numbers::pi / m.blades;
    const Vec3 radial = horizontal(azimuth),
               tangential = horizontal(azimuth + std::numbers::pi / 2);
    const Vec3 normal = -cos_b * tangential + Vec3{0, 0, sin_b};
    SwirlerBlade& blade = blades[k];
    blade.hull = {{normal, sin_b * centre_z + 0.5 * m.blade_thickness},
                  {-normal, -sin_b * centre_z + 0.5 * m.blade_thickness},
                  {{0, 0, 1}, m.ring_top},
                  {{0, 0, -1}, -m.ring_bottom},
                  // The blade's side of the axis; its points within this distance of the axis
                  // plane lie inside the ring's circle, so this cut only tightens the hull.
                  {-radial, -m.ring_outer * std::cos(ring_spread)}};
    // Inscribed polygon: vertices at angles i step, side i between vertices i and i + 1.
    for (int i = int(std::floor((azimuth - shell_spread) / step)) - 1;
         i <= int(std::floor((azimuth + shell_spread) / step)) + 1; ++i)
      blade.hull.push_back({horizontal((i + 0.5) * step), shell_inradius});
    // Circumscribed polygon: side i touches the ring at angle i step.
    for (int i = int(std::round((azimuth - ring_spread) / step)) - 1;
         i <= int(std::round((azimuth + ring_spread) / step)) + 1; ++i)
      blade.ring_sides.push_back({horizontal(i * step), m.ring_outer});
    ConvexPolytope hull(Box{{-1, -1, 0}, {1, 1, 1}});
    for (const HalfSpace& h : blade.hull) hull.clip(h);
    blade.bounds = hull.bounds();
  }
  return blades;
}

std::vector<Disk> models::swirler_holes(const SwirlerModel& m) {
  std::vector<Disk> holes;
  const double limit = m.ring_inner - m.hole_margin - m.hole_radius;
  for (int j = 0; (j + 0.5) * m.hole_pitch <= limit; ++j)
    for (int i = 0; (i + 0.5) * m.hole_pitch <= limit; ++i) {
      const double x = (i + 0.5) * m.hole_pitch, y = (j + 0.5) * m.hole_pitch;
      if (std::hypot(x, y) <= limit) holes.push_back({x, y, m.hole_radius});
    }
  return holes;
}

Problem generators::swirler_case(int resolution) {
  const models::SwirlerModel& m = models::swirler_model;
  const std::vector<models::SwirlerBlade> blades = models::swirler_blades(m);
  const std::vector<Disk> holes = models::swirler_holes(m);
  Problem p;
  p.grid = unit_grid(3, resolution, "case swirler");
  p.materials = {"gas", "burner"};
  p.fractions = collect_fractions(
      p.grid, p.material_count(), [&](const CellCoord& c, std::vector<MaterialFraction>& out) {
        const Box cell = p.grid.cell_box(c);
        const Rect rect{cell.lo.x, cell.lo.y, cell.hi.x, cell.hi.y};
        double solid = 0;
        if (const double h = overlap(cell.lo.z, cell.hi.z, m.shell_bottom, m.shell_top); h > 0)
          solid += h * annulus_area(rect, m.shell_inner, m.shell_outer);
        if (const double h = overlap(cell.lo.z, cell.hi.z, m.ring_bottom, m.ring_top); h > 0) {
          solid += h * annulus_area(rect, m.ring_inner, m.ring_outer);
          for (const models::SwirlerBlade& blade : blades) solid += blade_volume(cell, blade);
        }
        if (const double h = overlap(cell.lo.z, cell.hi.z, m.screen_bottom, m.screen_top); h > 0) {
          double area = disk_rectangle_area(rect, {0, 0, m.ring_inner});
          for (const Disk& hole : holes) area -= disk_rectangle_area(rect, hole);
          solid += h * area;
        }
        const double burner = solid / p.grid.cell_volume(c);
        out = {{0, 1 - burner}, {1, burner}};
      });
  return p;
}

}  // namespace vamir::cases
