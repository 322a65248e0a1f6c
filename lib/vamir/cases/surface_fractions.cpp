#include "vamir/cases/surface_fractions.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "vamir/cases/cases.h"
#include "vamir/cases/common.h"
#include "vamir/cases/detail/surface_fractions_nesting.h"
#include "vamir/error.h"
#include "vamir/metric/score.h"

namespace vamir::inline cases {
namespace {

constexpr MaterialId background = 0;

std::string point_text(const Vec3& p) {
  std::ostringstream out;
  out.precision(17);
  out << "(" << p.x << ", " << p.y << ", " << p.z << ")";
  return out.str();
}

void check_names(const std::vector<NamedSurface>& surfaces) {
  if (surfaces.empty()) throw UsageError("no surfaces given");
  std::set<std::string> seen{"background"};
  for (const NamedSurface& s : surfaces)
    if (!seen.insert(s.name).second)
      throw UsageError(s.source + ": the material name `" + s.name +
                       "` is taken (by another surface or the background)");
}

// Closed and consistently oriented: every edge used once in each direction, as the metric counts
// open edges; then outward, i.e. a positive enclosed volume.
void check_closed_outward(const NamedSurface& s) {
  if (s.mesh.dimension != 3 || s.mesh.faces.empty())
    throw InputError(s.source + ": the surface has no triangles");
  if (const auto edge = first_open_edge(s.mesh))
    throw InputError(
        s.source + ": the surface is not closed and consistently oriented at the edge " +
        point_text(s.mesh.points[(*edge)[0]]) + " - " + point_text(s.mesh.points[(*edge)[1]]) +
        " (a hole, or a face turned against its neighbours)");
  double volume = 0;
  for (const Face& f : s.mesh.faces)
    volume += dot(s.mesh.points[f.vertex[0]],
                  cross(s.mesh.points[f.vertex[1]], s.mesh.points[f.vertex[2]])) /
              6;
  if (!(volume > 0))
    throw InputError(s.source + ": the surface encloses a volume of " + std::to_string(volume) +
                     "; the rule is outward normals (a positive volume)");
}

Box bounding_box(const std::vector<NamedSurface>& surfaces) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Box box{{inf, inf, inf}, {-inf, -inf, -inf}};
  for (const NamedSurface& s : surfaces)
    for (const Face& f : s.mesh.faces)
      for (const std::uint32_t v : f.vertex)
        for (int a = 0; a < 3; ++a) {
          box.lo[a] = std::min(box.lo[a], s.mesh.points[v][a]);
          box.hi[a] = std::max(box.hi[a], s.mesh.points[v][a]);
        }
  return box;
}

// The fractions on `grid` of surfaces already checked.
Problem checked_fractions(const std::vector<NamedSurface>& surfaces, const Grid& grid) {
  Problem p;
  p.grid = grid;
  p.materials.push_back("background");
  for (const NamedSurface& s : surfaces) p.materials.push_back(s.name);
  const RegionVolumes volumes = region_volumes(p.grid, detail::later_wins_partition(surfaces));
  p.fractions = generators::collect_fractions(
      p.grid, p.material_count(), [&](const CellCoord& ijk, std::vector<MaterialFraction>& out) {
        const CellIndex c = p.grid.index(ijk);
        const double cell_volume = p.grid.cell_volume(c);
        double covered = 0;
        for (const MaterialFraction& e : volumes.cell(c)) {
          // The background's region is not closed (no domain boundary): it is what is left.
          if (e.material == background) continue;
          out.push_back({e.material, e.fraction / cell_volume});
          covered += e.fraction / cell_volume;
        }
        if (covered < 1) out.push_back({background, 1 - covered});
      });
  return p;
}

}  // namespace

Grid fitted_grid(const Box& bounds, const SurfaceGridOptions& options) {
  const int n = options.resolution, pad = options.padding;
  if (pad < 0 || n <= 2 * pad)
    throw UsageError("the resolution " + std::to_string(n) +
                     " leaves no cells inside a padding of " + std::to_string(pad) +
                     " cells on each side");
  const Vec3 extent = bounds.hi - bounds.lo;
  int longest = 0;
  for (int a = 0; a < 3; ++a) {
    if (!std::isfinite(extent[a]) || extent[a] < 0)
      throw UsageError("the surfaces' bounding box is empty or not finite");
    if (extent[a] > extent[longest]) longest = a;
  }
  if (!(extent[longest] > 0)) throw UsageError("the surfaces' bounding box has no extent");
  const double h = extent[longest] / (n - 2 * pad);
  CellCoord cells{};
  Vec3 origin;
  for (int a = 0; a < 3; ++a) {
    const int inner =
        a == longest ? n - 2 * pad : std::clamp(int(std::ceil(extent[a] / h)), 1, n - 2 * pad);
    cells[a] = inner + 2 * pad;
    origin[a] = (bounds.lo[a] + bounds.hi[a]) / 2 - cells[a] * h / 2;
  }
  const std::int64_t count = std::int64_t(cells[0]) * cells[1] * cells[2];
  check_memory(saturating_product(count, case_bytes_per_cell), options.memory, "generate mesh",
               "the fitted grid of " + std::to_string(count) + " cells");
  return make_uniform_grid(3, cells, origin, {h, h, h});
}

Problem surface_fractions(const std::vector<NamedSurface>& surfaces,
                          const SurfaceGridOptions& options) {
  check_names(surfaces);
  for (const NamedSurface& s : surfaces) check_closed_outward(s);
  return checked_fractions(surfaces, fitted_grid(bounding_box(surfaces), options));
}

Reconstruction surface_partition(const std::vector<NamedSurface>& surfaces) {
  check_names(surfaces);
  for (const NamedSurface& s : surfaces) check_closed_outward(s);
  return detail::later_wins_partition(surfaces);
}

Problem surface_fractions(const std::vector<NamedSurface>& surfaces, const Grid& grid) {
  if (grid.dimension != 3)
    throw UsageError("closed surfaces bound 3D solids; the grid given is " +
                     std::to_string(grid.dimension) + "D");
  check_names(surfaces);
  for (const NamedSurface& s : surfaces) check_closed_outward(s);
  return checked_fractions(surfaces, grid);
}

}  // namespace vamir::inline cases
