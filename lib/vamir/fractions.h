#pragma once
// Per-cell material volume fractions, stored sparsely so that thousands of materials work.
#include <cstdint>
#include <span>
#include <vector>

#include "vamir/grid.h"

namespace vamir {

using MaterialId = std::int32_t;

struct MaterialFraction {
  MaterialId material = 0;
  double fraction = 0;  ///< in [0, 1]; the fractions of a cell sum to 1
  friend bool operator==(const MaterialFraction&, const MaterialFraction&) = default;
};

/// The fractions of every cell (CSR layout): only nonzero fractions are stored, sorted by
/// material id within each cell.
class Fractions {
 public:
  Fractions() : offsets_{0} {}

  /// From per-cell lists, one per cell in cell-index order (each list is sorted and zeros dropped).
  static Fractions from_cells(std::vector<std::vector<MaterialFraction>> cells);
  /// From a dense layout value(cell, material) for `materials` materials.
  template <class Dense>
  static Fractions from_dense(CellIndex cells, int materials, const Dense& value) {
    Fractions f;
    f.offsets_.reserve(cells + 1);
    for (CellIndex c = 0; c < cells; ++c) {
      for (int m = 0; m < materials; ++m) {
        const double v = value(c, m);
        if (v != 0) f.entries_.push_back({MaterialId(m), v});
      }
      f.offsets_.push_back(std::int64_t(f.entries_.size()));
    }
    return f;
  }

  CellIndex cell_count() const { return CellIndex(offsets_.size()) - 1; }
  std::span<const MaterialFraction> cell(CellIndex c) const {
    return {entries_.data() + offsets_[c], std::size_t(offsets_[c + 1] - offsets_[c])};
  }
  std::span<MaterialFraction> cell(CellIndex c) {
    return {entries_.data() + offsets_[c], std::size_t(offsets_[c + 1] - offsets_[c])};
  }
  /// The fraction of `material` in cell c (0 when absent).
  double of(CellIndex c, MaterialId material) const;

 private:
  std::vector<std::int64_t> offsets_;
  std::vector<MaterialFraction> entries_;
};

/// True when more than one fraction of the cell exceeds mixed_threshold (limits.h).
bool is_mixed(std::span<const MaterialFraction> cell);
/// The material with the largest fraction (lowest id on ties).
MaterialId dominant_material(std::span<const MaterialFraction> cell);
/// Number of fractions above mixed_threshold.
int material_count(std::span<const MaterialFraction> cell);

}  // namespace vamir
