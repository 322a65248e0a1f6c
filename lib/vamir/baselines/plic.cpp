#include "vamir/baselines/plic.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "vamir/error.h"
#include "vamir/geometry/detail/polyhedral_complex.h"

namespace vamir::inline baselines {
namespace {

using geometry::detail::Facet;
using geometry::detail::FacetKind;
using geometry::detail::PolyComplex;
using geometry::detail::PolygonSoup;

constexpr CellIndex cells_per_chunk = 2048;

// PLIC cuts every cell holding more than one material, however little, so its volumes are
// exact everywhere (vamir::is_mixed would leave fractions below mixed_threshold uncut).
bool single_material(std::span<const MaterialFraction> cell) { return cell.size() == 1; }

/// The neighbourhood of a cell along one axis: cell centres at offsets -1, 0, 1, mirrored
/// across the domain boundary.
double centre(const Grid& grid, int axis, int i) {
  const std::vector<double>& x = grid.nodes[axis];
  const int n = int(x.size()) - 1;
  if (i < 0) return 2 * x[0] - 0.5 * (x[0] + x[1]);
  if (i >= n) return 2 * x[n] - 0.5 * (x[n - 1] + x[n]);
  return 0.5 * (x[i] + x[i + 1]);
}

/// Youngs' gradient of material m's fraction in `cell` (see plic in the header).
Vec3 youngs_gradient(const Problem& problem, const CellCoord& cell, MaterialId m) {
  const Grid& grid = problem.grid;
  const int dim = grid.dimension;
  const CellCoord n = grid.cells();
  // Fractions of the 3^dim neighbourhood, the nearest cell standing in outside the domain.
  double v[3][3][3] = {};
  for (int dz = 0; dz < (dim == 3 ? 3 : 1); ++dz)
    for (int dy = 0; dy < 3; ++dy)
      for (int dx = 0; dx < 3; ++dx) {
        const int o[3] = {dx - 1, dy - 1, dim == 3 ? dz - 1 : 0};
        CellCoord c;
        for (int a = 0; a < 3; ++a) c[a] = std::clamp(cell[a] + o[a], 0, n[a] - 1);
        v[dz][dy][dx] = problem.fractions.of(grid.index(c), m);
      }
  const auto at = [&](const int o[3]) { return v[dim == 3 ? o[2] + 1 : 0][o[1] + 1][o[0] + 1]; };
  Vec3 gradient;
  const int corners = 1 << dim;
  for (int corner = 0; corner < corners; ++corner) {
    const int node[3] = {corner & 1, (corner >> 1) & 1, (corner >> 2) & 1};  // offsets of the node
    for (int a = 0; a < dim; ++a) {
      double upper = 0, lower = 0;
      const int others = 1 << (dim - 1);
      for (int k = 0; k < others; ++k) {
        int o[3] = {0, 0, 0};
        int bit = 0;
        for (int b = 0; b < dim; ++b) {
          if (b == a) continue;
          o[b] = node[b] - ((k >> bit++) & 1);
        }
        o[a] = node[a];
        upper += at(o);
        o[a] = node[a] - 1;
        lower += at(o);
      }
      const double h = centre(grid, a, cell[a] + node[a]) - centre(grid, a, cell[a] + node[a] - 1);
      gradient[a] += (upper - lower) / others / h;
    }
  }
  return gradient * (1.0 / corners);
}

struct CutMeasure {
  double volume = 0;  ///< of the piece's part where n.x <= s
  double area = 0;    ///< of the cut: the derivative of volume in s
};

/// The exact part of `piece` below the plane n.x = s (|n| = 1), without changing the complex.
/// With the reference point on the plane the cut's own contribution to the divergence theorem
/// vanishes, and the cut's area is what the clipped facets' vector areas lack.
CutMeasure measure_below(const PolyComplex& complex, int piece, const Vec3& n, double s,
                         std::vector<Vec3>& polygon) {
  const Facet* first = nullptr;
  for (const Facet& f : complex.facets)
    if (f.back == piece || f.front == piece) {
      first = &f;
      break;
    }
  if (!first) return {};
  const Vec3 x0 = complex.points[complex.loop(*first)[0]];
  const Vec3 r = x0 - (dot(n, x0) - s) * n;
  double six_v = 0;
  Vec3 vector_area;
  for (const Facet& f : complex.facets) {
    if (f.back != piece && f.front != piece) continue;
    const auto l = complex.loop(f);
    const std::size_t size = l.size();
    // Outward from the piece: the loop as stored when it is the back, reversed otherwise.
    const auto corner = [&](std::size_t i) -> const Vec3& {
      return complex.points[l[f.back == piece ? i % size : size - 1 - i % size]];
    };
    polygon.clear();
    for (std::size_t i = 0; i < size; ++i) {
      const Vec3& a = corner(i);
      const Vec3& b = corner(i + 1);
      const double da = dot(n, a) - s, db = dot(n, b) - s;
      if (da <= 0) polygon.push_back(a);
      if ((da < 0 && db > 0) || (da > 0 && db < 0))
        polygon.push_back(a + (da / (da - db)) * (b - a));
    }
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
      const Vec3 e1 = polygon[k] - polygon[0], e2 = polygon[k + 1] - polygon[0];
      six_v += dot(polygon[0] - r, cross(polygon[k] - r, polygon[k + 1] - r));
      vector_area += cross(e1, e2);
    }
  }
  return {six_v / 6, -0.5 * dot(n, vector_area)};
}

/// The offset s with volume(piece below n.x = s) = target, by Newton steps safeguarded by the
/// bracket [lowest, highest vertex], to `tolerance` (world units).
double plane_offset(const PolyComplex& complex, int piece, const Vec3& n, double target,
                    double tolerance, std::vector<Vec3>& polygon) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Facet& f : complex.facets) {
    if (f.back != piece && f.front != piece) continue;
    for (std::uint32_t v : complex.loop(f)) {
      lo = std::min(lo, dot(n, complex.points[v]));
      hi = std::max(hi, dot(n, complex.points[v]));
    }
  }
  const double whole = complex.volume(piece);
  if (target >= whole) return hi;
  double s = lo + (hi - lo) * (target / whole);
  for (int iteration = 0; iteration < 200; ++iteration) {
    const CutMeasure m = measure_below(complex, piece, n, s, polygon);
    const double error = m.volume - target;
    if (std::abs(error) <= tolerance) break;
    (error < 0 ? lo : hi) = s;
    double next = m.area > 0 ? s - error / m.area : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next == s) break;
    s = next;
  }
  return s;
}

