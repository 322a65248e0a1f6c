#include "vamir/levelset/detail/fields.h"

#include <openvdb/tools/Prune.h>
#include <openvdb/tools/TopologyToLevelSet.h>
#include <openvdb/util/NullInterrupter.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <type_traits>
#include <utility>

namespace vamir::levelset::detail {
namespace {

// OpenVDB's interrupter interface (util/NullInterrupter.h) over the run's cancellation flag: the
// tool stops early when told, and the caller then throws Cancelled.
class FlagInterrupter : public openvdb::util::NullInterrupter {
 public:
  explicit FlagInterrupter(const RunControl& control) : control_(control) {}
  bool wasInterrupted(int = -1) override {
    return control_.cancel && control_.cancel->load(std::memory_order_relaxed);
  }

 private:
  const RunControl& control_;
};

using openvdb::Coord;
using openvdb::CoordBBox;
using FloatTree = openvdb::FloatTree;
using FloatLeaf = FloatTree::LeafNodeType;
using LabelLeaf = openvdb::Int32Tree::LeafNodeType;

constexpr int leaf_dim = int(FloatLeaf::DIM);

CoordBBox domain_box(const VoxelLattice& lattice) {
  const VoxelCoord& n = lattice.voxels;
  return {Coord(0, 0, 0), Coord(n[0] - 1, n[1] - 1, n[2] - 1)};
}

// The domain grown by `layers` voxels on every side.
CoordBBox grown_box(const VoxelLattice& lattice, int layers) {
  CoordBBox box = domain_box(lattice);
  box.expand(layers);
  return box;
}

Coord mirrored(const Coord& u, const VoxelLattice& lattice) {
  const VoxelCoord& n = lattice.voxels;
  return {mirror_index(u.x(), n[0]), mirror_index(u.y(), n[1]), mirror_index(u.z(), n[2])};
}

// Calls visit(u) for every voxel of `box` that lies outside the domain.
template <class Visit>
void for_each_outside(const CoordBBox& box, const VoxelLattice& lattice, Visit&& visit) {
  const CoordBBox domain = domain_box(lattice);
  for (int z = box.min().z(); z <= box.max().z(); ++z)
    for (int y = box.min().y(); y <= box.max().y(); ++y)
      for (int x = box.min().x(); x <= box.max().x(); ++x) {
        const Coord u(x, y, z);
        if (!domain.isInside(u)) visit(u);
      }
}

// --- The seed's labels on the voxel lattice ---------------------------------------------------

// The subcell index (0..D-1) holding the centre of local voxel l (0..R-1) along an axis.
int subcell_of(int l, int subdivisions, int resolution) {
  return int((std::int64_t(2 * l + 1) * subdivisions) / (2 * resolution));
}

openvdb::Int32Grid::Ptr seed_labels(const Seed& seed, const VoxelLattice& lattice) {
  auto labels = openvdb::Int32Grid::create(-1);
  auto& tree = labels->tree();
  auto acc = labels->getAccessor();
  const int r = lattice.resolution, d = seed.subdivisions;
  const int rz = lattice.dimension() == 3 ? r : 1;
  const Grid& grid = lattice.grid;
  for (CellIndex c = 0; c < grid.cell_count(); ++c) {
    const CellCoord cc = grid.coord(c);
    const Coord lo(cc[0] * r, cc[1] * r, cc[2] * rz);
    if (seed.subcell_offset[c] < 0) {
      tree.fill(CoordBBox(lo, lo.offsetBy(r - 1, r - 1, rz - 1)), seed.cell_material[c], true);
      continue;
    }
    for (int k = 0; k < rz; ++k)
      for (int j = 0; j < r; ++j)
        for (int i = 0; i < r; ++i) {
          const int sz = lattice.dimension() == 3 ? subcell_of(k, d, r) : 0;
          acc.setValueOn(lo.offsetBy(i, j, k),
                         seed.label(c, subcell_of(i, d, r), subcell_of(j, d, r), sz));
        }
  }
  openvdb::tools::prune(tree);
  return labels;
}

// Per material, the mask of its voxels and of their mirror images `reach` voxels deep outside
// the domain, so that topologyToLevelSet sees no interface at the domain faces.
std::vector<openvdb::MaskGrid::Ptr> material_masks(const openvdb::Int32Grid& labels,
                                                   const VoxelLattice& lattice, int materials,
                                                   int reach) {
  std::vector<openvdb::MaskGrid::Ptr> masks(materials);
  for (auto& m : masks) m = openvdb::MaskGrid::create(false);
  for (auto it = labels.cbeginValueOn(); it; ++it) {
    if (it.isVoxelValue()) continue;
    CoordBBox box;
    it.getBoundingBox(box);
    masks[*it]->tree().fill(box, true, true);
  }
  std::vector<openvdb::MaskGrid::Accessor> targets;
  for (auto& m : masks) targets.push_back(m->getAccessor());
  for (auto it = labels.cbeginValueOn(); it; ++it)
    if (it.isVoxelValue()) targets[*it].setValueOn(it.getCoord());
  auto source = labels.getConstAccessor();
  for_each_outside(grown_box(lattice, reach), lattice, [&](const Coord& u) {
    targets[source.getValue(mirrored(u, lattice))].setValueOn(u);
  });
  return masks;
}

// --- Ghost layers ------------------------------------------------------------------------------

// The range of mirror sources of voxel coordinates [lo, hi] along an axis of n voxels.
std::pair<int, int> source_range(int lo, int hi, int n) {
  int smin = n, smax = -1;
  for (int u = lo; u <= hi; ++u) {
    const int s = mirror_index(u, n);
    smin = std::min(smin, s);
    smax = std::max(smax, s);
  }
  return {smin, smax};
}

// True when `block` (an aligned leaf-sized box of the ghost shell) already mirrors its sources:
// it has no leaf, and every source voxel lies in tiles of the block's own (inactive) value.
template <class Accessor>
bool block_mirrors_tiles(Accessor& acc, const CoordBBox& block, const VoxelLattice& lattice) {
  if (acc.probeConstLeaf(block.min()) || acc.isValueOn(block.min())) return false;
  const float value = acc.getValue(block.min());
  std::array<std::pair<int, int>, 3> source;
  for (int a = 0; a < 3; ++a)
    source[a] = source_range(block.min()[a], block.max()[a], lattice.voxels[a]);
  const auto first = [](int s) { return s & ~(leaf_dim - 1); };
  for (int z = first(source[2].first); z <= source[2].second; z += leaf_dim)
    for (int y = first(source[1].first); y <= source[1].second; y += leaf_dim)
      for (int x = first(source[0].first); x <= source[0].second; x += leaf_dim) {
        const Coord o(x, y, z);
        if (acc.probeConstLeaf(o) || acc.isValueOn(o) || acc.getValue(o) != value) return false;
      }
  return true;
}

// Active voxels beyond the ghost shell (the tracker dilates the band by a voxel per step) are
// switched off with their sign's background value.
void trim_beyond_shell(openvdb::FloatGrid& phi, const VoxelLattice& lattice) {
  const CoordBBox shell = grown_box(lattice, ghost_layers);
  const float w = phi.background();
  for (auto leaf = phi.tree().beginLeaf(); leaf; ++leaf) {
    if (shell.isInside(leaf->getNodeBoundingBox())) continue;
    for (auto it = leaf->beginValueOn(); it; ++it)
      if (!shell.isInside(it.getCoord())) leaf->setValueOff(it.pos(), *it < 0 ? -w : w);
  }
}

// --- The projection ------------------------------------------------------------------------------

// The phi leaves of every material at one leaf position, and the label leaf there (null when the
// labels are a tile there and the pass only counts). FieldsT is Fields or const Fields.
template <class FieldsT>
struct LeafGroup {
  static constexpr bool writable = !std::is_const_v<FieldsT>;
  using PhiLeaf = std::conditional_t<writable, FloatLeaf, const FloatLeaf>;
  using Labels = std::conditional_t<writable, LabelLeaf, const LabelLeaf>;
  Coord origin;
  std::vector<MaterialId> materials;  // ascending
  std::vector<PhiLeaf*> leaves;
  Labels* labels = nullptr;
};

template <class FieldsT>
std::vector<LeafGroup<FieldsT>> leaf_groups(FieldsT& fields) {
  const CoordBBox domain = domain_box(fields.lattice);
  std::vector<std::pair<Coord, MaterialId>> entries;
  for (MaterialId m = 0; m < fields.material_count(); ++m)
    for (auto leaf = fields.phi[m]->tree().cbeginLeaf(); leaf; ++leaf)
      if (domain.hasOverlap(leaf->getNodeBoundingBox())) entries.emplace_back(leaf->origin(), m);
  std::sort(entries.begin(), entries.end());
  std::vector<LeafGroup<FieldsT>> groups;
  for (const auto& [origin, m] : entries) {
    if (groups.empty() || groups.back().origin != origin)
      groups.push_back({origin, {}, {}, nullptr});
    groups.back().materials.push_back(m);
    groups.back().leaves.push_back(fields.phi[m]->tree().probeLeaf(origin));
  }
  auto& label_tree = fields.labels->tree();
  for (auto& g : groups) {
    if constexpr (LeafGroup<FieldsT>::writable) {
      g.labels = label_tree.touchLeaf(g.origin);
    } else {
      g.labels = label_tree.probeConstLeaf(g.origin);
    }
  }
  return groups;
}

// The two smallest values at voxel i of a group, the argmin's position (lowest material on
// ties) and whether any material's band holds the voxel.
struct Smallest {
  float phi1 = 0, phi2 = 0;
  int first = -1;
  bool in_band = false;
  bool has_material = false;  // `material` is among the group's materials
};

template <class Group>
Smallest smallest_two(const Group& g, openvdb::Index i, float w, MaterialId material) {
  Smallest s;
  s.phi2 = w;
  for (std::size_t k = 0; k < g.materials.size(); ++k) {
    s.in_band = s.in_band || g.leaves[k]->isValueOn(i);
    s.has_material = s.has_material || g.materials[k] == material;
    const float v = g.leaves[k]->getValue(i);
    if (s.first < 0 || v < s.phi1) {
      if (s.first >= 0) s.phi2 = s.phi1;
      s.phi1 = v;
      s.first = int(k);
    } else if (v < s.phi2) {
      s.phi2 = v;
    }
  }
  return s;
}

// One voxel of a leaf group: projects it and sets its label (project pass), then counts it.
template <class Group>
void partition_voxel(Group& g, openvdb::Index i, MaterialId previous, float w,
                     PartitionCounts& counts) {
  const Smallest s = smallest_two(g, i, w, previous);
  if (!s.in_band) return;
  ++counts.band_voxels;
  // All candidates non-negative and the voxel's material not among them: it lies deep inside a
  // material whose band does not reach here; there is nothing to couple.
  const bool inside_other = s.phi1 >= 0 && previous >= 0 && !s.has_material;
  MaterialId label = previous;
  if constexpr (Group::writable) {
    if (!inside_other) {
      if (s.phi2 < w) {
        const float shift = 0.5f * (s.phi1 + s.phi2);
        for (std::size_t k = 0; k < g.materials.size(); ++k)
          if (g.leaves[k]->isValueOn(i))
            g.leaves[k]->setValueOnly(i, std::clamp(g.leaves[k]->getValue(i) - shift, -w, w));
      }
      label = g.materials[s.first];
      g.labels->setValueOn(i, label);
    }
  }
  int negative = inside_other ? 1 : 0;
  for (std::size_t k = 0; k < g.materials.size(); ++k)
    negative += g.leaves[k]->getValue(i) < 0 ? 1 : 0;
  if (negative == 1) ++counts.one_negative;
  if (negative == 0) ++counts.none_negative;
  if (negative > 1) ++counts.many_negative;
  if (label < 0) ++counts.unlabeled;
}

template <class FieldsT>
PartitionCounts partition_pass(FieldsT& fields) {
  auto groups = leaf_groups(fields);
  const CoordBBox domain = domain_box(fields.lattice);
  const float w = fields.background;
  std::vector<PartitionCounts> per_group(groups.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, groups.size()), [&](const auto& range) {
    auto labels = fields.labels->getConstUnsafeAccessor();
    for (std::size_t gi = range.begin(); gi != range.end(); ++gi) {
      auto& g = groups[gi];
      for (openvdb::Index i = 0; i < FloatLeaf::SIZE; ++i) {
        const Coord c = FloatLeaf::offsetToLocalCoord(i) + g.origin;
        if (!domain.isInside(c)) continue;
        const MaterialId previous = g.labels ? g.labels->getValue(i) : labels.getValue(c);
        partition_voxel(g, i, previous, w, per_group[gi]);
      }
    }
  });
  PartitionCounts total;
  for (const PartitionCounts& c : per_group) {
    total.band_voxels += c.band_voxels;
    total.one_negative += c.one_negative;
    total.none_negative += c.none_negative;
    total.many_negative += c.many_negative;
    total.unlabeled += c.unlabeled;
  }
  return total;
}

}  // namespace

