#include "vamir/levelset/detail/partition_geometry.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <iterator>
#include <utility>

#include "vamir/geometry/clip.h"

namespace vamir::levelset::detail {
namespace {

using openvdb::Coord;
using PhiAccessor = openvdb::FloatGrid::ConstUnsafeAccessor;
using LabelAccessor = openvdb::Int32Grid::ConstUnsafeAccessor;

VoxelCoord offset(VoxelCoord v, int axis, int by = 1) {
  v[axis] += by;
  return v;
}

Vec3 lattice_point(const VoxelCoord& g) { return {double(g[0]), double(g[1]), double(g[2])}; }

// --- One cell's neighbourhood: labels, moved nodes and their positions -------------------------

// The labels of a cell's voxels and of the voxels next to them, and the positions of the cell's
// lattice nodes (computed on first use). Two blocks compute a shared node's position from the
// same data in the same order, so the node gets bit-identical coordinates from either.
class CellBlock {
 public:
  CellBlock(const Fields& fields, CellIndex cell)
      : fields_(fields), lattice_(fields.lattice), dim_(fields.lattice.dimension()) {
    const CellCoord c = lattice_.grid.coord(cell);
    const int r = lattice_.resolution;
    for (int a = 0; a < 3; ++a) {
      const bool lattice_axis = a < dim_;
      lo_[a] = lattice_axis ? c[a] * r : 0;
      size_[a] = lattice_axis ? r : 1;
      margin_[a] = lattice_axis ? 1 : 0;
      label_extent_[a] = size_[a] + 2 * margin_[a];
      node_extent_[a] = lattice_axis ? size_[a] + 1 : 1;
    }
    load_labels();
    const std::size_t nodes = std::size_t(node_extent_[0]) * node_extent_[1] * node_extent_[2];
    positions_.resize(nodes);
    known_.assign(nodes, 0);
    moved_.assign(nodes, unknown);
  }

  const VoxelCoord& lo() const { return lo_; }
  const VoxelCoord& size() const { return size_; }
  int dimension() const { return dim_; }

  /// True when the cell's voxels and the domain voxels next to them all carry one label: the
  /// cell is then that material's, whole, and no face of the partition meets it.
  bool uniform() const { return uniform_; }

  /// The label of voxel v (within one voxel of the cell), -1 outside the domain.
  MaterialId label(const VoxelCoord& v) const {
    if (labels_.empty()) return lattice_.contains(v) ? first_ : -1;
    return labels_[label_slot(v)];
  }

  /// True when the domain voxels around node g (on the cell's lattice) carry several labels.
  bool moved(const VoxelCoord& g) {
    const std::size_t s = node_slot(g);
    if (moved_[s] == unknown) {
      MaterialId seen = -1;
      bool several = false;
      for_each_corner_voxel(g, [&](const VoxelCoord& v) {
        const MaterialId l = label(v);
        if (l < 0) return;
        if (seen >= 0 && l != seen) several = true;
        seen = l;
      });
      moved_[s] = several ? 1 : 0;
    }
    return moved_[s] == 1;
  }

  /// The node's position in lattice coordinates (2D: z = 0).
  const Vec3& position(const VoxelCoord& g) {
    const std::size_t s = node_slot(g);
    if (!known_[s]) {
      positions_[s] = surface_net_position(g);
      known_[s] = 1;
    }
    return positions_[s];
  }

 private:
  std::size_t label_slot(const VoxelCoord& v) const {
    const int x = v[0] - lo_[0] + margin_[0], y = v[1] - lo_[1] + margin_[1], z = v[2] - lo_[2] + margin_[2];
    assert(x >= 0 && y >= 0 && z >= 0 && x < label_extent_[0] && y < label_extent_[1] && z < label_extent_[2]);
    return std::size_t(x) + std::size_t(label_extent_[0]) * (y + std::size_t(label_extent_[1]) * z);
  }
  std::size_t node_slot(const VoxelCoord& g) const {
    const int x = g[0] - lo_[0], y = g[1] - lo_[1], z = g[2] - lo_[2];
    assert(x >= 0 && y >= 0 && z >= 0 && x < node_extent_[0] && y < node_extent_[1] && z < node_extent_[2]);
    return std::size_t(x) + std::size_t(node_extent_[0]) * (y + std::size_t(node_extent_[1]) * z);
  }

