#include "vamir/topology/seed_mesh.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "vamir/error.h"
#include "vamir/limits.h"

namespace vamir::inline topology {
namespace {

// Lattice keys stay below 2^48 (checked; a grid within limits.h has at most 2^28 * 65^3 nodes),
// so the top bits are free to carry a face's axis.
constexpr double max_lattice_nodes = 281474976710656.0;  // 2^48
constexpr int axis_shift = 62;
constexpr std::uint64_t key_mask = (std::uint64_t(1) << axis_shift) - 1;

// A face of the subcell lattice before vertex numbering: its lowest lattice node, its axis (the
// normal's direction) and the labels on either side.
struct LatticeFace {
  std::uint64_t origin_and_axis = 0;
  MaterialId front = outside_material;  // the label of the subcell on the +axis side
  MaterialId back = outside_material;
  std::uint64_t origin() const { return origin_and_axis & key_mask; }
  int axis() const { return int(origin_and_axis >> axis_shift); }
};

// The subcell lattice of a Seed: global subcell g = i*D + s along each axis.
struct Lattice {
  int dimension = 3;
  int d = 1;
  CellCoord cells{};
  CellCoord depth{};                        // subcells per cell along each axis (z: 1 in 2D)
  std::array<std::uint64_t, 3> stride{};    // lattice-key step along each axis
  std::array<std::vector<double>, 3> node;  // world coordinate of every lattice node per axis

  std::uint64_t key(const CellCoord& g) const {
    return std::uint64_t(g[0]) * stride[0] + std::uint64_t(g[1]) * stride[1] +
           std::uint64_t(g[2]) * stride[2];
  }
};

// The node coordinates x_i + (s/D) (x_{i+1} - x_i): each lattice node from its own cell's
// endpoints, so nodes on cell boundaries are the grid's coordinates exactly.
std::vector<double> lattice_nodes(const std::vector<double>& x, int depth) {
  const int cells = int(x.size()) - 1;
  std::vector<double> node(std::size_t(cells) * depth + 1);
  for (int i = 0; i < cells; ++i)
    for (int s = 0; s < depth; ++s)
      node[std::size_t(i) * depth + s] = s == 0 ? x[i] : x[i] + (x[i + 1] - x[i]) * s / depth;
  node.back() = x.back();
  return node;
}

Lattice make_lattice(const Seed& seed) {
  Lattice l;
  l.dimension = seed.grid.dimension;
  l.d = seed.subdivisions;
  l.cells = seed.grid.cells();
  l.depth = {l.d, l.d, l.dimension == 3 ? l.d : 1};
  l.stride[0] = 1;
  for (int a = 1; a < 3; ++a)
    l.stride[a] = l.stride[a - 1] * (std::uint64_t(l.cells[a - 1]) * l.depth[a - 1] + 1);
  for (int a = 0; a < 3; ++a) l.node[a] = lattice_nodes(seed.grid.nodes[a], l.depth[a]);
  return l;
}

[[noreturn]] void throw_bad_seed(const std::string& what) {
  throw UsageError("the Seed is inconsistent: " + what);
}

void check_seed(const Seed& seed) {
  std::ostringstream msg;
  if (seed.grid.dimension != 2 && seed.grid.dimension != 3) {
    msg << "its grid has dimension " << seed.grid.dimension << "; the rule is 2 or 3";
    throw_bad_seed(msg.str());
  }
  if (seed.subdivisions < 1 || seed.subdivisions > max_subdivisions) {
    msg << "subdivisions is " << seed.subdivisions << "; the rule is 1 to " << max_subdivisions;
    throw_bad_seed(msg.str());
  }
  double node_count = 1;
  for (int a = 0; a < 3; ++a)
    node_count *=
        double(seed.grid.nodes[a].size() - 1) * (a < seed.grid.dimension ? seed.subdivisions : 1) +
        1;
  if (node_count > max_lattice_nodes) {
    msg << "its subcell lattice would have " << node_count << " nodes; the limit is 2^48";
    throw_bad_seed(msg.str());
  }
  const CellIndex cells = seed.grid.cell_count();
  if (CellIndex(seed.cell_material.size()) != cells ||
      CellIndex(seed.subcell_offset.size()) != cells) {
    msg << "cell_material has " << seed.cell_material.size() << " and subcell_offset "
        << seed.subcell_offset.size() << " entries for " << cells << " cells";
    throw_bad_seed(msg.str());
  }
  const std::int64_t per_cell = seed.subcells_per_cell();
  const std::int64_t labels = std::int64_t(seed.subcell_labels.size());
  for (CellIndex c = 0; c < cells; ++c) {
    const std::int64_t o = seed.subcell_offset[c];
    if (o < 0 && seed.cell_material[c] < 0) {
      msg << "cell " << c << " is pure with material " << seed.cell_material[c]
          << "; materials are >= 0";
      throw_bad_seed(msg.str());
    }
    if (o >= 0 && o + per_cell > labels) {
      msg << "cell " << c << " has subcell offset " << o << " but there are only " << labels
          << " subcell labels (" << per_cell << " per mixed cell)";
      throw_bad_seed(msg.str());
    }
  }
  for (std::int64_t i = 0; i < labels; ++i) {
    if (seed.subcell_labels[i] < 0) {
      msg << "subcell label " << i << " is " << seed.subcell_labels[i] << "; materials are >= 0";
      throw_bad_seed(msg.str());
    }
  }
}

// The labels of one cell, or of the outside beyond the domain.
struct CellLabels {
  const MaterialId* subcell = nullptr;  // D^dim labels of a mixed cell; null when uniform
  MaterialId uniform = outside_material;
  int d = 1;

