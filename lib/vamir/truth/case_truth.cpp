#include "vamir/truth/case_truth.h"

#include <algorithm>
#include <cstdint>

#include "vamir/cases/models.h"
#include "vamir/error.h"

namespace vamir::inline truth {
namespace {

// spheres: radius k separates shell k + 1 (inside) from shell k + 2, the last one from empty.
TruthSurface spheres_truth() {
  TruthSurface t;
  const auto& radii = models::spheres_radii;
  for (std::size_t k = 0; k < radii.size(); ++k)
    t.spheres.push_back({models::spheres_centre, radii[k], MaterialId(k + 1),
                         k + 1 < radii.size() ? MaterialId(k + 2) : MaterialId(0)});
  return t;
}

// bubble: gas (0) inside the sphere and above the free surface, liquid (1) between; the free
// surface spans the unit square.
TruthSurface bubble_truth() {
  TruthSurface t;
  t.spheres.push_back({models::bubble_centre, models::bubble_radius, 0, 1});
  const double z = models::bubble_surface_z;
  t.mesh.points = {{0, 0, z}, {1, 0, z}, {1, 1, z}, {0, 1, z}};
  t.mesh.faces = {{{0, 1, 2}, 0, 1}, {{0, 2, 3}, 0, 1}};
  return t;
}

// letter-a: the glyph's contours as segments between background (0) and letter (1).
TruthSurface letter_truth() {
  TruthSurface t;
  t.dimension = 2;
  t.mesh.dimension = 2;
  for (const auto& contour : models::letter_a_outline()) {
    const auto first = std::uint32_t(t.mesh.points.size());
    t.mesh.points.insert(t.mesh.points.end(), contour.begin(), contour.end());
    const auto n = std::uint32_t(contour.size());
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t a = first + k, b = first + (k + 1) % n;
      t.mesh.faces.push_back({{a, b, b}, 0, 1});
    }
  }
  return t;
}

// heightfield: the terrain at the grid's x and y nodes, two triangles per footprint split along
// its (i, j)-(i+1, j+1) diagonal as the generator integrates it; water (0) over ground (1).
TruthSurface heightfield_truth(const Grid& grid) {
  TruthSurface t;
  const auto& x = grid.nodes[0];
  const auto& y = grid.nodes[1];
  const auto nx = std::uint32_t(x.size());
  for (const double yj : y)
    for (const double xi : x)
      t.mesh.points.push_back({xi, yj, models::heightfield_terrain(xi, yj)});
  for (std::uint32_t j = 0; j + 1 < y.size(); ++j)
    for (std::uint32_t i = 0; i + 1 < nx; ++i) {
      const std::uint32_t v00 = j * nx + i, v10 = v00 + 1, v01 = v00 + nx, v11 = v01 + 1;
      t.mesh.faces.push_back({{v00, v10, v11}, 0, 1});
      t.mesh.faces.push_back({{v00, v11, v01}, 0, 1});
    }
  return t;
}

int case_dimension(const std::string& name) { return name == "letter-a" ? 2 : 3; }

}  // namespace

std::vector<std::string> truth_case_names() {
  return {"spheres", "letter-a", "heightfield", "bubble"};
}

TruthSurface case_truth(const std::string& name, const Grid& grid) {
  const auto known = truth_case_names();
  if (std::find(known.begin(), known.end(), name) == known.end())
    throw UsageError("the case `" + name + "` has no closed-form truth; the cases with one are " +
                     comma_list(known));
  if (grid.dimension != case_dimension(name))
    throw UsageError("the case " + name + " is " + std::to_string(case_dimension(name)) +
                     "D, but the fractions are " + std::to_string(grid.dimension) + "D");
  if (name == "spheres") return spheres_truth();
  if (name == "bubble") return bubble_truth();
  if (name == "letter-a") return letter_truth();
  return heightfield_truth(grid);
}

}  // namespace vamir::inline truth