void mirror_ghosts(openvdb::FloatGrid& phi, const VoxelLattice& lattice) {
  trim_beyond_shell(phi, lattice);
  const CoordBBox shell = grown_box(lattice, ghost_layers);
  const CoordBBox domain = domain_box(lattice);
  const auto first = [](int s) { return s & ~(leaf_dim - 1); };
  auto acc = phi.getAccessor();
  for (int z = first(shell.min().z()); z <= shell.max().z(); z += leaf_dim)
    for (int y = first(shell.min().y()); y <= shell.max().y(); y += leaf_dim)
      for (int x = first(shell.min().x()); x <= shell.max().x(); x += leaf_dim) {
        CoordBBox block(Coord(x, y, z), Coord(x, y, z).offsetBy(leaf_dim - 1));
        if (domain.isInside(block)) continue;
        block.intersect(shell);
        if (block_mirrors_tiles(acc, block, lattice)) continue;
        for_each_outside(block, lattice, [&](const Coord& u) {
          const Coord s = mirrored(u, lattice);
          if (acc.isValueOn(s)) {
            acc.setValueOn(u, acc.getValue(s));
          } else {
            acc.setValueOff(u, acc.getValue(s));
          }
        });
      }
}

Fields initial_fields(const Seed& seed, const VoxelLattice& lattice, int materials, int half_width,
                      const RunControl& control) {
  Fields fields;
  fields.lattice = lattice;
  fields.background = float(half_width);
  fields.labels = seed_labels(seed, lattice);
  const std::vector<openvdb::MaskGrid::Ptr> masks =
      material_masks(*fields.labels, lattice, materials, ghost_layers + half_width);
  control.check();
  fields.phi.resize(materials);
  for (int m = 0; m < materials; ++m) {
    if (masks[m]->tree().empty()) {
      fields.phi[m] = openvdb::FloatGrid::create(fields.background);
    } else {
      FlagInterrupter interrupter(control);
      fields.phi[m] =
          openvdb::tools::topologyToLevelSet(*masks[m], half_width, /*closingSteps=*/0,
                                             /*dilation=*/0, /*smoothingSteps=*/0, &interrupter);
    }
    fields.phi[m]->setGridClass(openvdb::GRID_LEVEL_SET);
    mirror_ghosts(*fields.phi[m], lattice);
    control.check();
  }
  project_to_partition(fields);
  for (auto& phi : fields.phi) mirror_ghosts(*phi, lattice);
  return fields;
}