  MaterialId at(const CellCoord& s) const {
    return subcell ? subcell[s[0] + d * (s[1] + d * s[2])] : uniform;
  }
};

CellLabels cell_labels(const Seed& seed, const CellCoord& c) {
  const CellIndex i = seed.grid.index(c);
  const std::int64_t o = seed.subcell_offset[i];
  if (o < 0) return {nullptr, seed.cell_material[i], seed.subdivisions};
  return {seed.subcell_labels.data() + o, outside_material, seed.subdivisions};
}

// Emits the faces of the lattice plane `plane` (along axis a) inside the cell column at `c`,
// between subcell layer `lower_layer` of `lower` and layer `upper_layer` of `upper`.
void emit_plane(const Lattice& l, int a, int plane, const CellCoord& c, const CellLabels& lower,
                int lower_layer, const CellLabels& upper, int upper_layer,
                std::vector<LatticeFace>& out) {
  const int b = (a + 1) % 3, e = (a + 2) % 3;
  CellCoord sl{}, su{}, g{};
  sl[a] = lower_layer;
  su[a] = upper_layer;
  g[a] = plane;
  for (int t = 0; t < l.depth[e]; ++t) {
    for (int s = 0; s < l.depth[b]; ++s) {
      sl[b] = su[b] = s;
      sl[e] = su[e] = t;
      const MaterialId back = lower.at(sl), front = upper.at(su);
      if (back == front) continue;
      g[b] = c[b] * l.depth[b] + s;
      g[e] = c[e] * l.depth[e] + t;
      out.push_back({l.key(g) | (std::uint64_t(a) << axis_shift), front, back});
    }
  }
}

// The faces a cell owns: along each axis its lower cell face, its interior subcell planes (mixed
// cells only) and, on the domain's upper side, its upper cell face. A face between two uniform
// cells of one material yields no faces (section 4: degenerate faces are discarded).
void emit_cell(const Seed& seed, const Lattice& l, const CellCoord& c,
               std::vector<LatticeFace>& out) {
  const CellLabels here = cell_labels(seed, c);
  const CellLabels outside{nullptr, outside_material, l.d};
  for (int a = 0; a < l.dimension; ++a) {
    const int last = l.depth[a] - 1;
    CellCoord below = c;
    --below[a];
    const CellLabels lower = c[a] > 0 ? cell_labels(seed, below) : outside;
    if (lower.subcell || here.subcell || lower.uniform != here.uniform)
      emit_plane(l, a, c[a] * l.depth[a], c, lower, last, here, 0, out);
    if (here.subcell)
      for (int s = 1; s <= last; ++s)
        emit_plane(l, a, c[a] * l.depth[a] + s, c, here, s - 1, here, s, out);
    if (c[a] == l.cells[a] - 1)
      emit_plane(l, a, (c[a] + 1) * l.depth[a], c, here, last, outside, 0, out);
  }
}

// The lattice nodes a face uses, in face order (3D: the square's corners counter-clockwise seen
// from +axis; 2D: the segment's start and end).
int face_corners(const Lattice& l, const LatticeFace& f, std::uint64_t corner[4]) {
  const int a = f.axis(), b = (a + 1) % 3, e = (a + 2) % 3;
  const std::uint64_t o = f.origin();
  if (l.dimension == 3) {
    corner[0] = o;
    corner[1] = o + l.stride[b];
    corner[2] = o + l.stride[b] + l.stride[e];
    corner[3] = o + l.stride[e];
    return 4;
  }
  const int along = a == 0 ? 1 : 0;
  corner[0] = a == 0 ? o : o + l.stride[along];
  corner[1] = a == 0 ? o + l.stride[along] : o;
  return 2;
}

// One cell layer along the last axis: its lattice faces and the sorted lattice nodes they use.
struct Slab {
  std::vector<LatticeFace> faces;
  std::vector<std::uint64_t> nodes;
};

Slab slab_faces(const Seed& seed, const Lattice& l, int layer) {
  Slab slab;
  const int top = l.dimension - 1;
  CellCoord c{};
  c[top] = layer;
  const int rows = l.dimension == 3 ? l.cells[1] : 1;
  for (int j = 0; j < rows; ++j) {
    if (l.dimension == 3) c[1] = j;
    for (int i = 0; i < l.cells[0]; ++i) {
      c[0] = i;
      emit_cell(seed, l, c, slab.faces);
    }
  }
  std::uint64_t corner[4];
  slab.nodes.reserve(slab.faces.size() * (l.dimension == 3 ? 4 : 2));
  for (const LatticeFace& f : slab.faces) {
    const int n = face_corners(l, f, corner);
    slab.nodes.insert(slab.nodes.end(), corner, corner + n);
  }
  std::sort(slab.nodes.begin(), slab.nodes.end());
  slab.nodes.erase(std::unique(slab.nodes.begin(), slab.nodes.end()), slab.nodes.end());
  slab.nodes.shrink_to_fit();
  return slab;
}

// Every lattice node used, sorted: a node's vertex id is its position here. Lattice keys grow
// with the last axis first, and slab k's nodes lie on the planes kD..(k+1)D of that axis, sharing
// only the plane (k+1)D with slab k+1; so the sorted union is each slab's nodes below its top
// plane, in slab order, with the top plane's nodes merged into the next slab's.
std::vector<std::uint64_t> used_nodes(const Lattice& l, const std::vector<Slab>& slabs) {
  const int top = l.dimension - 1, layers = int(slabs.size());
  std::size_t total = 0;
  for (const Slab& s : slabs) total += s.nodes.size();
  std::vector<std::uint64_t> nodes, carried;
  nodes.reserve(total);
  for (int k = 0; k < layers; ++k) {
    const std::vector<std::uint64_t>& own = slabs[k].nodes;
    const auto split = k + 1 == layers
                           ? own.end()
                           : std::lower_bound(own.begin(), own.end(),
                                              std::uint64_t(k + 1) * l.depth[top] * l.stride[top]);
    std::set_union(carried.begin(), carried.end(), own.begin(), split, std::back_inserter(nodes));
    carried.assign(split, own.end());
  }
  if (nodes.size() > std::numeric_limits<std::uint32_t>::max())
    throw UsageError("the seed mesh would have " + std::to_string(nodes.size()) +
                     " vertices; face vertex ids hold at most 2^32 - 1");
  return nodes;
}

Vec3 node_position(const Lattice& l, std::uint64_t key) {
  const std::uint64_t z = key / l.stride[2], rest = key % l.stride[2];
  const double pz = l.dimension == 3 ? l.node[2][z] : 0.0;
  return {l.node[0][rest % l.stride[1]], l.node[1][rest / l.stride[1]], pz};
}

// The vertex id of each of a slab's nodes: its sorted nodes are a subsequence of the sorted
// global list, found by one forward walk.
std::vector<std::uint32_t> vertex_ids(const Slab& slab, const std::vector<std::uint64_t>& nodes) {
  std::vector<std::uint32_t> id(slab.nodes.size());
  if (slab.nodes.empty()) return id;
  std::size_t g =
      std::size_t(std::lower_bound(nodes.begin(), nodes.end(), slab.nodes.front()) - nodes.begin());
  for (std::size_t i = 0; i < slab.nodes.size(); ++i) {
    while (nodes[g] != slab.nodes[i]) ++g;
    id[i] = std::uint32_t(g);
  }
  return id;
}

// Finds a slab's nodes by lattice row (fixed y and z): the sorted nodes of one row are
// contiguous, so a lookup searches only its row.
class SlabIndex {
 public:
  SlabIndex(const Lattice& l, const Slab& slab, const std::vector<std::uint64_t>& nodes)
      : keys_(slab.nodes), row_length_(l.stride[1]), id_(vertex_ids(slab, nodes)) {
    if (keys_.empty()) return;
    first_row_ = keys_.front() / row_length_;
    row_start_.assign(keys_.back() / row_length_ - first_row_ + 2, 0);
    for (std::uint64_t key : keys_) ++row_start_[key / row_length_ - first_row_ + 1];
    for (std::size_t r = 1; r < row_start_.size(); ++r) row_start_[r] += row_start_[r - 1];
  }