  // When the block lies in tiles of one label (the label grid is pruned after every
  // projection), the cell is uniform and its labels need not be read one by one.
  bool in_one_tile_label(LabelAccessor& acc) {
    constexpr int leaf = int(openvdb::Int32Tree::LeafNodeType::DIM);
    VoxelCoord lo{}, hi{};
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::max(lo_[a] - margin_[a], 0);
      hi[a] = std::min(lo_[a] + size_[a] + margin_[a], lattice_.voxels[a]) - 1;
    }
    const auto first = [](int v) { return v & ~(leaf - 1); };
    for (int z = first(lo[2]); z <= hi[2]; z += leaf)
      for (int y = first(lo[1]); y <= hi[1]; y += leaf)
        for (int x = first(lo[0]); x <= hi[0]; x += leaf) {
          const Coord o(x, y, z);
          if (acc.probeConstLeaf(o)) return false;
          const MaterialId l = acc.getValue(o);
          if (first_ >= 0 && l != first_) return false;
          first_ = l;
        }
    return true;
  }

  void load_labels() {
    LabelAccessor acc = fields_.labels->getConstUnsafeAccessor();
    if (in_one_tile_label(acc)) {
      labels_.clear();
      return;
    }
    first_ = -1;
    labels_.assign(std::size_t(label_extent_[0]) * label_extent_[1] * label_extent_[2], -1);
    for (int z = 0; z < label_extent_[2]; ++z)
      for (int y = 0; y < label_extent_[1]; ++y)
        for (int x = 0; x < label_extent_[0]; ++x) {
          const VoxelCoord v{lo_[0] + x - margin_[0], lo_[1] + y - margin_[1], lo_[2] + z - margin_[2]};
          if (!lattice_.contains(v)) continue;
          const MaterialId l = acc.getValue(coord(v));
          labels_[std::size_t(x) + std::size_t(label_extent_[0]) * (y + std::size_t(label_extent_[1]) * z)] = l;
          uniform_ = uniform_ && (first_ < 0 || l == first_);
          if (first_ < 0) first_ = l;
        }
  }

  // The voxels around node g: g - (0 or 1) along each lattice axis (2D: z = 0).
  template <class Visit>
  void for_each_corner_voxel(const VoxelCoord& g, Visit&& visit) const {
    const int nz = dim_ == 3 ? 2 : 1;
    for (int dz = 0; dz < nz; ++dz)
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) visit(VoxelCoord{g[0] - 1 + dx, g[1] - 1 + dy, g[2] - (nz == 2 ? 1 - dz : 0)});
  }

  float phi(MaterialId m, const VoxelCoord& v) {
    for (auto& [material, acc] : accessors_)
      if (material == m) return acc.getValue(coord(v));
    accessors_.emplace_back(m, fields_.phi[m]->getConstUnsafeAccessor());
    return accessors_.back().second.getValue(coord(v));
  }

  Vec3 voxel_centre(const VoxelCoord& v) const {
    return {v[0] + 0.5, v[1] + 0.5, dim_ == 3 ? v[2] + 0.5 : 0.0};
  }

  // Where phi_a - phi_b changes sign on the segment between the centres of p (label a) and q
  // (label b), by linear interpolation; the midpoint when the values disagree with the labels.
  // Each edge is shared by the nodes around it, so its parameter is kept once computed.
  Vec3 crossing(const VoxelCoord& p, MaterialId a, int axis, MaterialId b) {
    const VoxelCoord q = offset(p, axis);
    if (crossings_.empty()) crossings_.assign(labels_.size() * 3, -1.0);
    double& t = crossings_[label_slot(p) * 3 + axis];
    if (t < 0) {
      const double dp = double(phi(a, p)) - double(phi(b, p));
      const double dq = double(phi(a, q)) - double(phi(b, q));
      const double denominator = dp - dq;
      t = denominator < 0 ? std::clamp(dp / denominator, 0.0, 1.0) : 0.5;
    }
    const Vec3 cp = voxel_centre(p), cq = voxel_centre(q);
    return cp + t * (cq - cp);
  }

