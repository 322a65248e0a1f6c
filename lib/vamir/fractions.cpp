#include "vamir/fractions.h"

#include <algorithm>

#include "vamir/limits.h"

namespace vamir {

Fractions Fractions::from_cells(std::vector<std::vector<MaterialFraction>> cells) {
  Fractions f;
  f.offsets_.reserve(cells.size() + 1);
  std::size_t total = 0;
  for (const auto& c : cells) total += c.size();
  f.entries_.reserve(total);
  for (auto& c : cells) {
    std::sort(c.begin(), c.end(), [](auto& a, auto& b) { return a.material < b.material; });
    for (const auto& e : c)
      if (e.fraction != 0) f.entries_.push_back(e);
    f.offsets_.push_back(std::int64_t(f.entries_.size()));
    std::vector<MaterialFraction>().swap(c);
  }
  return f;
}

double Fractions::of(CellIndex c, MaterialId material) const {
  for (const auto& e : cell(c))
    if (e.material == material) return e.fraction;
  return 0;
}

int material_count(std::span<const MaterialFraction> cell) {
  return int(std::count_if(cell.begin(), cell.end(),
                           [](const MaterialFraction& e) { return e.fraction > mixed_threshold; }));
}

bool is_mixed(std::span<const MaterialFraction> cell) { return material_count(cell) > 1; }

MaterialId dominant_material(std::span<const MaterialFraction> cell) {
  MaterialId best = cell.empty() ? 0 : cell[0].material;
  double best_fraction = -1;
  for (const auto& e : cell)
    if (e.fraction > best_fraction) best = e.material, best_fraction = e.fraction;
  return best;
}

}  // namespace vamir
