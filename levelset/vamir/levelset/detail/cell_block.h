#pragma once
// Internal to the levelset library (includes OpenVDB through fields.h): one cell's neighbourhood
// in the partition of partition_geometry.h, read by the volume integration
// (partition_volumes.cpp) and the mesh extraction (partition_mesh.cpp) alike.
#include <cassert>
#include <cstdint>
#include <utility>
#include <vector>

#include "vamir/levelset/detail/fields.h"

namespace vamir::levelset::detail {

inline VoxelCoord offset(VoxelCoord v, int axis, int by = 1) {
  v[axis] += by;
  return v;
}

inline Vec3 lattice_point(const VoxelCoord& g) {
  return {double(g[0]), double(g[1]), double(g[2])};
}

// The labels of a cell's voxels and of the voxels next to them, and the positions of the cell's
// lattice nodes (computed on first use). Two blocks compute a shared node's position from the
// same data in the same order, so the node gets bit-identical coordinates from either.
class CellBlock {
 public:
  CellBlock(const Fields& fields, CellIndex cell);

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
  using PhiAccessor = openvdb::FloatGrid::ConstUnsafeAccessor;
  using LabelAccessor = openvdb::Int32Grid::ConstUnsafeAccessor;

  std::size_t label_slot(const VoxelCoord& v) const {
    const int x = v[0] - lo_[0] + margin_[0], y = v[1] - lo_[1] + margin_[1],
              z = v[2] - lo_[2] + margin_[2];
    assert(x >= 0 && y >= 0 && z >= 0 && x < label_extent_[0] && y < label_extent_[1] &&
           z < label_extent_[2]);
    return std::size_t(x) + std::size_t(label_extent_[0]) * (y + std::size_t(label_extent_[1]) * z);
  }
  std::size_t node_slot(const VoxelCoord& g) const {
    const int x = g[0] - lo_[0], y = g[1] - lo_[1], z = g[2] - lo_[2];
    assert(x >= 0 && y >= 0 && z >= 0 && x < node_extent_[0] && y < node_extent_[1] &&
           z < node_extent_[2]);
    return std::size_t(x) + std::size_t(node_extent_[0]) * (y + std::size_t(node_extent_[1]) * z);
  }

  // When the block lies in tiles of one label (the label grid is pruned after every
  // projection), the cell is uniform and its labels need not be read one by one.
  bool in_one_tile_label(LabelAccessor& acc);

  void load_labels();

  // The voxels around node g: g - (0 or 1) along each lattice axis (2D: z = 0).
  template <class Visit>
  void for_each_corner_voxel(const VoxelCoord& g, Visit&& visit) const {
    const int nz = dim_ == 3 ? 2 : 1;
    for (int dz = 0; dz < nz; ++dz)
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx)
          visit(VoxelCoord{g[0] - 1 + dx, g[1] - 1 + dy, g[2] - (nz == 2 ? 1 - dz : 0)});
  }

  float phi(MaterialId m, const VoxelCoord& v);

  Vec3 voxel_centre(const VoxelCoord& v) const {
    return {v[0] + 0.5, v[1] + 0.5, dim_ == 3 ? v[2] + 0.5 : 0.0};
  }

  // Where phi_a - phi_b changes sign on the segment between the centres of p (label a) and q
  // (label b), by linear interpolation; the midpoint when the values disagree with the labels.
  // Each edge is shared by the nodes around it, so its parameter is kept once computed.
  Vec3 crossing(const VoxelCoord& p, MaterialId a, int axis, MaterialId b);

  // The surface-net vertex of node g: the mean of the crossings on the edges between its
  // differently labelled domain voxels, with domain-boundary coordinates held.
  Vec3 surface_net_position(const VoxelCoord& g);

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

}  // namespace vamir::levelset::detail
