#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <utility>

#include "vamir/geometry/clip.h"
#include "vamir/levelset/detail/cell_block.h"
#include "vamir/levelset/detail/partition_geometry.h"

// The exact per-cell volumes of the partition's regions (partition_geometry.h: cell_volumes).

namespace vamir::levelset::detail {
namespace {

struct Contribution {
  CellIndex cell;
  MaterialId material;
  double volume;
};

struct CellIntegral {
  std::vector<MaterialFraction> own;  // .fraction: volume inside the cell itself
  std::vector<Contribution> foreign;  // parts of the cell's voxels lying in neighbouring cells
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
    static constexpr int order[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1},
                                        {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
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

}  // namespace

CellVolumeTable cell_volumes(const Fields& fields, const std::vector<CellIndex>& active,
                             const RunControl& control) {
  std::vector<CellIntegral> integrals(active.size());
  // Blocks of at most cells_per_block cells (tens of milliseconds), each skipped once the run is
  // cancelled, so that a cancelled measurement ends within a block per thread.
  constexpr std::size_t cells_per_block = 256;
  const auto cancelled = [&] {
    return control.cancel && control.cancel->load(std::memory_order_relaxed);
  };
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, active.size(), cells_per_block),
      [&](const tbb::blocked_range<std::size_t>& range) {
        if (cancelled()) return;
        for (std::size_t i = range.begin(); i != range.end(); ++i)
          integrals[i] = CellIntegrator(fields, active[i]).run();
      },
      tbb::simple_partitioner());
  control.check();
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
    std::sort(s.begin(), s.end(),
              [](const auto& x, const auto& y) { return x.material < y.material; });
    table.entries.insert(table.entries.end(), s.begin(), s.end());
    table.offsets.push_back(std::int64_t(table.entries.size()));
  }
  return table;
}

}  // namespace vamir::levelset::detail
