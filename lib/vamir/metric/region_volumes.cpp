#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "vamir/geometry/detail/axis_split.h"
#include "vamir/limits.h"
#include "vamir/metric/detail/reconstruction_check.h"
#include "vamir/metric/score.h"

namespace vamir::inline metric {
namespace {

using detail::check_reconstruction;
using geometry::detail::Polygon;
using geometry::detail::Segment;
using geometry::detail::Side;

// Fixed work units, so that every sum runs in the same order whatever the thread count.
constexpr std::size_t faces_per_chunk = 4096;
constexpr std::int64_t columns_per_block = 256;

// ---------------------------------------------------------------------------------------------
// Region volumes by the divergence theorem (docs/ARCHITECTURE.md, "The metric"). For a closed
// region R with outward normals, the indicator is 1_R(x, z) = sum over faces f above x of
// sign(n_z(f)) [z < T_f(x)] (T_f the face's height over the footprint point x; the last grid axis
// is "z"). So the volume of R in cell (column, layer k) is the sum over faces of the signed
// projected integral of clamp(T_f - z_k, 0, dz_k): each face's projection is clipped to the column
// footprints, and in each column the layers the face passes through get the exact integral of a
// linear function over the clipped polygon (segment in 2D), while every layer wholly below it gets
// dz_k times its signed projected area, accumulated once per column and swept down at the end.
// ---------------------------------------------------------------------------------------------

// The cells as columns along the last axis: cell = column + columns * layer.
struct Columns {
  int axis = 2;  // the projection axis: z in 3D, y in 2D
  std::int64_t count = 0;
  int layers = 0;
};

Columns columns_of(const Grid& grid) {
  const CellCoord n = grid.cells();
  if (grid.dimension == 2) return {1, n[0], n[1]};
  return {2, std::int64_t(n[0]) * n[1], n[2]};
}

// One face's share in one column, added to its back material and subtracted from its front
// material (the normal points out of the back region; the outside, -1, is not recorded). A
// `partial` value is the volume in the layer; a `below` value is a signed projected area, to be
// multiplied by the width of every layer 0..layer.
struct Contribution {
  enum Kind : std::uint8_t { partial, below };
  std::uint32_t column;
  std::uint16_t layer;
  Kind kind;
  MaterialId back, front;
  double value;
};

class FaceSink {
 public:
  FaceSink(std::vector<Contribution>& out, MaterialId back, MaterialId front)
      : out_(out), back_(back), front_(front) {}

  void partial(std::int64_t column, int layer, double volume) {
    emit(Contribution::partial, column, layer, volume);
  }
  void below(std::int64_t column, int layer, double area) {
    emit(Contribution::below, column, layer, area);
  }

 private:
  void emit(Contribution::Kind kind, std::int64_t column, int layer, double value) {
    out_.push_back({std::uint32_t(column), std::uint16_t(layer), kind, back_, front_, value});
  }