  // The surface-net vertex of node g: the mean of the crossings on the edges between its
  // differently labelled domain voxels, with domain-boundary coordinates held.
  Vec3 surface_net_position(const VoxelCoord& g) {
    Vec3 sum{0, 0, 0};
    int count = 0;
    for (int a = 0; a < dim_; ++a) {
      const int b = (a + 1) % dim_, c = (a + 2) % dim_;
      for (int oc = 0; oc < (dim_ == 3 ? 2 : 1); ++oc)
        for (int ob = 0; ob < 2; ++ob) {
          VoxelCoord p = g;
          p[a] -= 1;
          p[b] -= 1 - ob;
          if (dim_ == 3) p[c] -= 1 - oc;
          const VoxelCoord q = offset(p, a);
          const MaterialId la = label(p), lb = label(q);
          if (la < 0 || lb < 0 || la == lb) continue;
          sum += crossing(p, la, a, lb);
          ++count;
        }
    }
    Vec3 position = lattice_point(g);
    if (dim_ == 2) position.z = 0;
    if (count == 0) return position;
    Vec3 mean = sum * (1.0 / count);
    for (int a = 0; a < dim_; ++a)
      if (g[a] == 0 || g[a] == lattice_.voxels[a]) mean[a] = g[a];
    if (dim_ == 2) mean.z = 0;
    return mean;
  }

  const Fields& fields_;
  const VoxelLattice& lattice_;
  int dim_;
  VoxelCoord lo_{}, size_{}, margin_{}, label_extent_{}, node_extent_{};
  std::vector<MaterialId> labels_;
  MaterialId first_ = -1;
  bool uniform_ = true;
  std::vector<double> crossings_;  // per block voxel and axis: edge parameter, -1 unknown
  std::vector<Vec3> positions_;
  std::vector<std::uint8_t> known_;
  static constexpr std::int8_t unknown = -1;
  std::vector<std::int8_t> moved_;
  std::vector<std::pair<MaterialId, PhiAccessor>> accessors_;
};

// --- Volumes -----------------------------------------------------------------------------------

struct Contribution {
  CellIndex cell;
  MaterialId material;
  double volume;
};

struct CellIntegral {
  std::vector<MaterialFraction> own;   // .fraction: volume inside the cell itself
  std::vector<Contribution> foreign;   // parts of the cell's voxels lying in neighbouring cells
};

void add_volume(std::vector<MaterialFraction>& volumes, MaterialId m, double v) {
  for (MaterialFraction& e : volumes)
    if (e.material == m) {
      e.fraction += v;
      return;
    }
  volumes.push_back({m, v});
}

double tetrahedron_volume(const std::array<Vec3, 4>& t) {
  return dot(t[1] - t[0], cross(t[2] - t[0], t[3] - t[0])) / 6;
}
double triangle_area(const std::array<Vec3, 3>& t) {
  const Vec3 u = t[1] - t[0], v = t[2] - t[0];
  return (u.x * v.y - u.y * v.x) / 2;
}

// Integrates one cell's voxels: a voxel whose corners all stay put is the cell's own; a deformed
// one is split into simplices (six tetrahedra, two triangles in 2D), each clipped against the
// cells (clip.h) unless it lies inside the voxel's own cell.
class CellIntegrator {
 public:
  CellIntegrator(const Fields& fields, CellIndex cell)
      : lattice_(fields.lattice), cell_(cell), block_(fields, cell) {
    for (int a = 0; a < 3; ++a) {
      box_lo_[a] = block_.lo()[a];
      box_hi_[a] = block_.lo()[a] + block_.size()[a];
    }
  }

