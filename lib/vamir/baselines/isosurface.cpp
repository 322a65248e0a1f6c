#include "vamir/baselines/isosurface.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "vamir/error.h"
#include "vamir/geometry/detail/polyhedral_complex.h"

namespace vamir::inline baselines {
namespace {

using geometry::detail::Facet;
using geometry::detail::FacetKind;
using geometry::detail::PolyComplex;
using geometry::detail::PolygonSoup;

constexpr CellIndex cells_per_chunk = 1024;

// The Freudenthal tetrahedra of a cell: the paths from corner 0 to corner 7 (corners numbered
// bx + 2 by + 4 bz) through one axis after another, one per order of the axes.
constexpr int freudenthal[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7},
                                   {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};
// The two triangles of a square (corners bx + 2 by) either side of the diagonal 0-3, each
// counter-clockwise.
constexpr int square_halves[2][3] = {{0, 1, 3}, {0, 3, 2}};

/// One cell's node values: the materials present at its corners and their dense values.
struct CornerValues {
  std::vector<MaterialId> materials;  ///< ascending
  std::vector<double> values;         ///< corner * materials.size() + k
};

void corner_values(const Grid& grid, const Fractions& source, const CellCoord& cell,
                   CornerValues& out) {
  const int dim = grid.dimension;
  const CellCoord n = grid.cells();
  out.materials.clear();
  const int reach_z = dim == 3 ? 1 : 0;
  for (int dz = -reach_z; dz <= reach_z; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const CellCoord c{cell[0] + dx, cell[1] + dy, cell[2] + dz};
        if (c[0] < 0 || c[1] < 0 || c[2] < 0 || c[0] >= n[0] || c[1] >= n[1] || c[2] >= n[2])
          continue;
        for (const MaterialFraction& mf : source.cell(grid.index(c)))
          if (mf.fraction != 0) out.materials.push_back(mf.material);
      }
  std::sort(out.materials.begin(), out.materials.end());
  out.materials.erase(std::unique(out.materials.begin(), out.materials.end()), out.materials.end());
  const std::size_t m = out.materials.size();
  const int corners = 1 << dim;
  out.values.assign(std::size_t(corners) * m, 0.0);
  for (int corner = 0; corner < corners; ++corner) {
    const int b[3] = {corner & 1, (corner >> 1) & 1, (corner >> 2) & 1};
    double* value = out.values.data() + std::size_t(corner) * m;
    int count = 0;
    for (int k = 0; k < corners; ++k) {
      // The cells around the node: offsets b - 1 or b along each axis.
      CellCoord c = cell;
      bool inside = true;
      for (int a = 0; a < dim; ++a) {
        c[a] += b[a] - ((k >> a) & 1);
        inside &= c[a] >= 0 && c[a] < n[a];
      }
      if (!inside) continue;
      ++count;
      for (const MaterialFraction& mf : source.cell(grid.index(c))) {
        const auto it = std::lower_bound(out.materials.begin(), out.materials.end(), mf.material);
        if (it != out.materials.end() && *it == mf.material)
          value[it - out.materials.begin()] += mf.fraction;
      }
    }
    for (std::size_t k = 0; k < m; ++k) value[k] /= count;
  }
}

/// The kind of a simplex face with corners `corners` of the cell: a cell face on the domain
/// boundary, a face inside the domain (on the cell's boundary or between its simplices).
FacetKind face_kind(const Grid& grid, const CellCoord& cell, std::span<const int> corners) {
  const CellCoord n = grid.cells();
  for (int a = 0; a < grid.dimension; ++a) {
    const int bit = (corners[0] >> a) & 1;
    if (!std::all_of(corners.begin(), corners.end(), [&](int c) { return ((c >> a) & 1) == bit; }))
      continue;
    if ((bit == 0 && cell[a] == 0) || (bit == 1 && cell[a] == n[a] - 1)) return FacetKind::domain;
  }
  return FacetKind::outer;
}

/// A tetrahedron of the cell as a complex of one piece, every facet outward.
void make_tetrahedron(const Grid& grid, const CellCoord& cell, const Box& box,
                      const CornerValues& cv, const int (&tet)[4], PolyComplex& cx) {
  const std::size_t m = cv.materials.size();
  cx.clear(int(m));
  int order[4] = {tet[0], tet[1], tet[2], tet[3]};
  const auto at = [&](int c) { return geometry::detail::box_corner(box, c); };
  const Vec3 a = at(order[0]);
  if (dot(at(order[1]) - a, cross(at(order[2]) - a, at(order[3]) - a)) < 0)
    std::swap(order[2], order[3]);
  for (int c : order) cx.add_point(at(c), cv.values.data() + std::size_t(c) * m);
  // Pieces and face materials carry indices into cv.materials until emitted.
  const int piece = cx.add_piece(0);
  const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for (const auto& f : faces) {
    const std::uint32_t loop[3] = {std::uint32_t(f[0]), std::uint32_t(f[1]), std::uint32_t(f[2])};
    const int corners[3] = {order[f[0]], order[f[1]], order[f[2]]};
    cx.add_facet(loop, piece, -1, face_kind(grid, cell, corners), 0);
  }
}

/// A triangle of the 2D cell as a slab prism (bottom points 0..2, top 3..5) of one piece.
void make_prism(const Grid& grid, const CellCoord& cell, const Box& box, const CornerValues& cv,
                const int (&tri)[3], PolyComplex& cx) {
  const std::size_t m = cv.materials.size();
  cx.clear(int(m));
  for (int level = 0; level < 2; ++level)
    for (int c : tri) {
      Vec3 p = geometry::detail::box_corner(box, c);
      p.z = level ? box.hi.z : box.lo.z;
      cx.add_point(p, cv.values.data() + std::size_t(c) * m);
    }
  const int piece = cx.add_piece(0);  // a local material index, as in make_tetrahedron
  const std::uint32_t bottom[3] = {0, 2, 1}, top[3] = {3, 4, 5};
  cx.add_facet(bottom, piece, -1, FacetKind::cap, 0);
  cx.add_facet(top, piece, -1, FacetKind::cap, 0);
  for (std::uint32_t e = 0; e < 3; ++e) {
    const std::uint32_t next = (e + 1) % 3;
    const std::uint32_t side[4] = {e, next, next + 3, e + 3};
    const int corners[2] = {tri[e], tri[next]};
    cx.add_facet(side, piece, -1, face_kind(grid, cell, corners), 0);
  }
}

/// Folds the materials into the upper envelope, in ascending id: material k takes every part of
/// every piece where its value exceeds the largest of materials 0..k-1 (paper 2.1's "max"
/// segmentation of the node values).
void upper_envelope(PolyComplex& cx, std::vector<double>& d, std::vector<int>& pieces) {
  const std::size_t m = std::size_t(cx.values_per_point);
  for (std::size_t k = 1; k < m; ++k) {
    d.resize(cx.points.size());
    bool below = false;
    for (std::size_t v = 0; v < cx.points.size(); ++v) {
      const double* value = cx.values.data() + v * m;
      const double envelope = *std::max_element(value, value + k);
      d[v] = envelope - value[k];
      below |= d[v] < 0;
    }
    if (!below) continue;
    pieces.resize(cx.material.size());
    for (std::size_t p = 0; p < pieces.size(); ++p) pieces[p] = int(p);
    (void)cx.split(d, pieces, MaterialId(k));
  }
}

/// What one pass over the cells produces.
enum class Output { volumes, mesh };

struct Workspace {
  CornerValues corners;
  PolyComplex complex;
  std::vector<double> d;
  std::vector<int> pieces;
  std::vector<double> volume;  // per local material
};

struct Chunk {
  PolygonSoup soup;
  /// Reconstructed fractions of the cells with more than one material at their corners.
  std::vector<CellIndex> cells;
  std::vector<std::vector<MaterialFraction>> fractions;
};

void emit(const PolyComplex& cx, const CornerValues& cv, int dimension, double z_bottom,
          PolygonSoup& soup) {
  const auto material = [&](int piece) { return cv.materials[cx.material[piece]]; };
  for (const Facet& f : cx.facets) {
    MaterialId back = material(f.back), front = outside_material;
    switch (f.kind) {
      case FacetKind::cap:
        continue;
      case FacetKind::inner:
        front = material(f.front);
        if (front == back) continue;
        break;
      case FacetKind::outer:
        // Another simplex holds the other side; it agrees on face_material bit for bit.
        front = cv.materials[f.face_material];
        if (front == back) continue;
        break;
      case FacetKind::domain:
        break;
    }
    geometry::detail::add_to_soup(cx, f, back, front, dimension, z_bottom, soup);
  }
}

void reconstruct_cell(const Grid& grid, const Fractions& source, CellIndex c, Output output,
                      Workspace& w, Chunk& chunk) {
  const CellCoord cell = grid.coord(c);
  const Box box = grid.cell_box(cell);
  corner_values(grid, source, cell, w.corners);
  const CornerValues& cv = w.corners;
  if (cv.materials.size() == 1) {
    if (output == Output::mesh)
      for (int direction = 0; direction < 2 * grid.dimension; ++direction) {
        const int axis = direction / 2;
        const bool at_boundary =
            direction % 2 ? cell[axis] == grid.cells()[axis] - 1 : cell[axis] == 0;
        if (at_boundary)
          geometry::detail::add_box_face(box, direction, cv.materials[0], outside_material, grid.dimension,
                               chunk.soup);
      }
    return;
  }
  w.volume.assign(cv.materials.size(), 0.0);
  const auto run = [&](PolyComplex& cx) {
    upper_envelope(cx, w.d, w.pieces);
    for (std::size_t p = 0; p < cx.material.size(); ++p)
      w.volume[cx.material[p]] += cx.volume(int(p));
    if (output == Output::mesh) emit(cx, cv, grid.dimension, box.lo.z, chunk.soup);
  };
  if (grid.dimension == 3) {
    for (const auto& tet : freudenthal) {
      make_tetrahedron(grid, cell, box, cv, tet, w.complex);
      run(w.complex);
    }
  } else {
    for (const auto& tri : square_halves) {
      make_prism(grid, cell, box, cv, tri, w.complex);
      run(w.complex);
    }
  }
  const double cell_volume = grid.cell_volume(cell);
  std::vector<MaterialFraction> reconstructed;
  for (std::size_t k = 0; k < cv.materials.size(); ++k)
    if (w.volume[k] != 0) reconstructed.push_back({cv.materials[k], w.volume[k] / cell_volume});
  chunk.cells.push_back(c);
  chunk.fractions.push_back(std::move(reconstructed));
}

std::vector<Chunk> reconstruct_cells(const Grid& grid, const Fractions& source, Output output) {
  const CellIndex cells = grid.cell_count();
  std::vector<Chunk> chunks((cells + cells_per_chunk - 1) / cells_per_chunk);
  tbb::enumerable_thread_specific<Workspace> workspaces;
  tbb::parallel_for(std::size_t(0), chunks.size(), [&](std::size_t i) {
    Workspace& w = workspaces.local();
    const CellIndex end = std::min(cells, CellIndex(i + 1) * cells_per_chunk);
    for (CellIndex c = CellIndex(i) * cells_per_chunk; c < end; ++c)
      reconstruct_cell(grid, source, c, output, w, chunks[i]);
  });
  return chunks;
}

double lookup(std::span<const MaterialFraction> cell, MaterialId m) {
  for (const MaterialFraction& mf : cell)
    if (mf.material == m) return mf.fraction;
  return 0;
}

/// One iteration's error (the paper's E over the given mixed cells, from the pieces' volumes)
/// and the adjusted fractions a + damping (v - r), clamped to [0, 1].
std::pair<double, Fractions> adjust(const Problem& problem, const Fractions& adjusted,
                                    const std::vector<Chunk>& chunks, double damping) {
  const CellIndex n = problem.grid.cell_count();
  std::vector<std::vector<MaterialFraction>> cells(n);
  for (CellIndex c = 0; c < n; ++c) {
    const auto a = adjusted.cell(c);
    cells[c].assign(a.begin(), a.end());
  }
  // Cells with one material at their corners are whole and hold that material alone: they are
  // exact, and only the others are adjusted.
  double error_sum = 0;
  CellIndex mixed = 0;
  for (const Chunk& chunk : chunks)
    for (std::size_t i = 0; i < chunk.cells.size(); ++i) {
      const CellIndex c = chunk.cells[i];
      const auto given = problem.fractions.cell(c);
      const std::vector<MaterialFraction>& r = chunk.fractions[i];
      std::vector<MaterialId> materials;
      for (const auto& mf : given) materials.push_back(mf.material);
      for (const auto& mf : r) materials.push_back(mf.material);
      for (const auto& mf : adjusted.cell(c)) materials.push_back(mf.material);
      std::sort(materials.begin(), materials.end());
      materials.erase(std::unique(materials.begin(), materials.end()), materials.end());
      double worst = 0;
      std::vector<MaterialFraction> next;
      for (MaterialId m : materials) {
        const double error = lookup(r, m) - lookup(given, m);
        worst = std::max(worst, std::abs(error));
        const double value = std::clamp(lookup(adjusted.cell(c), m) - damping * error, 0.0, 1.0);
        if (value != 0) next.push_back({m, value});
      }
      cells[c] = std::move(next);
      if (is_mixed(given)) {
        error_sum += worst;
        ++mixed;
      }
    }
  return {mixed > 0 ? error_sum / double(mixed) : 0.0, Fractions::from_cells(std::move(cells))};
}

}  // namespace

IsosurfaceResult isosurface(const Problem& problem, const IsosurfaceOptions& options,
                            const RunControl& control) {
  if (options.iterations < 0) throw UsageError("The isosurface iterations must be 0 or more.");
  if (!(options.damping > 0) || !std::isfinite(options.damping))
    throw UsageError("The isosurface iteration damping must be positive and finite.");
  IsosurfaceResult result;
  Fractions adjusted = problem.fractions;
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    const std::vector<Chunk> chunks = reconstruct_cells(problem.grid, adjusted, Output::volumes);
    auto [error, next] = adjust(problem, adjusted, chunks, options.damping);
    adjusted = std::move(next);
    result.trace.push_back({iteration + 1, error});
    control.report(result.trace.back());
  }
  std::vector<Chunk> chunks = reconstruct_cells(problem.grid, adjusted, Output::mesh);
  std::vector<PolygonSoup> soups;
  soups.reserve(chunks.size());
  for (Chunk& chunk : chunks) soups.push_back(std::move(chunk.soup));
  result.reconstruction = geometry::detail::assemble_reconstruction(problem.grid.dimension, soups);
  result.reconstruction.materials = problem.materials;
  return result;
}

IsosurfaceStrategy::IsosurfaceStrategy(std::string name, const IsosurfaceOptions& options)
    : name_(std::move(name)), options_(options) {}

StrategyResult IsosurfaceStrategy::evolve(const Problem& problem, const Seed&,
                                          const RunControl& control) const {
  IsosurfaceResult r = isosurface(problem, options_, control);
  StrategyResult result;
  result.reconstruction = std::move(r.reconstruction);
  result.iterations = options_.iterations;
  result.trace = std::move(r.trace);
  return result;
}

ParameterList IsosurfaceStrategy::parameters() const {
  return {{"iterations", options_.iterations}, {"damping", options_.damping}};
}

void register_isosurface_strategies(StrategyRegistry& registry) {
  registry.add("isosurface", [](const EvolutionParameters&) {
    return std::make_unique<IsosurfaceStrategy>("isosurface", IsosurfaceOptions{});
  });
  registry.add("isosurface-iterated", [](const EvolutionParameters&) {
    return std::make_unique<IsosurfaceStrategy>("isosurface-iterated",
                                                IsosurfaceOptions{.iterations = 5, .damping = 0.4});
  });
}

}  // namespace vamir::baselines
