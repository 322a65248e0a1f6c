// heightfield: water over a terrain on a flat rectilinear grid with thickening layers, after the
// paper's bathymetry case (section 6, Fig. 8: 258^2 x 10 cells). The terrain is piecewise linear
// on two triangles per footprint, so the ground below a level is integrated in closed form.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "vamir/cases/common.h"
#include "vamir/cases/models.h"

namespace vamir::inline cases {
namespace {

double bump(double x, double y, double cx, double cy, double sigma) {
  const double dx = x - cx, dy = y - cy;
  return std::exp(-(dx * dx + dy * dy) / (2 * sigma * sigma));
}

// The integral over a triangle of unit area of max(f, 0), f linear with vertex values f0, f1, f2.
// Where only one vertex is positive the region f > 0 is a corner triangle scaled by the two edge
// fractions t = f0 / (f0 - f1), f0 / (f0 - f2) with mean f0 / 3; where two are, it is the whole
// integral plus that of max(-f, 0) at the third.
double positive_part(double f0, double f1, double f2) {
  const auto corner = [](double f, double g, double h) {
    return f / (f - g) * (f / (f - h)) * f / 3;
  };
  const int positive = (f0 > 0) + (f1 > 0) + (f2 > 0);
  if (positive == 0) return 0;
  if (positive == 3) return (f0 + f1 + f2) / 3;
  if (positive == 1)
    return f0 > 0 ? corner(f0, f1, f2) : (f1 > 0 ? corner(f1, f2, f0) : corner(f2, f0, f1));
  const double whole = (f0 + f1 + f2) / 3;
  if (f0 <= 0) return whole + corner(-f0, -f1, -f2);
  if (f1 <= 0) return whole + corner(-f1, -f2, -f0);
  return whole + corner(-f2, -f0, -f1);
}

}  // namespace

double models::heightfield_terrain(double x, double y) {
  const double shape =
      0.5 + 0.3 * bump(x, y, 0.3, 0.35, 0.14) + 0.22 * bump(x, y, 0.72, 0.66, 0.1) -
      0.3 * bump(x, y, 0.62, 0.22, 0.11) +
      0.05 * std::sin(3 * std::numbers::pi * x) * std::sin(2 * std::numbers::pi * y);
  return heightfield_depth * shape;
}

std::vector<double> models::heightfield_z_nodes() {
  std::vector<double> z(heightfield_layers + 1);
  for (int k = 0; k <= heightfield_layers; ++k)
    z[k] = heightfield_depth * std::pow(double(k) / heightfield_layers, 1.5);
  z.back() = heightfield_depth;
  return z;
}

Problem generators::heightfield_case(int resolution) {
  using namespace models;
  const std::vector<double> xy = unit_nodes(resolution);
  Problem p;
  p.grid = make_grid(3, {xy, xy, heightfield_z_nodes()}, "case heightfield");
  p.materials = {"water", "ground"};
  const int nodes = resolution + 1;
  std::vector<double> height(std::size_t(nodes) * nodes);
  for (int j = 0; j < nodes; ++j)
    for (int i = 0; i < nodes; ++i)
      height[std::size_t(j) * nodes + i] = heightfield_terrain(xy[i], xy[j]);
  const auto& z = p.grid.nodes[2];
  p.fractions = collect_fractions(
      p.grid, p.material_count(), [&](const CellCoord& c, std::vector<MaterialFraction>& out) {
        const auto h = [&](int di, int dj) {
          return height[std::size_t(c[1] + dj) * nodes + c[0] + di];
        };
        const double h00 = h(0, 0), h10 = h(1, 0), h01 = h(0, 1), h11 = h(1, 1);
        const double lo = z[c[2]], hi = z[c[2] + 1];
        // The ground between two levels is the ground above the lower one minus that above the
        // upper; each footprint triangle is half the footprint.
        const auto above = [&](double level) {
          return 0.5 * (positive_part(h00 - level, h10 - level, h11 - level) +
                        positive_part(h00 - level, h11 - level, h01 - level));
        };
        const double low = std::min({h00, h10, h01, h11}), high = std::max({h00, h10, h01, h11});
        const double ground =
            low >= hi ? 1 : (high <= lo ? 0 : (above(lo) - above(hi)) / (hi - lo));
        out = {{0, 1 - ground}, {1, ground}};
      });
  return p;
}

}  // namespace vamir::cases