Fields deep_copy(const Fields& fields) {
  Fields copy = fields;
  for (auto& phi : copy.phi) phi = phi->deepCopy();
  copy.labels = fields.labels->deepCopy();
  return copy;
}

PartitionCounts project_to_partition(Fields& fields) {
  const PartitionCounts counts = partition_pass(fields);
  openvdb::tools::prune(fields.labels->tree());
  return counts;
}

PartitionCounts partition_counts(const Fields& fields) { return partition_pass(fields); }

std::vector<CellIndex> active_cells(const Fields& fields) {
  const VoxelLattice& lattice = fields.lattice;
  const Grid& grid = lattice.grid;
  const CellCoord cells = grid.cells();
  const CoordBBox domain = domain_box(lattice);
  const int r = lattice.resolution;
  const int rz = lattice.dimension() == 3 ? r : 1;
  std::vector<std::uint8_t> flag(grid.cell_count(), 0);
  const auto mark = [&](CoordBBox box) {
    box.expand(1);
    box.intersect(domain);
    if (box.empty()) return;
    const CellCoord lo{box.min().x() / r, box.min().y() / r, box.min().z() / rz};
    const CellCoord hi{box.max().x() / r, box.max().y() / r, box.max().z() / rz};
    for (int k = lo[2]; k <= std::min(hi[2], cells[2] - 1); ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i) flag[grid.index({i, j, k})] = 1;
  };
  for (const auto& phi : fields.phi)
    for (auto leaf = phi->tree().cbeginLeaf(); leaf; ++leaf) mark(leaf->getNodeBoundingBox());
  for (auto leaf = fields.labels->tree().cbeginLeaf(); leaf; ++leaf)
    mark(leaf->getNodeBoundingBox());
  std::vector<CellIndex> active;
  for (CellIndex c = 0; c < grid.cell_count(); ++c)
    if (flag[c]) active.push_back(c);
  return active;
}

MaterialId uniform_label(const Fields& fields, CellIndex cell) {
  const CellCoord c = fields.lattice.grid.coord(cell);
  const int r = fields.lattice.resolution;
  return fields.labels->tree().getValue(Coord(c[0] * r, c[1] * r, c[2] * r));
}

}  // namespace vamir::levelset::detail
