#pragma once
// Small synthetic problems and subcell flood fills shared by the topology tests.
#include <functional>
#include <string>
#include <vector>

#include "vamir/problem.h"
#include "vamir/topology/seed.h"

namespace vamir::testing {

/// The unit square or cube in n cells per axis; each cell's fractions are those of
/// samples^dim regularly placed points classified by `material_at` (a point in world units).
inline Problem sampled_problem(int dimension, int n, int materials,
                               const std::function<MaterialId(const Vec3&)>& material_at,
                               int samples = 8) {
  Problem p;
  p.grid = make_uniform_grid(dimension, {n, n, n}, {0, 0, 0}, {1.0 / n, 1.0 / n, 1.0 / n});
  for (int m = 0; m < materials; ++m) p.materials.push_back("m" + std::to_string(m));
  const int nz = dimension == 3 ? n : 1, sz = dimension == 3 ? samples : 1;
  const double per_cell = double(samples) * samples * sz;
  std::vector<std::vector<MaterialFraction>> cells;
  std::vector<int> hits(materials);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        std::fill(hits.begin(), hits.end(), 0);
        for (int c = 0; c < sz; ++c)
          for (int b = 0; b < samples; ++b)
            for (int a = 0; a < samples; ++a) {
              const Vec3 x{(i + (a + 0.5) / samples) / n, (j + (b + 0.5) / samples) / n,
                           dimension == 3 ? (k + (c + 0.5) / samples) / n : 0.0};
              ++hits[material_at(x)];
            }
        std::vector<MaterialFraction> cell;
        for (int m = 0; m < materials; ++m)
          if (hits[m] > 0) cell.push_back({m, hits[m] / per_cell});
        cells.push_back(std::move(cell));
      }
  p.fractions = Fractions::from_cells(std::move(cells));
  return p;
}

/// A Seed whose mixed cells are all left to the discretized boundary method, subcells unset.
/// A 2D problem of 3 x 3 unit cells with materials "a" (0) and "b" (1), cells in index order
/// (x fastest).
inline Problem three_by_three(const std::vector<std::vector<MaterialFraction>>& cells) {
  Problem p;
  p.grid = make_uniform_grid(2, {3, 3, 1}, {0, 0, 0}, {1, 1, 1});
  p.materials = {"a", "b"};
  p.fractions = Fractions::from_cells(cells);
  return p;
}

inline Seed all_discrete_seed(const Problem& problem, int subdivisions) {
  Seed s;
  s.grid = problem.grid;
  s.subdivisions = subdivisions;
  const CellIndex n = problem.grid.cell_count();
  s.cell_material.assign(n, -1);
  s.subcell_offset.assign(n, -1);
  s.stage.assign(n, SeedStage::pure);
  std::int64_t next = 0;
  for (CellIndex c = 0; c < n; ++c) {
    const auto cell = problem.fractions.cell(c);
    if (!is_mixed(cell)) {
      s.cell_material[c] = dominant_material(cell);
      continue;
    }
    s.stage[c] = SeedStage::discrete;
    s.subcell_offset[c] = next;
    next += s.subcells_per_cell();
  }
  s.subcell_labels.assign(next, -1);
  return s;
}

/// The seed's labels on the global subcell grid (D * cells per axis), x fastest.
struct SubcellImage {
  CellCoord size{};
  std::vector<MaterialId> label;
};

inline SubcellImage subcell_image(const Seed& seed) {
  const int d = seed.subdivisions;
  const CellCoord n = seed.grid.cells();
  SubcellImage image;
  image.size = {n[0] * d, n[1] * d, seed.grid.dimension == 3 ? n[2] * d : 1};
  image.label.resize(std::size_t(image.size[0]) * image.size[1] * image.size[2]);
  for (int z = 0; z < image.size[2]; ++z)
    for (int y = 0; y < image.size[1]; ++y)
      for (int x = 0; x < image.size[0]; ++x) {
        const CellIndex c = seed.grid.index({x / d, y / d, seed.grid.dimension == 3 ? z / d : 0});
        image.label[x + std::size_t(image.size[0]) * (y + std::size_t(image.size[1]) * z)] =
            seed.label(c, x % d, y % d, seed.grid.dimension == 3 ? z % d : 0);
      }
  return image;
}

/// Face-connected components of the subcells labeled `material`.
inline int components(const SubcellImage& image, MaterialId material) {
  const std::int64_t total = std::int64_t(image.label.size());
  const std::int64_t stride[3] = {1, image.size[0], std::int64_t(image.size[0]) * image.size[1]};
  std::vector<char> seen(total, 0);
  std::vector<std::int64_t> stack;
  int count = 0;
  for (std::int64_t start = 0; start < total; ++start) {
    if (seen[start] || image.label[start] != material) continue;
    ++count;
    seen[start] = 1;
    stack.assign(1, start);
    while (!stack.empty()) {
      const std::int64_t s = stack.back();
      stack.pop_back();
      const std::int64_t coord[3] = {s % image.size[0], (s / image.size[0]) % image.size[1],
                                     s / stride[2]};
      for (int axis = 0; axis < 3; ++axis)
        for (int step : {-1, 1}) {
          const std::int64_t c = coord[axis] + step;
          if (c < 0 || c >= image.size[axis]) continue;
          const std::int64_t t = s + step * stride[axis];
          if (!seen[t] && image.label[t] == material) seen[t] = 1, stack.push_back(t);
        }
    }
  }
  return count;
}

}  // namespace vamir::testing
