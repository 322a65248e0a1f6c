#pragma once
// The multi-region level-set evolution: one OpenVDB narrow-band signed distance grid per
// material, started on the Seed's interface and moved so that every cell's material volumes
// approach the given fractions, the regions staying a partition of the domain throughout.
//
// One step (level set for level set, then all of them together):
//  1. speed: every band voxel of material m moves m's front outward by
//     clamp(-alpha K / (2 (dim-1)) - beta R eps(c, m), +-max_step) voxels (levelset_options.h),
//     K the sum of principal curvatures of phi_m there (OpenVDB's CurvatureStencil, times
//     |grad phi|), eps from the volumes measured after the previous step; each voxel reads only
//     the previous state, so the update is the same for any thread count;
//  2. renormalization with OpenVDB's tools, as LevelSetTracker::track (band dilated one voxel,
//     Eikonal iterations, trimmed back to the half-width) but holding the voxels next to the
//     interface, so that renormalizing does not move the interface; then the ghost layers are
//     re-mirrored;
//  3. coupling: the projection of Losasso et al. 2006 over the united band topology (fields.h),
//     which also labels every voxel with its argmin material;
//  4. measure: the exact per-cell volumes of the labelled partition's explicit geometry
//     (partition_geometry.h), the very faces mesh() returns, so the error the evolution drives
//     down is the one the metric (score.h) reports.
// 2D problems run as a one-voxel slab in z whose ghost layers mirror it, so every field is
// z-invariant and the 3D curvature is the curve's.
#include <memory>
#include <string>
#include <vector>

#include "vamir/levelset/levelset_options.h"
#include "vamir/metric/score.h"
#include "vamir/problem.h"
#include "vamir/reconstruction.h"
#include "vamir/strategy/strategy.h"
#include "vamir/topology/seed.h"

namespace vamir::levelset {

/// Partition diagnostics (level sets and labels), counts of domain voxels.
struct PartitionDiagnostics {
  std::int64_t domain_voxels = 0;
  std::int64_t band_voxels = 0;    ///< in the union of the materials' narrow bands
  std::int64_t one_negative = 0;   ///< band voxels where exactly one material's phi is negative
  std::int64_t none_negative = 0;  ///< ... none (vacuum)
  std::int64_t many_negative = 0;  ///< ... several (overlap)
  std::int64_t unlabeled = 0;      ///< band voxels without a material label
  std::vector<std::int64_t> active_voxels;  ///< per material, its grid's active voxel count
};

/// The evolving level sets (state kept across steps).
class LevelSetEvolution {
 public:
  /// Builds the initial level sets from `seed` and measures them; control's flag is checked
  /// after every material's level set and inside the measurement.
  /// \pre problem and seed outlive this object.
  /// \throw UsageError when the seed does not match the problem (grid size, dimension, per-cell
  /// array sizes) or names a material outside it, or an option is out of range (check_options).
  /// \throw Cancelled when control's flag is set.
  LevelSetEvolution(const Problem& problem, const Seed& seed, const LevelSetOptions& options = {},
                    const RunControl& control = {});
  ~LevelSetEvolution();
  LevelSetEvolution(const LevelSetEvolution&) = delete;
  LevelSetEvolution& operator=(const LevelSetEvolution&) = delete;

  /// One step with the given weights (see the header comment), then a new measurement.
  /// control's flag is checked after every material's move and renormalization, after the
  /// coupling and inside the measurement (no stage between two checks takes more than a few
  /// tenths of a second at 64^3); a cancelled step leaves the evolution as it was before it.
  /// \throw Cancelled when control's flag is set.
  void step(double alpha, double beta, const RunControl& control = {});
  /// The paper's E from the measured volumes: mean over mixed cells of max_i |eps(c, i)|.
  double error() const;
  /// The measured volumes in the metric's layout (world units; entries of exactly 0 omitted).
  RegionVolumes volumes() const;
  /// The partition's interface mesh (partition_geometry.h), world units, materials named.
  Reconstruction mesh() const;
  int steps() const;
  /// R, voxels per cell axis.
  int resolution() const;
  PartitionDiagnostics diagnostics() const;
  /// Writes the level sets to `path` (OpenVDB file, written through a temporary file renamed on
  /// success): one openvdb::FloatGrid per material, named after it (or "material<i>" when
  /// unnamed), class level set, holding the domain voxels only (2D: the one-voxel slab). On a
  /// uniform grid the grids carry the world transform (voxel centres at cell corner + (i + 1/2)
  /// h/R) and, when the voxels are cubes, world-unit distances; otherwise index space (voxel units,
  /// identity transform) with the grid's node coordinates left to the reconstruction file.
  /// Metadata: "vamir_voxels_per_cell" (R), "vamir_dimension", "vamir_distance_units"
  /// ("world" or "voxels"), "vamir_material_id".
  /// \throw InputError when the file cannot be written.
  void save(const std::string& path) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

struct LevelSetRun {
  int steps = 0;
  std::vector<TracePoint> trace;  ///< measured E after each step
  double final_alpha = 0, final_beta = 0;
};

/// Steps `evolution` until its E reaches options.tolerance, the weights have been annealed
/// options.max_anneals times, or options.max_steps steps have run (strategy/annealing.h, the
/// explicit strategy's schedule); `control` gets each step's E and may cancel the run.
LevelSetRun run_evolution(LevelSetEvolution& evolution, const LevelSetOptions& options,
                          const RunControl& control = {});

}  // namespace vamir::levelset
