// sphere-box, spheres and bubble: balls, boxes and a half-space, all with exact cell volumes
// (ball_box_volume) (paper section 6, Figs. 7 and 10).
#include <algorithm>

#include "vamir/cases/common.h"
#include "vamir/cases/measure.h"
#include "vamir/cases/models.h"

namespace vamir::inline cases::generators {
namespace {

double overlap(double lo0, double hi0, double lo1, double hi1) {
  return std::max(0.0, std::min(hi0, hi1) - std::max(lo0, lo1));
}

// The box common to two boxes; empty boxes get zero extent.
Box common_box(const Box& a, const Box& b) {
  Box c;
  for (int axis = 0; axis < 3; ++axis) {
    c.lo[axis] = std::max(a.lo[axis], b.lo[axis]);
    c.hi[axis] = std::max(c.lo[axis], std::min(a.hi[axis], b.hi[axis]));
  }
  return c;
}

double volume_of(const Box& b) { return (b.hi.x - b.lo.x) * (b.hi.y - b.lo.y) * (b.hi.z - b.lo.z); }

}  // namespace

Problem sphere_box_case(int resolution) {
  using namespace models;
  Problem p;
  p.grid = unit_grid(3, resolution, "case sphere-box");
  p.materials = {"empty", "box", "sphere"};
  p.fractions = collect_fractions(
      p.grid, p.material_count(), [&](const CellCoord& c, std::vector<MaterialFraction>& out) {
        const Box cell = p.grid.cell_box(c);
        const double volume = p.grid.cell_volume(c);
        const Box in_box = common_box(cell, sphere_box_box);
        const double sphere = ball_box_volume(sphere_box_centre, sphere_box_radius, cell) / volume;
        const double box =
            (volume_of(in_box) - ball_box_volume(sphere_box_centre, sphere_box_radius, in_box)) /
            volume;
        out = {{0, 1 - sphere - box}, {1, box}, {2, sphere}};
      });
  return p;
}

Problem spheres_case(int resolution) {
  using namespace models;
  Problem p;
  p.grid = unit_grid(3, resolution, "case spheres");
  p.materials = {"empty", "shell1", "shell2", "shell3", "shell4", "shell5"};
  p.fractions = collect_fractions(
      p.grid, p.material_count(), [&](const CellCoord& c, std::vector<MaterialFraction>& out) {
        const Box cell = p.grid.cell_box(c);
        const double volume = p.grid.cell_volume(c);
        double inner = 0;
        for (std::size_t i = 0; i < spheres_radii.size(); ++i) {
          const double ball = ball_box_volume(spheres_centre, spheres_radii[i], cell) / volume;
          out.push_back({MaterialId(i + 1), ball - inner});
          inner = ball;
        }
        out.push_back({0, 1 - inner});
      });
  return p;
}

Problem bubble_case(int resolution) {
  using namespace models;
  Problem p;
  p.grid = unit_grid(3, resolution, "case bubble");
  p.materials = {"gas", "liquid"};
  p.fractions = collect_fractions(
      p.grid, p.material_count(), [&](const CellCoord& c, std::vector<MaterialFraction>& out) {
        const Box cell = p.grid.cell_box(c);
        const double volume = p.grid.cell_volume(c);
        // The bubble lies wholly below the surface, so the liquid is the part below it minus the
        // ball.
        const double below = (cell.hi.x - cell.lo.x) * (cell.hi.y - cell.lo.y) *
                             overlap(cell.lo.z, cell.hi.z, 0.0, bubble_surface_z);
        const double liquid =
            (below - ball_box_volume(bubble_centre, bubble_radius, cell)) / volume;
        out = {{0, 1 - liquid}, {1, liquid}};
      });
  return p;
}

}  // namespace vamir::cases::generators