struct Workspace {
  PolyComplex complex;
  std::vector<double> d;
  std::vector<Vec3> polygon;
};

/// Onion-skin PLIC in one mixed cell, its faces added to `soup`.
void reconstruct_mixed_cell(const Problem& problem, CellIndex c, const PlicOptions& options,
                            Workspace& w, PolygonSoup& soup) {
  const Grid& grid = problem.grid;
  const CellCoord coord = grid.coord(c);
  const Box box = grid.cell_box(coord);
  const double cell_volume = grid.cell_volume(coord);
  const auto fractions = problem.fractions.cell(c);
  // The remainder starts as the whole box with the last material, which keeps what is left.
  PolyComplex& cx = w.complex;
  geometry::detail::make_box_complex(box, grid.dimension, fractions.back().material, cx);
  int remainder = 0;
  for (std::size_t k = 0; k + 1 < fractions.size() && remainder >= 0; ++k) {
    const MaterialFraction& mf = fractions[k];
    if (!(mf.fraction > 0)) continue;
    Vec3 n = -youngs_gradient(problem, coord, mf.material);
    const double length = norm(n);
    n = length > 0 ? n * (1 / length) : Vec3{1, 0, 0};
    const double s = plane_offset(cx, remainder, n, mf.fraction * cell_volume,
                                  options.volume_tolerance * cell_volume, w.polygon);
    w.d.resize(cx.points.size());
    for (std::size_t v = 0; v < cx.points.size(); ++v) w.d[v] = dot(n, cx.points[v]) - s;
    const int piece[1] = {remainder};
    if (cx.split(w.d, piece, mf.material)[0] == remainder) remainder = -1;
  }
  for (const Facet& f : cx.facets) {
    if (f.kind == FacetKind::cap) continue;
    const MaterialId front = f.kind == FacetKind::inner ? cx.material[f.front] : outside_material;
    geometry::detail::add_to_soup(cx, f, cx.material[f.back], front, grid.dimension, box.lo.z, soup);
  }
}

/// A pure cell's faces that bound its material's merged region.
void add_pure_cell(const Problem& problem, CellIndex c, PolygonSoup& soup) {
  const Grid& grid = problem.grid;
  const CellCoord coord = grid.coord(c);
  const CellCoord n = grid.cells();
  const MaterialId m = problem.fractions.cell(c)[0].material;
  const Box box = grid.cell_box(coord);
  for (int direction = 0; direction < 2 * grid.dimension; ++direction) {
    const int axis = direction / 2;
    CellCoord across = coord;
    across[axis] += direction % 2 ? 1 : -1;
    if (across[axis] < 0 || across[axis] >= n[axis]) {
      geometry::detail::add_box_face(box, direction, m, outside_material, grid.dimension, soup);
      continue;
    }
    const CellIndex neighbour = grid.index(across);
    const auto other = problem.fractions.cell(neighbour);
    if (!single_material(other)) {
      geometry::detail::add_box_face(box, direction, m, outside_material, grid.dimension, soup);
      continue;
    }
    const MaterialId m2 = other[0].material;
    if (m2 != m && c < neighbour) geometry::detail::add_box_face(box, direction, m, m2, grid.dimension, soup);
  }
}

}  // namespace

Reconstruction plic(const Problem& problem, const PlicOptions& options) {
  if (!(options.volume_tolerance > 0))
    throw UsageError("The PLIC volume tolerance must be positive.");
  const Grid& grid = problem.grid;
  const CellIndex cells = grid.cell_count();
  const CellIndex chunks = (cells + cells_per_chunk - 1) / cells_per_chunk;
  std::vector<PolygonSoup> soups(chunks);
  tbb::enumerable_thread_specific<Workspace> workspaces;
  tbb::parallel_for(CellIndex(0), chunks, [&](CellIndex chunk) {
    Workspace& w = workspaces.local();
    const CellIndex end = std::min(cells, (chunk + 1) * cells_per_chunk);
    for (CellIndex c = chunk * cells_per_chunk; c < end; ++c) {
      if (single_material(problem.fractions.cell(c)))
        add_pure_cell(problem, c, soups[chunk]);
      else
        reconstruct_mixed_cell(problem, c, options, w, soups[chunk]);
    }
  });
  Reconstruction r = geometry::detail::assemble_reconstruction(grid.dimension, soups);
  r.materials = problem.materials;
  return r;
}

StrategyResult PlicStrategy::evolve(const Problem& problem, const Seed&, const RunControl&) const {
  StrategyResult result;
  result.reconstruction = plic(problem, options_);
  return result;
}

ParameterList PlicStrategy::parameters() const {
  return {{"volume_tolerance", options_.volume_tolerance}};
}

void register_plic_strategy(StrategyRegistry& registry) {
  registry.add("plic", [](const EvolutionParameters&) { return std::make_unique<PlicStrategy>(); });
}

}  // namespace vamir::baselines
