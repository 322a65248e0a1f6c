#pragma once
// An isosurface-like reconstruction after Meredith (2004), as VisIt implements it ("Equi-Z",
// the paper's Figs. 6c, 7b, 8a, 9 and 10): fractions averaged to the grid's nodes, and each cell
// given to whichever material's interpolated fraction is largest. Continuous and watertight,
// but it neither preserves volumes nor keeps features thinner than about a cell (paper 2.1).
#include <vector>

#include "vamir/problem.h"
#include "vamir/reconstruction.h"
#include "vamir/strategy/strategy.h"

namespace vamir::inline baselines {

struct IsosurfaceOptions {
  /// VisIt's iterations: each one reconstructs, measures every cell's reconstructed fractions r
  /// and moves the fractions the nodes are averaged from, a <- clamp(a + damping (v - r), 0, 1)
  /// (v the given fractions, a starting at v); the output is reconstructed from the last a.
  int iterations = 0;
  double damping = 0.4;  ///< VisIt's iteration damping
};

struct IsosurfaceResult {
  Reconstruction reconstruction;
  /// Per iteration, the paper's E of that iteration's reconstruction, from the method's own
  /// piece volumes (for progress; reports use the metric).
  std::vector<TracePoint> trace;
};

/// The isosurface reconstruction of `problem`, world units.
///
/// - Node values: per material, the unweighted mean of the fractions of the 2^dim cells around
///   the node that exist (fewer on the domain boundary), as VisIt averages zones to nodes.
/// - Each cell is split into simplices sharing faces with the neighbouring cells' (3D: the six
///   tetrahedra around the diagonal from the cell's lowest corner to its highest, the Freudenthal
///   decomposition; 2D: the two triangles either side of the same diagonal), the node values
///   interpolated linearly in each. Material i's region in a simplex is where its interpolant is
///   the largest: a convex polytope, found exactly by folding the materials in by ascending id
///   into the upper envelope (each step cuts every piece where the new material exceeds the
///   envelope; ties stay with the lower id). Cells whose node values hold one material only are
///   whole.
/// - Neighbouring simplices compute their common face's points from its vertices alone, in a
///   canonical order, so the partition is continuous and welds bit for bit: faces between
///   different materials are emitted once with both, faces on the domain boundary with
///   outside_material; the output is watertight (no open edges) and a partition (defect at
///   rounding level). Where the envelope ties exactly along a whole simplex face that two
///   simplices resolve differently, the face is emitted from the side whose piece differs, so
///   regions stay closed (possibly with a sheet of zero volume).
/// Deterministic for any thread count. `control` receives the trace as it grows and may cancel it.
/// \throw UsageError when iterations < 0 or damping is not finite and positive.
IsosurfaceResult isosurface(const Problem& problem, const IsosurfaceOptions& options = {},
                            const RunControl& control = {});

/// The isosurface behind the Strategy interface: "isosurface" (no iterations) or
/// "isosurface-iterated" (5 iterations, damping 0.4: VisIt's defaults for its iteration).
/// Ignores the Seed and the evolution parameters.
class IsosurfaceStrategy : public Strategy {
 public:
  IsosurfaceStrategy(std::string name, const IsosurfaceOptions& options);
  std::string name() const override { return name_; }
  StrategyResult evolve(const Problem& problem, const Seed& seed,
                        const RunControl& control = {}) const override;
  ParameterList parameters() const override;

 private:
  std::string name_;
  IsosurfaceOptions options_;
};

/// Adds "isosurface" and "isosurface-iterated" to `registry`.
void register_isosurface_strategies(StrategyRegistry& registry);

}  // namespace vamir::baselines
