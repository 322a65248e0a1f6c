#pragma once
// PLIC after Youngs (1982), the simulation method of the paper's section 2.1 (its Fig. 7a): in
// every mixed cell one plane per material, normal to the material's fraction gradient and placed so
// the cut volume equals the fraction exactly; three or more materials by onion-skin peeling. It
// preserves every fraction but is discontinuous across cells, so besides the metric (score.h) it
// is measured by its crack, metric/interface_mismatch.h.
#include "vamir/problem.h"
#include "vamir/reconstruction.h"
#include "vamir/strategy/strategy.h"

namespace vamir::inline baselines {

struct PlicOptions {
  /// The plane's root find stops when |cut volume - fraction * cell volume| is at most this many
  /// cell volumes.
  double volume_tolerance = 1e-13;
};

/// Youngs' PLIC reconstruction of `problem`, world units.
///
/// - Normals (Youngs): the gradient of material m's fraction at each corner of the cell from the
///   2^dim cells around that corner (differences of their means across the corner, divided by
///   the distance between cell centres, so non-uniform spacing is handled; outside the domain a
///   cell is mirrored: the nearest cell's value at the mirrored centre), averaged over the cell's
///   corners: the 3x3 (3x3x3) stencil with weights 1-2-1 on uniform grids. The plane's normal is
///   minus that gradient (pointing out of the material); a zero gradient cuts along +x.
/// - Onion skin, in ascending material id: the cell box is cut for its lowest material present,
///   the remaining polytope for the next, and so on; the last material present takes the rest.
///   Each plane is positioned by a safeguarded Newton iteration on the exact clipped volume (its
///   derivative is the cut's area) to options.volume_tolerance.
/// - Every cell with more than one nonzero fraction is cut (also below mixed_threshold), so the
///   volumes are exact everywhere; a cell of one material is pure.
/// - Output: each cut cell's pieces are closed polyhedra (polygons in 2D) of their own. Faces
///   between two pieces of the cell are emitted once with both materials; faces on the cell's
///   boundary with front = outside_material, since the neighbour's pieces do not match them. Pure
///   cells are merged: a face between two pure cells of the same material is omitted, between
///   pure cells of different materials it is emitted once with both, and towards a cut cell or
///   the domain boundary with front = outside_material. 3D faces are triangles (polygons
///   fanned), 2D faces segments.
/// Every cell's region volumes therefore equal its fractions to the tolerance and rounding; the
/// metric's open edges are 0. Deterministic for any thread count.
/// \throw UsageError when volume_tolerance is not positive.
Reconstruction plic(const Problem& problem, const PlicOptions& options = {});

/// PLIC behind the Strategy interface, "plic". Ignores the Seed and every evolution parameter.
class PlicStrategy : public Strategy {
 public:
  std::string name() const override { return "plic"; }
  StrategyResult evolve(const Problem& problem, const Seed& seed,
                        const RunControl& control = {}) const override;
  ParameterList parameters() const override;

 private:
  PlicOptions options_;
};

/// Adds "plic" to `registry`.
void register_plic_strategy(StrategyRegistry& registry);

}  // namespace vamir::baselines
