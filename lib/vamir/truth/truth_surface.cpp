#include "vamir/truth/truth_surface.h"

#include <string>

#include "vamir/error.h"

namespace vamir::inline truth {

TruthSurface solids_truth(std::span<const TruthSolid> solids, MaterialId background) {
  TruthSurface truth;
  truth.dimension = 3;
  for (const TruthSolid& solid : solids) {
    if (solid.mesh == nullptr || solid.mesh->dimension != 3)
      throw UsageError("a truth solid of material " + std::to_string(solid.material) +
                       " has no 3D mesh");
    if (solid.material < 0) throw UsageError("a truth solid names a negative material");
    const auto shift = std::uint32_t(truth.mesh.points.size());
    truth.mesh.points.insert(truth.mesh.points.end(), solid.mesh->points.begin(),
                             solid.mesh->points.end());
    for (const Face& f : solid.mesh->faces)
      truth.mesh.faces.push_back({{f.vertex[0] + shift, f.vertex[1] + shift, f.vertex[2] + shift},
                                  background,
                                  solid.material});
  }
  return truth;
}

}  // namespace vamir::inline truth
