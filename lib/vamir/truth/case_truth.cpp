#include "vamir/truth/case_truth.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "vamir/cases/cases.h"
#include "vamir/cases/models.h"
#include "vamir/error.h"
#include "vamir/truth/detail/model_truths.h"
#include "vamir/truth/interface_distance.h"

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

int case_dimension(const std::string& name) {
  return name == "letter-a" || name == "junction" ? 2 : 3;
}

// Each material's volume in the problem (world units).
std::vector<double> material_volumes(const Problem& problem) {
  std::vector<double> volumes(problem.material_count(), 0.0);
  const CellCoord n = problem.grid.cells();
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const CellCoord c{i, j, k};
        const double volume = problem.grid.cell_volume(c);
        for (const MaterialFraction& f : problem.fractions.cell(problem.grid.index(c)))
          volumes[f.material] += f.fraction * volume;
      }
  return volumes;
}

TruthSurface checked_voronoi_truth(const Problem& problem, std::uint64_t seed,
                                   const detail::Tessellation& t) {
  const int sites = problem.material_count();
  const std::vector<double> expected = detail::voronoi_volumes(sites, seed);
  const std::vector<double> given = material_volumes(problem);
  for (int i = 0; i < sites; ++i)
    if (std::abs(given[i] - expected[i]) > 1e-9)
      throw InputError("--truth case:voronoi: material " + std::to_string(i) + " fills " +
                       std::to_string(given[i]) + " of the domain, but site " + std::to_string(i) +
                       "'s region of " + std::to_string(sites) + " sites drawn with seed " +
                       std::to_string(seed) + " fills " + std::to_string(expected[i]) +
                       "; the fractions are not that case (give case:voronoi:SEED for another "
                       "seed)");
  return detail::voronoi_truth(sites, seed, t);
}

}  // namespace

std::vector<std::string> truth_case_names() { return case_names(); }

TruthSurface case_truth(const std::string& name, const Problem& problem,
                        const CaseTruthOptions& options) {
  const Grid& grid = problem.grid;
  const auto known = truth_case_names();
  if (std::find(known.begin(), known.end(), name) == known.end())
    throw UsageError("no case `" + name + "`; the cases are " + comma_list(known));
  if (grid.dimension != case_dimension(name))
    throw UsageError("the case " + name + " is " + std::to_string(case_dimension(name)) +
                     "D, but the fractions are " + std::to_string(grid.dimension) + "D");
  if (name == "spheres") return spheres_truth();
  if (name == "bubble") return bubble_truth();
  if (name == "letter-a") return letter_truth();
  if (name == "heightfield") return heightfield_truth(grid);
  // Triangles up to half a cell wide: four times the default sample spacing.
  const double width = mean_cell_width(grid);
  const detail::Tessellation t{truth_tolerance_cells * width, width / 2};
  if (name == "voronoi") return checked_voronoi_truth(problem, options.random_seed, t);
  if (name == "sphere-box") return detail::sphere_box_truth(t);
  if (name == "junction") return detail::junction_truth(t);
  return detail::swirler_truth(t);
}

}  // namespace vamir::inline truth
