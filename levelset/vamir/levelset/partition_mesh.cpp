#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <iterator>
#include <utility>

#include "vamir/levelset/detail/cell_block.h"
#include "vamir/levelset/detail/partition_geometry.h"

// The partition's interface and domain-boundary mesh (partition_geometry.h: partition_mesh).

namespace vamir::levelset::detail {
namespace {

// A face before vertex numbering: node keys (lattice nodes, or face centres past them).
struct KeyedFace {
  std::array<std::int64_t, 3> key;
  MaterialId front, back;
};

struct MeshPiece {
  std::vector<KeyedFace> faces;
  std::vector<std::pair<std::int64_t, Vec3>> points;  // lattice coordinates
};

// Sorts a piece's points by key and keeps one per key.
void compact_points(MeshPiece& piece) {
  auto& p = piece.points;
  std::sort(p.begin(), p.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  p.erase(std::unique(p.begin(), p.end(),
                      [](const auto& x, const auto& y) { return x.first == y.first; }),
          p.end());
}

std::int64_t node_key(const VoxelLattice& lattice, const VoxelCoord& g) {
  const std::int64_t nx = lattice.voxels[0] + 1, ny = lattice.voxels[1] + 1;
  return g[0] + nx * (g[1] + ny * g[2]);
}

std::int64_t node_key_count(const VoxelLattice& lattice) {
  const std::int64_t nz = lattice.dimension() == 3 ? lattice.voxels[2] + 1 : 1;
  return (lattice.voxels[0] + 1LL) * (lattice.voxels[1] + 1LL) * nz;
}

class PieceWriter {
 public:
  PieceWriter(const VoxelLattice& lattice, MeshPiece& piece) : lattice_(lattice), piece_(piece) {}

  std::int64_t node(CellBlock& block, const VoxelCoord& g) {
    const std::int64_t k = node_key(lattice_, g);
    piece_.points.emplace_back(k, block.position(g));
    return k;
  }
  std::int64_t fixed_node(const VoxelCoord& g) {
    const std::int64_t k = node_key(lattice_, g);
    Vec3 p = lattice_point(g);
    if (lattice_.dimension() == 2) p.z = 0;
    piece_.points.emplace_back(k, p);
    return k;
  }
  void triangle(std::int64_t a, std::int64_t b, std::int64_t c, MaterialId front, MaterialId back) {
    piece_.faces.push_back({{a, b, c}, front, back});
  }
  void segment(std::int64_t a, std::int64_t b, MaterialId front, MaterialId back) {
    piece_.faces.push_back({{a, b, b}, front, back});
  }
  // The quad (o, o+b, o+b+c, o+c) as the two triangles split along o -> o+b+c.
  void quad(const std::array<std::int64_t, 4>& k, MaterialId front, MaterialId back) {
    triangle(k[0], k[1], k[2], front, back);
    triangle(k[0], k[2], k[3], front, back);
  }

 private:
  const VoxelLattice& lattice_;
  MeshPiece& piece_;
};

// The interface faces of a cell's voxels: one per lattice face between a voxel of the cell and
// its upper neighbour along an axis when their labels differ.
MeshPiece interface_faces(const Fields& fields, CellIndex cell) {
  const VoxelLattice& lattice = fields.lattice;
  CellBlock block(fields, cell);
  MeshPiece piece;
  if (block.uniform()) return piece;
  PieceWriter out(lattice, piece);
  const int dim = lattice.dimension();
  const VoxelCoord lo = block.lo(), n = block.size();
  for (int z = 0; z < n[2]; ++z)
    for (int y = 0; y < n[1]; ++y)
      for (int x = 0; x < n[0]; ++x) {
        const VoxelCoord v{lo[0] + x, lo[1] + y, lo[2] + z};
        const MaterialId below = block.label(v);
        for (int a = 0; a < dim; ++a) {
          const VoxelCoord w = offset(v, a);
          const MaterialId above = block.label(w);
          if (above < 0 || above == below) continue;
          if (dim == 2) {
            // x-face: (vx+1, vy) -> (vx+1, vy+1); y-face: (vx+1, vy+1) -> (vx, vy+1): normal +axis.
            const VoxelCoord o = w;
            const VoxelCoord e = offset(o, 1 - a);
            if (a == 0) {
              out.segment(out.node(block, o), out.node(block, e), above, below);
            } else {
              out.segment(out.node(block, e), out.node(block, o), above, below);
            }
            continue;
          }
          const int b = (a + 1) % 3, c = (a + 2) % 3;
          const VoxelCoord o = w;
          out.quad({out.node(block, o), out.node(block, offset(o, b)),
                    out.node(block, offset(offset(o, b), c)), out.node(block, offset(o, c))},
                   above, below);
        }
      }
  compact_points(piece);
  return piece;
}

// The domain boundary of a 2D cell, segment by voxel edge, normals along +axis.
MeshPiece boundary_segments(const Fields& fields, CellIndex cell) {
  const VoxelLattice& lattice = fields.lattice;
  CellBlock block(fields, cell);
  MeshPiece piece;
  PieceWriter out(lattice, piece);
  const VoxelCoord lo = block.lo(), n = block.size();
  for (int a = 0; a < 2; ++a) {
    const int t = 1 - a;
    for (int high = 0; high < 2; ++high) {
      const int g_a = high ? lattice.voxels[a] : 0;
      if (lo[a] != (high ? lattice.voxels[a] - n[a] : 0)) continue;
      for (int s = 0; s < n[t]; ++s) {
        VoxelCoord v = lo;
        v[a] = high ? lattice.voxels[a] - 1 : 0;
        v[t] = lo[t] + s;
        const MaterialId inside = block.label(v);
        VoxelCoord o = v;
        o[a] = g_a;
        const VoxelCoord e = offset(o, t);
        const MaterialId front = high ? outside_material : inside;
        const MaterialId back = high ? inside : outside_material;
        if (a == 0) {
          out.segment(out.node(block, o), out.node(block, e), front, back);
        } else {
          out.segment(out.node(block, e), out.node(block, o), front, back);
        }
      }
    }
  }
  return piece;
}

// The 3D domain boundary, cell face by cell face. Side s: axis s / 2, the upper face when s is
// odd; its faces are indexed by the cell's coordinates along b = a+1 and c = a+2 (mod 3).
class BoundaryFaces {
 public:
  BoundaryFaces(const Fields& fields, const std::vector<std::uint8_t>& active)
      : fields_(fields), lattice_(fields.lattice), active_(active), cells_(lattice_.grid.cells()) {
    std::int64_t first = 0;
    for (int s = 0; s < 6; ++s) {
      first_face_[s] = first;
      first += face_count(s);
    }
    fine_.resize(6);
    for (int s = 0; s < 6; ++s) {
      fine_[s].assign(face_count(s), 0);
      tbb::parallel_for(std::int64_t(0), face_count(s),
                        [&, s](std::int64_t f) { fine_[s][f] = is_fine(s, f); });
    }
  }

  std::vector<MeshPiece> faces() const {
    std::vector<MeshPiece> pieces(std::size_t(first_face_[5] + face_count(5)));
    for (int s = 0; s < 6; ++s)
      tbb::parallel_for(std::int64_t(0), face_count(s),
                        [&, s](std::int64_t f) { pieces[first_face_[s] + f] = face(s, f); });
    return pieces;
  }

 private:
  static int axis_b(int s) { return (s / 2 + 1) % 3; }
  static int axis_c(int s) { return (s / 2 + 2) % 3; }
  std::int64_t face_count(int s) const {
    return std::int64_t(cells_[axis_b(s)]) * cells_[axis_c(s)];
  }

  CellCoord cell_of(int s, std::int64_t f) const {
    const int a = s / 2;
    CellCoord c{};
    c[a] = (s % 2) ? cells_[a] - 1 : 0;
    c[axis_b(s)] = int(f % cells_[axis_b(s)]);
    c[axis_c(s)] = int(f / cells_[axis_b(s)]);
    return c;
  }
  std::int64_t face_of(int s, const CellCoord& c) const {
    return c[axis_b(s)] + std::int64_t(cells_[axis_b(s)]) * c[axis_c(s)];
  }

  // Fine: some node of the face moves, so it is emitted voxel face by voxel face.
  std::uint8_t is_fine(int s, std::int64_t f) const {
    const CellIndex cell = lattice_.grid.index(cell_of(s, f));
    if (!active_[cell]) return 0;
    CellBlock block(fields_, cell);
    const int a = s / 2, b = axis_b(s), c = axis_c(s), r = lattice_.resolution;
    VoxelCoord g = block.lo();
    g[a] = (s % 2) ? lattice_.voxels[a] : 0;
    for (int j = 0; j <= r; ++j)
      for (int i = 0; i <= r; ++i) {
        VoxelCoord h = g;
        h[b] += i;
        h[c] += j;
        if (block.moved(h)) return 1;
      }
    return 0;
  }

  bool fine(int s, const CellCoord& c) const { return fine_[s][face_of(s, c)]; }

  MeshPiece face(int s, std::int64_t f) const {
    const CellCoord cc = cell_of(s, f);
    const CellIndex cell = lattice_.grid.index(cc);
    const int a = s / 2, b = axis_b(s), c = axis_c(s), r = lattice_.resolution;
    const bool high = s % 2;
    MeshPiece piece;
    PieceWriter out(lattice_, piece);
    VoxelCoord o{cc[0] * r, cc[1] * r, cc[2] * r};
    o[a] = high ? lattice_.voxels[a] : 0;
    if (fine_[s][f]) {
      CellBlock block(fields_, cell);
      for (int j = 0; j < r; ++j)
        for (int i = 0; i < r; ++i) {
          VoxelCoord q = offset(offset(o, b, i), c, j);
          VoxelCoord v = q;
          if (high) v[a] -= 1;
          const MaterialId inside = block.label(v);
          out.quad({out.node(block, q), out.node(block, offset(q, b)),
                    out.node(block, offset(offset(q, b), c)), out.node(block, offset(q, c))},
                   high ? outside_material : inside, high ? inside : outside_material);
        }
      return piece;
    }
    VoxelCoord v = o;
    if (high) v[a] -= 1;
    const MaterialId inside = fields_.labels->tree().getValue(coord(v));
    const MaterialId front = high ? outside_material : inside;
    const MaterialId back = high ? inside : outside_material;
    // The four sides counter-clockwise about +a, each split into voxel edges when the face
    // across it is emitted voxel by voxel.
    const std::array<bool, 4> split{
        cc[c] > 0 ? fine(s, offset_cell(cc, c, -1)) : fine(2 * c, cc),
        cc[b] < cells_[b] - 1 ? fine(s, offset_cell(cc, b, 1)) : fine(2 * b + 1, cc),
        cc[c] < cells_[c] - 1 ? fine(s, offset_cell(cc, c, 1)) : fine(2 * c + 1, cc),
        cc[b] > 0 ? fine(s, offset_cell(cc, b, -1)) : fine(2 * b, cc)};
    const std::array<VoxelCoord, 4> corner{o, offset(o, b, r), offset(offset(o, b, r), c, r),
                                           offset(o, c, r)};
    if (!split[0] && !split[1] && !split[2] && !split[3]) {
      out.quad({out.fixed_node(corner[0]), out.fixed_node(corner[1]), out.fixed_node(corner[2]),
                out.fixed_node(corner[3])},
               front, back);
      return piece;
    }
    std::vector<std::int64_t> ring;
    const std::array<std::pair<int, int>, 4> step{{{b, 1}, {c, 1}, {b, -1}, {c, -1}}};
    for (int side = 0; side < 4; ++side) {
      ring.push_back(out.fixed_node(corner[side]));
      if (!split[side]) continue;
      for (int i = 1; i < r; ++i)
        ring.push_back(
            out.fixed_node(offset(corner[side], step[side].first, step[side].second * i)));
    }
    const std::int64_t centre = node_key_count(lattice_) + first_face_[s] + f;
    Vec3 p = lattice_point(o);
    p[b] += 0.5 * r;
    p[c] += 0.5 * r;
    piece.points.emplace_back(centre, p);
    for (std::size_t i = 0; i < ring.size(); ++i)
      out.triangle(centre, ring[i], ring[(i + 1) % ring.size()], front, back);
    return piece;
  }

  static CellCoord offset_cell(CellCoord c, int axis, int by) {
    c[axis] += by;
    return c;
  }

  const Fields& fields_;
  const VoxelLattice& lattice_;
  const std::vector<std::uint8_t>& active_;
  CellCoord cells_;
  std::array<std::int64_t, 6> first_face_{};
  std::vector<std::vector<std::uint8_t>> fine_;
};

Reconstruction assemble(const VoxelLattice& lattice, std::vector<MeshPiece>& pieces) {
  std::vector<std::pair<std::int64_t, Vec3>> points;
  std::size_t face_count = 0;
  for (const MeshPiece& p : pieces) {
    points.insert(points.end(), p.points.begin(), p.points.end());
    face_count += p.faces.size();
  }
  std::stable_sort(points.begin(), points.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  points.erase(std::unique(points.begin(), points.end(),
                           [](const auto& x, const auto& y) { return x.first == y.first; }),
               points.end());
  Reconstruction mesh;
  mesh.dimension = lattice.dimension();
  mesh.points.resize(points.size());
  tbb::parallel_for(std::size_t(0), points.size(),
                    [&](std::size_t i) { mesh.points[i] = lattice.world(points[i].second); });
  const auto index_of = [&](std::int64_t key) {
    const auto it = std::lower_bound(points.begin(), points.end(), key,
                                     [](const auto& e, std::int64_t k) { return e.first < k; });
    assert(it != points.end() && it->first == key);
    return std::uint32_t(it - points.begin());
  };
  mesh.faces.reserve(face_count);
  for (const MeshPiece& p : pieces)
    for (const KeyedFace& f : p.faces)
      mesh.faces.push_back(
          {{index_of(f.key[0]), index_of(f.key[1]), index_of(f.key[2])}, f.front, f.back});
  return mesh;
}

}  // namespace

Reconstruction partition_mesh(const Fields& fields, const std::vector<CellIndex>& active) {
  const VoxelLattice& lattice = fields.lattice;
  std::vector<MeshPiece> pieces(active.size());
  tbb::parallel_for(std::size_t(0), active.size(),
                    [&](std::size_t i) { pieces[i] = interface_faces(fields, active[i]); });
  if (lattice.dimension() == 2) {
    const CellCoord n = lattice.grid.cells();
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        if (i == 0 || j == 0 || i == n[0] - 1 || j == n[1] - 1)
          pieces.push_back(boundary_segments(fields, lattice.grid.index({i, j, 0})));
  } else {
    std::vector<std::uint8_t> is_active(lattice.grid.cell_count(), 0);
    for (CellIndex c : active) is_active[c] = 1;
    std::vector<MeshPiece> boundary = BoundaryFaces(fields, is_active).faces();
    std::move(boundary.begin(), boundary.end(), std::back_inserter(pieces));
  }
  return assemble(lattice, pieces);
}

}  // namespace vamir::levelset::detail