  std::vector<Contribution>& out_;
  MaterialId back_, front_;
};

// Signed projected measure of a piece on the footprint plane: for a polygon its area in (x, y),
// positive when counter-clockwise (the outward normal points up); for a segment p -> q its extent
// p.x - q.x, positive when the normal (q.y - p.y, p.x - q.x) points up.
double projected_measure(const Polygon& p) {
  double sum = 0;
  const double ox = p.point[0][0], oy = p.point[0][1];
  for (int i = 1; i + 1 < p.size; ++i) {
    const double ax = p.point[i][0] - ox, ay = p.point[i][1] - oy;
    const double bx = p.point[i + 1][0] - ox, by = p.point[i + 1][1] - oy;
    sum += ax * by - ay * bx;
  }
  return sum / 2;
}

double projected_measure(const Segment& s) { return s.a.x - s.b.x; }

// The signed projected integral of (height - level) over the piece: the height is linear, so over
// each fan triangle (each segment) it is the measure times the mean of the vertex values.
double height_moment(const Polygon& p, int axis, double level) {
  double sum = 0;
  const double ox = p.point[0][0], oy = p.point[0][1];
  const double h0 = p.point[0][axis] - level;
  for (int i = 1; i + 1 < p.size; ++i) {
    const double ax = p.point[i][0] - ox, ay = p.point[i][1] - oy;
    const double bx = p.point[i + 1][0] - ox, by = p.point[i + 1][1] - oy;
    sum += (ax * by - ay * bx) * (h0 + (p.point[i][axis] - level) + (p.point[i + 1][axis] - level));
  }
  return sum / 6;
}

double height_moment(const Segment& s, int axis, double level) {
  return (s.a.x - s.b.x) * ((s.a[axis] - level) + (s.b[axis] - level)) / 2;
}

// The contributions of one piece lying over one column footprint: the exact integral of
// clamp(height - z_k, 0, dz_k) for the layers it passes through (parts above the grid's top fill
// the layers below them, parts below its bottom reach no cell), and a `below` record for the
// layers wholly beneath it.
template <class Piece>
void add_column_piece(const Grid& grid, const Columns& columns, const Piece& piece,
                      std::int64_t column, FaceSink& sink) {
  const int axis = columns.axis;
  const auto& z = grid.nodes[axis];
  const auto [lo, hi] = extent(piece, axis);
  if (!(hi > z.front())) return;
  Piece lower, spare[2];
  int free_slot = 0;
  const Piece* rest = &piece;
  int first = 0;
  if (lo < z.front()) {
    Piece& upper = spare[free_slot];
    if (split(piece, axis, z.front(), lower, upper) == Side::both) {
      rest = &upper;
      free_slot ^= 1;
    }
  } else {
    first = grid.locate(axis, lo);
    if (first > 0) sink.below(column, first - 1, projected_measure(piece));
  }
  const int last = hi >= z.back() ? columns.layers - 1
                                  : geometry::detail::cell_span(grid, axis, z[first], hi).second;
  for (int k = first; k <= last; ++k) {
    const double dz = z[k + 1] - z[k];
    double value = 0;
    Side side = Side::below;
    if (k < last || hi > z.back()) {
      Piece& upper = spare[free_slot];
      side = split(*rest, axis, z[k + 1], lower, upper);
      if (side == Side::both) {
        value = height_moment(lower, axis, z[k]) + dz * projected_measure(upper);
        rest = &upper;
        free_slot ^= 1;
      } else if (side == Side::above) {
        value = dz * projected_measure(*rest);
      }
    }
    if (side == Side::below) value = height_moment(*rest, axis, z[k]);
    if (value != 0) sink.partial(column, k, value);
    if (side == Side::below) return;
  }
}

void add_triangle(const Grid& grid, const Columns& columns, const Vec3& a, const Vec3& b,
                  const Vec3& c, FaceSink& sink) {
  const Vec3 ab = b - a, ac = c - a;
  if (ab.x * ac.y - ab.y * ac.x == 0) return;  // vertical: n_z = 0 bounds no volume
  Polygon triangle;
  triangle.push(a);
  triangle.push(b);
  triangle.push(c);
  const std::int64_t nx = grid.cells()[0];
  geometry::detail::slice(grid, 0, triangle, [&](const Polygon& strip, int i) {
    geometry::detail::slice(grid, 1, strip, [&](const Polygon& piece, int j) {
      add_column_piece(grid, columns, piece, i + nx * j, sink);
    });
  });
}

void add_segment(const Grid& grid, const Columns& columns, const Vec3& p, const Vec3& q,
                 FaceSink& sink) {
  if (p.x == q.x) return;  // vertical: no volume
  const Segment segment{{p.x, p.y, 0}, {q.x, q.y, 0}};
  geometry::detail::slice(grid, 0, segment, [&](const Segment& piece, int i) {
    add_column_piece(grid, columns, piece, i, sink);
  });
}

std::vector<Contribution> face_contributions(const Grid& grid, const Columns& columns,
                                             const Reconstruction& r, std::size_t begin,
                                             std::size_t end) {
  std::vector<Contribution> out;
  out.reserve(3 * (end - begin));
  for (std::size_t f = begin; f < end; ++f) {
    const Face& face = r.faces[f];
    if (face.front == face.back) continue;
    FaceSink sink(out, face.back, face.front);
    const Vec3& a = r.points[face.vertex[0]];
    const Vec3& b = r.points[face.vertex[1]];
    if (grid.dimension == 2)
      add_segment(grid, columns, a, b, sink);
    else
      add_triangle(grid, columns, a, b, r.points[face.vertex[2]], sink);
  }
  return out;
}

// Contributions grouped by column, in face order within a column.
struct ByColumn {
  std::vector<std::int64_t> start;  // columns.count + 1 offsets
  std::vector<Contribution> items;
};

ByColumn group_by_column(std::int64_t column_count,
                         std::vector<std::vector<Contribution>>& chunks) {
  ByColumn g;
  g.start.assign(column_count + 1, 0);
  for (const auto& chunk : chunks)
    for (const auto& c : chunk) ++g.start[c.column + 1];
  for (std::int64_t i = 0; i < column_count; ++i) g.start[i + 1] += g.start[i];
  g.items.resize(g.start.back());
  std::vector<std::int64_t> cursor(g.start.begin(), g.start.end() - 1);
  for (auto& chunk : chunks) {
    for (const auto& c : chunk) g.items[cursor[c.column]++] = c;
    std::vector<Contribution>().swap(chunk);
  }
  return g;
}

// Resolves one column: for each material in it (in increasing order), the partial volumes plus
// the accumulated projected area above each layer times its width, swept from the top down;
// calls emit(cell, material, volume) for every nonzero volume. Each (cell, material) sum runs in
// face order.
class ColumnResolver {
 public:
  ColumnResolver(const Grid& grid, const Columns& columns, const ByColumn& records)
      : z_(grid.nodes[columns.axis]), columns_(columns), records_(records) {}

