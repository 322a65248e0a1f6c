// The registry of the analytic cases: names, descriptions, defaults and the checks that run before
// anything is allocated. The generators live in cases_*.cpp; notes on accuracy:
// - sphere-box, spheres, bubble: closed-form ball-box volumes (cases_measure.h) with an error of
//   about 1e-19 (radius / cell edge)^3 of a cell: below 1e-14 at the default resolutions, 1e-12
//   at 512^3.
// - letter-a, junction, heightfield, voronoi, swirler: exact for their model (the glyph's polygon,
//   disks, the piecewise-linear terrain, convex polytopes and disks) to rounding, about 1e-15 of
//   a cell.
#include "vamir/cases/cases.h"

#include <array>
#include <string_view>

#include "vamir/cases/common.h"
#include "vamir/cases/models.h"
#include "vamir/error.h"
#include "vamir/limits.h"
#include "vamir/validate.h"

namespace vamir::inline cases {
namespace {

// How the resolution N sizes a case's grid.
enum class Shape {
  square,   ///< N^2 cells
  cube,     ///< N^3 cells
  layered,  ///< N^2 x heightfield_layers cells
};

struct CaseSize {
  int resolution;
  int materials;
  std::uint64_t seed;
};

struct CaseEntry {
  std::string_view name;
  std::string_view description;
  Shape shape;
  int default_resolution;
  int materials;  ///< fixed material count; 0: chosen by CaseOptions::materials
  Problem (*make)(const CaseSize&);
};

constexpr int default_voronoi_sites = 8;

constexpr std::array<CaseEntry, 8> entries = {{
    {"sphere-box",
     "a box (0.2..0.6)^3 and a ball (centre 0.6, radius 0.2) that wins where they overlap; "
     "materials empty, box, sphere; 64^3 cells",
     Shape::cube, 64, 3,
     [](const CaseSize& s) { return generators::sphere_box_case(s.resolution); }},
    {"spheres",
     "five concentric spheres about (0.5, 0.5, 0.5), radii (1, 2.25, 3.5, 4.75, 6) / 13; "
     "materials empty, shell1 (the inner ball) .. shell5; 64^3 cells",
     Shape::cube, 64, 6, [](const CaseSize& s) { return generators::spheres_case(s.resolution); }},
    {"letter-a",
     "the serif capital A of DejaVu Serif, 0.9 wide, with its counter as a hole; materials "
     "background, letter; 20^2 cells",
     Shape::square, 20, 2,
     [](const CaseSize& s) { return generators::letter_a_case(s.resolution); }},
    {"junction",
     "two circles crossing near the square's centre, inside the centre cell of the 20^2 grid, "
     "four materials meeting there: outside, first, second, both; 20^2 cells",
     Shape::square, 20, 4,
     [](const CaseSize& s) { return generators::junction_case(s.resolution); }},
    {"heightfield",
     "water over a terrain of smooth bumps (linear between grid nodes) in [0,1]^2 x [0,0.1], "
     "layers thickening upwards; materials water, ground; 258^2 x 10 cells (--res sets x and y)",
     Shape::layered, 258, 2,
     [](const CaseSize& s) { return generators::heightfield_case(s.resolution); }},
    {"swirler",
     "a quarter burner: cylindrical shell, thin ring, perforated screen and angled blades thinner "
     "than a cell; materials gas, burner; 64^3 cells",
     Shape::cube, 64, 2, [](const CaseSize& s) { return generators::swirler_case(s.resolution); }},
    {"bubble",
     "a gas bubble (radius 0.25) under a liquid free surface at z = 0.72, the film 0.02 thick; "
     "materials gas, liquid; 64^3 cells",
     Shape::cube, 64, 2, [](const CaseSize& s) { return generators::bubble_case(s.resolution); }},
    {"voronoi",
     "the Voronoi regions of K random sites (--materials K, default 8; --seed), material i being "
     "site i's region (region0, ...); 32^3 cells",
     Shape::cube, 32, 0,
     [](const CaseSize& s) { return generators::voronoi_case(s.resolution, s.materials, s.seed); }},
}};

const CaseEntry& find_entry(const std::string& name) {
  for (const CaseEntry& e : entries)
    if (e.name == name) return e;
  std::string known;
  for (const CaseEntry& e : entries) known += (known.empty() ? "" : ", ") + std::string(e.name);
  throw UsageError("unknown case '" + name + "'; the known cases are " + known);
}

// Refuses resolutions whose grid would exceed limits.h, before any allocation.
int checked_resolution(const CaseEntry& e, int requested) {
  const int n = requested == 0 ? e.default_resolution : requested;
  const std::string name(e.name);
  if (n < 0)
    throw UsageError("case " + name + ": the resolution must be positive (0 for the default " +
                     std::to_string(e.default_resolution) + "), not " + std::to_string(n));
  const int powers = e.shape == Shape::cube ? 3 : 2;
  std::int64_t cells = e.shape == Shape::layered ? models::heightfield_layers : 1;
  bool too_large = n > max_cells_per_axis;
  for (int d = 0; d < powers && !too_large; ++d) {
    cells *= n;
    too_large = cells > max_cells;
  }
  if (too_large)
    throw UsageError("case " + name + ": resolution " + std::to_string(n) +
                     " would need more than " + std::to_string(max_cells) + " cells (or " +
                     std::to_string(max_cells_per_axis) + " per axis); refusing to allocate it");
  return n;
}

// The cells of a resolution within checked_resolution's bounds.
std::int64_t case_cells(const CaseEntry& e, int n) {
  const std::int64_t layers = e.shape == Shape::layered ? models::heightfield_layers : 1;
  return std::int64_t(n) * n * (e.shape == Shape::cube ? n : 1) * layers;
}

int checked_materials(const CaseEntry& e, int requested) {
  const std::string name(e.name);
  if (e.materials == 0) {
    const int k = requested == 0 ? default_voronoi_sites : requested;
    if (k < 1 || k > max_voronoi_sites)
      throw UsageError("case " + name + ": the number of materials must be 1 to " +
                       std::to_string(max_voronoi_sites) + ", not " + std::to_string(k));
    return k;
  }
  if (requested != 0 && requested != e.materials)
    throw UsageError("case " + name + " has " + std::to_string(e.materials) +
                     " materials; it cannot make " + std::to_string(requested));
  return e.materials;
}

}  // namespace

std::vector<std::string> case_names() {
  std::vector<std::string> names;
  for (const CaseEntry& e : entries) names.emplace_back(e.name);
  return names;
}

std::string case_description(const std::string& name) {
  return std::string(find_entry(name).description);
}

Problem generate_case(const std::string& name, const CaseOptions& options) {
  const CaseEntry& e = find_entry(name);
  const CaseSize size{checked_resolution(e, options.resolution),
                      checked_materials(e, options.materials), options.random_seed};
  check_memory(saturating_product(case_cells(e, size.resolution), case_bytes_per_cell),
               options.memory, "case " + name,
               "resolution " + std::to_string(size.resolution) + " (" +
                   std::to_string(case_cells(e, size.resolution)) + " cells)");
  Problem problem = e.make(size);
  validate(problem, "case " + name);
  return problem;
}

}  // namespace vamir::cases
