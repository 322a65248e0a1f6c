#include "vamir/metric/detail/reconstruction_check.h"

#include <algorithm>
#include <string>

#include "vamir/error.h"
#include "vamir/limits.h"

namespace vamir::inline metric::detail {

void check_reconstruction(const Grid& grid, const Reconstruction& r, int material_limit) {
  if (r.dimension != grid.dimension)
    throw UsageError("the reconstruction is " + std::to_string(r.dimension) + "D but the grid is " +
                     std::to_string(grid.dimension) + "D");
  const CellCoord n = grid.cells();
  if (grid.cell_count() > max_cells || std::max({n[0], n[1], n[2]}) > max_cells_per_axis)
    throw UsageError("the grid has more cells than the metric accepts (see limits.h)");
  const int used = r.dimension == 2 ? 2 : 3;
  for (std::size_t f = 0; f < r.faces.size(); ++f) {
    const Face& face = r.faces[f];
    for (int i = 0; i < used; ++i)
      if (face.vertex[i] >= r.points.size())
        throw UsageError("face " + std::to_string(f) + " names vertex " +
                         std::to_string(face.vertex[i]) + " but the reconstruction has " +
                         std::to_string(r.points.size()) + " vertices");
    for (const MaterialId m : {face.front, face.back})
      if (m < outside_material || m >= material_limit)
        throw UsageError("face " + std::to_string(f) + " names material " + std::to_string(m) +
                         "; the rule is -1 (outside) to " + std::to_string(material_limit - 1));
  }
}

}  // namespace vamir::metric::detail