  template <class Emit>
  void resolve(std::int64_t column, Emit&& emit) {
    const Contribution* begin = records_.items.data() + records_.start[column];
    const Contribution* end = records_.items.data() + records_.start[column + 1];
    if (begin == end) return;
    collect_materials(begin, end);
    const std::size_t layers = columns_.layers;
    for (const Contribution* r = begin; r != end; ++r) {
      for (const auto& [m, sign] : {std::pair{r->back, 1.0}, std::pair{r->front, -1.0}}) {
        if (m < 0) continue;
        const std::size_t slot = slot_of(m);
        double* layer =
            (r->kind == Contribution::partial ? partial_ : below_).data() + slot * layers;
        layer[r->layer] += sign * r->value;
        top_[slot] = std::max(top_[slot], int(r->layer));
      }
    }
    for (std::size_t slot = 0; slot < materials_.size(); ++slot) {
      double* partial = partial_.data() + slot * layers;
      double* below = below_.data() + slot * layers;
      double area_above = 0;
      for (int k = top_[slot]; k >= 0; --k) {
        area_above += below[k];
        const double v = partial[k] + area_above * (z_[k + 1] - z_[k]);
        partial[k] = below[k] = 0;
        if (v != 0) emit(column + columns_.count * k, materials_[slot], v);
      }
    }
  }

