// junction: four materials meeting where two circular interfaces cross (paper Fig. 6, bottom).
// Every cell's parts are convex (disks and their lens cut by the cell) or differences of such,
// with areas in closed form (disks_rectangle_area).
#include <cmath>

#include "vamir/cases/common.h"
#include "vamir/cases/measure.h"
#include "vamir/cases/models.h"

namespace vamir::inline cases {

std::array<Disk, 2> models::junction_disks() {
  // Centres placed so the circles cross nearly at right angles, the first leaving the square
  // through its bottom and top, the second through its sides, and the second crossing far outside
  // the square.
  constexpr double centres[2][2] = {{-0.35, 0.55}, {0.45, -0.40}};
  std::array<Disk, 2> disks;
  for (int d = 0; d < 2; ++d) {
    const double x = centres[d][0], y = centres[d][1];
    disks[d] = {x, y, std::hypot(junction_point.x - x, junction_point.y - y)};
  }
  return disks;
}

namespace generators {

Problem junction_case(int resolution) {
  const std::array<Disk, 2> disks = models::junction_disks();
  Problem p;
  p.grid = unit_grid(2, resolution, "case junction");
  p.materials = {"outside", "first", "second", "both"};
  p.fractions = collect_fractions(
      p.grid, p.material_count(), [&](const CellCoord& c, std::vector<MaterialFraction>& out) {
        const Box b = p.grid.cell_box(c);
        const Rect cell{b.lo.x, b.lo.y, b.hi.x, b.hi.y};
        const double area = p.grid.cell_volume(c);
        const double first = disk_rectangle_area(cell, disks[0]) / area;
        const double second = disk_rectangle_area(cell, disks[1]) / area;
        const double both = disks_rectangle_area(cell, disks) / area;
        out = {{0, 1 - first - second + both}, {1, first - both}, {2, second - both}, {3, both}};
      });
  return p;
}

}  // namespace generators
}  // namespace vamir::cases
