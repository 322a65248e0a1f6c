#pragma once
// Exact measures of simple solids inside axis-aligned cells: the building blocks of the analytic
// cases (balls, disks, cylinders). World units throughout.
#include <span>

#include "vamir/grid.h"
#include "vamir/vec.h"

namespace vamir::inline cases {

/// Volume of the intersection of the ball (centre, radius) with an axis-aligned box.
/// Closed form: inclusion-exclusion over the box's corners of the volume of the ball beyond
/// three coordinate planes, evaluated in extended precision. The absolute error is about
/// 1e-19 radius^3 per corner term, so relative to the box volume it is about
/// 1e-19 (radius / box edge)^3: below 1e-12 while the box edge is at least 0.5% of the radius.
/// \pre radius >= 0; box.lo <= box.hi componentwise.
double ball_box_volume(const Vec3& centre, double radius, const Box& box);

/// A disk in the plane (world units).
struct Disk {
  double x = 0, y = 0, radius = 0;
};

/// An axis-aligned rectangle [x0, x1] x [y0, y1] (world units).
struct Rect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

/// Area of the intersection of a rectangle with every disk of `disks` (a convex region), by
/// Green's theorem over its boundary: the parts of the rectangle's edges inside every disk and the
/// arcs of each circle inside the rectangle and the other disks, each integrated in closed form
/// in coordinates local to the rectangle. The error is a few ulps of the rectangle's area (times
/// radius / rectangle size for circles much larger than the rectangle).
/// \pre x0 <= x1, y0 <= y1; radii >= 0.
double disks_rectangle_area(const Rect& rect, std::span<const Disk> disks);

/// Area of the intersection of a rectangle with one disk.
double disk_rectangle_area(const Rect& rect, const Disk& disk);

}  // namespace vamir::cases