 private:
  // The distinct materials of the column, sorted (usually two or three: a sorted insert each).
  void collect_materials(const Contribution* begin, const Contribution* end) {
    materials_.clear();
    const auto insert = [&](MaterialId m) {
      const auto at = std::lower_bound(materials_.begin(), materials_.end(), m);
      if (at == materials_.end() || *at != m) materials_.insert(at, m);
    };
    for (const Contribution* r = begin; r != end; ++r) {
      if (r != begin && r->back == r[-1].back && r->front == r[-1].front) continue;
      if (r->back >= 0) insert(r->back);
      if (r->front >= 0) insert(r->front);
    }
    const std::size_t size = materials_.size() * std::size_t(columns_.layers);
    if (partial_.size() < size) {
      partial_.resize(size, 0.0);
      below_.resize(size, 0.0);
    }
    top_.assign(materials_.size(), -1);
  }

  std::size_t slot_of(MaterialId m) const {
    return std::size_t(std::lower_bound(materials_.begin(), materials_.end(), m) -
                       materials_.begin());
  }

  const std::vector<double>& z_;
  const Columns& columns_;
  const ByColumn& records_;
  std::vector<MaterialId> materials_;
  std::vector<int> top_;
  std::vector<double> partial_, below_;  // per material slot, per layer; zero between columns
};

// Calls resolve(resolver, column) for every column, in parallel over fixed blocks of columns.
template <class Resolve>
void for_each_column(const Grid& grid, const Columns& columns, const ByColumn& records,
                     Resolve&& resolve) {
  const std::int64_t blocks = (columns.count + columns_per_block - 1) / columns_per_block;
  tbb::parallel_for(tbb::blocked_range<std::int64_t>(0, blocks), [&](const auto& range) {
    ColumnResolver resolver(grid, columns, records);
    for (std::int64_t column = range.begin() * columns_per_block;
         column < std::min(columns.count, range.end() * columns_per_block); ++column)
      resolve(resolver, column);
  });
}

// Two passes over the columns, one counting and one writing the entries of every cell, so that
// nothing but the result is allocated per cell. Columns own disjoint cells: no writes clash.
RegionVolumes assemble(const Grid& grid, const Columns& columns,
                       std::vector<std::vector<Contribution>>& chunks) {
  const ByColumn records = group_by_column(columns.count, chunks);
  RegionVolumes out;
  auto& offsets = out.offsets_;
  offsets.assign(grid.cell_count() + 1, 0);
  for_each_column(grid, columns, records, [&](ColumnResolver& resolver, std::int64_t column) {
    resolver.resolve(column, [&](std::int64_t cell, MaterialId, double) { ++offsets[cell + 1]; });
  });
  // offsets[c + 1] becomes the start of cell c; writing advances it to the end of c.
  std::int64_t running = 0;
  for (std::size_t c = 1; c < offsets.size(); ++c) running += std::exchange(offsets[c], running);
  out.entries_.resize(running);
  for_each_column(grid, columns, records, [&](ColumnResolver& resolver, std::int64_t column) {
    resolver.resolve(column, [&](std::int64_t cell, MaterialId m, double v) {
      out.entries_[offsets[cell + 1]++] = {m, v};
    });
  });
  return out;
}

}  // namespace

double RegionVolumes::of(CellIndex c, MaterialId m) const {
  for (const auto& e : cell(c))
    if (e.material == m) return e.fraction;
  return 0;
}

RegionVolumes region_volumes(const Grid& grid, const Reconstruction& reconstruction) {
  check_reconstruction(grid, reconstruction, int(max_materials));
  const Columns columns = columns_of(grid);
  const std::size_t chunk_count =
      (reconstruction.faces.size() + faces_per_chunk - 1) / faces_per_chunk;
  std::vector<std::vector<Contribution>> chunks(chunk_count);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunk_count), [&](const auto& range) {
    for (std::size_t chunk = range.begin(); chunk != range.end(); ++chunk)
      chunks[chunk] =
          face_contributions(grid, columns, reconstruction, chunk * faces_per_chunk,
                             std::min(reconstruction.faces.size(), (chunk + 1) * faces_per_chunk));
  });
  return assemble(grid, columns, chunks);
}

}  // namespace vamir::metric
