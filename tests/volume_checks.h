#pragma once
// The active interface's bookkeeping volumes against the metric's exact volumes of its mesh.
#include <algorithm>
#include <cmath>

#include "vamir/mesh/active_interface.h"
#include "vamir/metric/score.h"

namespace vamir::testing {

/// max over cells and materials of |kept - exact| / cell volume.
inline double largest_volume_difference(const Problem& problem,
                                        const mesh::ActiveInterface& interface) {
  const RegionVolumes exact = region_volumes(problem.grid, interface.mesh());
  const RegionVolumes kept = interface.volumes();
  double worst = 0;
  for (CellIndex c = 0; c < problem.grid.cell_count(); ++c) {
    const double v = problem.grid.cell_volume(c);
    for (MaterialId m = 0; m < problem.material_count(); ++m)
      worst = std::max(worst, std::abs(exact.of(c, m) - kept.of(c, m)) / v);
  }
  return worst;
}

}  // namespace vamir::testing