  std::uint32_t vertex(std::uint64_t key) const {
    const std::uint64_t row = key / row_length_ - first_row_;
    const auto begin = keys_.begin() + row_start_[row], end = keys_.begin() + row_start_[row + 1];
    return id_[std::lower_bound(begin, end, key) - keys_.begin()];
  }

 private:
  const std::vector<std::uint64_t>& keys_;
  std::uint64_t row_length_;
  std::vector<std::uint32_t> id_;
  std::uint64_t first_row_ = 0;
  std::vector<std::uint32_t> row_start_;
};

// Writes a slab's faces at `out` with vertex ids: two triangles per square in 3D, one segment in
// 2D.
void number_faces(const Lattice& l, const Slab& slab, const std::vector<std::uint64_t>& nodes,
                  Face* out) {
  const SlabIndex index(l, slab, nodes);
  const auto id = [&](std::uint64_t key) { return index.vertex(key); };
  std::uint64_t corner[4];
  for (const LatticeFace& f : slab.faces) {
    face_corners(l, f, corner);
    if (l.dimension == 3) {
      const std::uint32_t v0 = id(corner[0]), v1 = id(corner[1]), v2 = id(corner[2]),
                          v3 = id(corner[3]);
      *out++ = {{v0, v1, v2}, f.front, f.back};
      *out++ = {{v0, v2, v3}, f.front, f.back};
    } else {
      const std::uint32_t p = id(corner[0]), q = id(corner[1]);
      *out++ = {{p, q, q}, f.front, f.back};
    }
  }
}

}  // namespace

Reconstruction seed_mesh(const Seed& seed) {
  check_seed(seed);
  const Lattice l = make_lattice(seed);
  const int layers = l.cells[l.dimension - 1];

  std::vector<Slab> slabs(layers);
  tbb::parallel_for(0, layers, [&](int k) { slabs[k] = slab_faces(seed, l, k); });
  const std::vector<std::uint64_t> nodes = used_nodes(l, slabs);

  const std::size_t per_face = l.dimension == 3 ? 2 : 1;
  std::vector<std::size_t> offset(layers + 1, 0);
  for (int k = 0; k < layers; ++k) offset[k + 1] = offset[k] + per_face * slabs[k].faces.size();

  Reconstruction r;
  r.dimension = l.dimension;
  r.faces.resize(offset[layers]);
  tbb::parallel_for(0, layers, [&](int k) {
    number_faces(l, slabs[k], nodes, r.faces.data() + offset[k]);
    slabs[k] = Slab{};
  });
  r.points.resize(nodes.size());
  tbb::parallel_for(std::size_t(0), nodes.size(),
                    [&](std::size_t i) { r.points[i] = node_position(l, nodes[i]); });
  return r;
}

}  // namespace vamir::topology
