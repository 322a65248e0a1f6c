#include "vamir/levelset/detail/cell_block.h"

#include <algorithm>

namespace vamir::levelset::detail {

using openvdb::Coord;

CellBlock::CellBlock(const Fields& fields, CellIndex cell)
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

bool CellBlock::in_one_tile_label(LabelAccessor& acc) {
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

void CellBlock::load_labels() {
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
        const VoxelCoord v{lo_[0] + x - margin_[0], lo_[1] + y - margin_[1],
                           lo_[2] + z - margin_[2]};
        if (!lattice_.contains(v)) continue;
        const MaterialId l = acc.getValue(coord(v));
        labels_[std::size_t(x) +
                std::size_t(label_extent_[0]) * (y + std::size_t(label_extent_[1]) * z)] = l;
        uniform_ = uniform_ && (first_ < 0 || l == first_);
        if (first_ < 0) first_ = l;
      }
}

float CellBlock::phi(MaterialId m, const VoxelCoord& v) {
  for (auto& [material, acc] : accessors_)
    if (material == m) return acc.getValue(coord(v));
  accessors_.emplace_back(m, fields_.phi[m]->getConstUnsafeAccessor());
  return accessors_.back().second.getValue(coord(v));
}

Vec3 CellBlock::crossing(const VoxelCoord& p, MaterialId a, int axis, MaterialId b) {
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

Vec3 CellBlock::surface_net_position(const VoxelCoord& g) {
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

}  // namespace vamir::levelset::detail