  CellIntegral run() {
    const VoxelCoord lo = block_.lo(), n = block_.size();
    if (block_.uniform()) {
      add_volume(result_.own, block_.label(lo), lattice_.cell_volume());
      return std::move(result_);
    }
    for (int z = 0; z < n[2]; ++z)
      for (int y = 0; y < n[1]; ++y)
        for (int x = 0; x < n[0]; ++x) voxel({lo[0] + x, lo[1] + y, lo[2] + z});
    return std::move(result_);
  }

 private:
  void voxel(const VoxelCoord& v) {
    const MaterialId m = block_.label(v);
    const int corners = block_.dimension() == 3 ? 8 : 4;
    std::array<VoxelCoord, 8> g{};
    bool deformed = false;
    for (int k = 0; k < corners; ++k) {
      g[k] = corner(v, k);
      deformed = deformed || block_.moved(g[k]);
    }
    if (!deformed) {
      add_volume(result_.own, m, 1);
      return;
    }
    if (block_.dimension() == 3) {
      hexahedron(g, m);
    } else {
      quad(g, m);
    }
  }

  // Corner k of voxel v: 3D bits (x, y, z) of k; 2D counter-clockwise (0,0) (1,0) (1,1) (0,1).
  VoxelCoord corner(const VoxelCoord& v, int k) const {
    if (block_.dimension() == 2) {
      static constexpr int dx[4] = {0, 1, 1, 0}, dy[4] = {0, 0, 1, 1};
      return {v[0] + dx[k], v[1] + dy[k], v[2]};
    }
    return {v[0] + (k & 1), v[1] + ((k >> 1) & 1), v[2] + ((k >> 2) & 1)};
  }

  // The deformed voxel as Freudenthal's six tetrahedra 0 -> e_i -> e_i + e_j -> (1,1,1): each
  // face is split along the diagonal from its lowest corner, like the mesh's faces and the
  // neighbouring voxels' tetrahedra, so the pieces tile the partition's regions exactly.
  void hexahedron(const std::array<VoxelCoord, 8>& g, MaterialId m) {
    std::array<Vec3, 8> p;
    for (int k = 0; k < 8; ++k) p[k] = block_.position(g[k]);
    static constexpr int order[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
    for (int t = 0; t < 6; ++t) {
      const int v1 = 1 << order[t][0], v2 = v1 | (1 << order[t][1]);
      // The last three orders are odd permutations: swapping two vertices keeps every piece
      // positively oriented on the undeformed voxel.
      if (t < 3) {
        tetrahedron({p[0], p[v1], p[v2], p[7]}, m);
      } else {
        tetrahedron({p[0], p[v2], p[v1], p[7]}, m);
      }
    }
  }

  void quad(const std::array<VoxelCoord, 8>& g, MaterialId m) {
    std::array<Vec3, 4> p;
    for (int k = 0; k < 4; ++k) p[k] = block_.position(g[k]);
    triangle({p[0], p[1], p[2]}, m);
    triangle({p[0], p[2], p[3]}, m);
  }

  bool inside_cell(const Vec3* points, int count) const {
    for (int i = 0; i < count; ++i)
      for (int a = 0; a < block_.dimension(); ++a)
        if (points[i][a] < box_lo_[a] || points[i][a] > box_hi_[a]) return false;
    return true;
  }

  void tetrahedron(const std::array<Vec3, 4>& t, MaterialId m) {
    if (inside_cell(t.data(), 4)) {
      add_volume(result_.own, m, tetrahedron_volume(t));
      return;
    }
    clip_tetrahedron(lattice_.index_grid, t, [&](CellIndex c, double v) { add(c, m, v); });
  }

  void triangle(const std::array<Vec3, 3>& t, MaterialId m) {
    if (inside_cell(t.data(), 3)) {
      add_volume(result_.own, m, triangle_area(t));
      return;
    }
    clip_triangle(lattice_.index_grid, t, [&](CellIndex c, double v) { add(c, m, v); });
  }

  void add(CellIndex c, MaterialId m, double v) {
    if (c == cell_) {
      add_volume(result_.own, m, v);
    } else {
      result_.foreign.push_back({c, m, v});
    }
  }

  const VoxelLattice& lattice_;
  CellIndex cell_;
  CellBlock block_;
  std::array<double, 3> box_lo_{}, box_hi_{};
  CellIntegral result_;
};

// --- Mesh --------------------------------------------------------------------------------------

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
  p.erase(std::unique(p.begin(), p.end(), [](const auto& x, const auto& y) { return x.first == y.first; }), p.end());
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
      tbb::parallel_for(std::int64_t(0), face_count(s), [&, s](std::int64_t f) { fine_[s][f] = is_fine(s, f); });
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
  std::int64_t face_count(int s) const { return std::int64_t(cells_[axis_b(s)]) * cells_[axis_c(s)]; }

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
    const std::array<VoxelCoord, 4> corner{o, offset(o, b, r), offset(offset(o, b, r), c, r), offset(o, c, r)};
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
      for (int i = 1; i < r; ++i) ring.push_back(out.fixed_node(offset(corner[side], step[side].first, step[side].second * i)));
    }
    const std::int64_t centre = node_key_count(lattice_) + first_face_[s] + f;
    Vec3 p = lattice_point(o);
    p[b] += 0.5 * r;
    p[c] += 0.5 * r;
    piece.points.emplace_back(centre, p);
    for (std::size_t i = 0; i < ring.size(); ++i) out.triangle(centre, ring[i], ring[(i + 1) % ring.size()], front, back);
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
  std::stable_sort(points.begin(), points.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  points.erase(std::unique(points.begin(), points.end(), [](const auto& x, const auto& y) { return x.first == y.first; }),
               points.end());
  Reconstruction mesh;
  mesh.dimension = lattice.dimension();
  mesh.points.resize(points.size());
  tbb::parallel_for(std::size_t(0), points.size(), [&](std::size_t i) { mesh.points[i] = lattice.world(points[i].second); });
  const auto index_of = [&](std::int64_t key) {
    const auto it = std::lower_bound(points.begin(), points.end(), key,
                                     [](const auto& e, std::int64_t k) { return e.first < k; });
    assert(it != points.end() && it->first == key);
    return std::uint32_t(it - points.begin());
  };
  mesh.faces.reserve(face_count);
  for (const MeshPiece& p : pieces)
    for (const KeyedFace& f : p.faces)
      mesh.faces.push_back({{index_of(f.key[0]), index_of(f.key[1]), index_of(f.key[2])}, f.front, f.back});
  return mesh;
}

}  // namespace

CellVolumeTable cell_volumes(const Fields& fields, const std::vector<CellIndex>& active) {
  std::vector<CellIntegral> integrals(active.size());
  tbb::parallel_for(std::size_t(0), active.size(),
                    [&](std::size_t i) { integrals[i] = CellIntegrator(fields, active[i]).run(); });
  CellVolumeTable table;
  table.cells = active;
  table.slot.assign(fields.lattice.grid.cell_count(), -1);
  for (std::size_t i = 0; i < active.size(); ++i) table.slot[active[i]] = std::int32_t(i);
  // Fixed summation order (own parts, then foreign ones by source cell) for determinism.
  std::vector<std::vector<MaterialFraction>> sums(active.size());
  for (std::size_t i = 0; i < active.size(); ++i)
    for (const MaterialFraction& e : integrals[i].own) add_volume(sums[i], e.material, e.fraction);
  for (const CellIntegral& integral : integrals)
    for (const Contribution& c : integral.foreign) {
      const std::int32_t s = table.slot[c.cell];
      assert(s >= 0 && "a deformed voxel reaches a cell that active_cells left out");
      if (s >= 0) add_volume(sums[s], c.material, c.volume);
    }
  for (std::vector<MaterialFraction>& s : sums) {
    std::sort(s.begin(), s.end(), [](const auto& x, const auto& y) { return x.material < y.material; });
    table.entries.insert(table.entries.end(), s.begin(), s.end());
    table.offsets.push_back(std::int64_t(table.entries.size()));
  }
  return table;
}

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
