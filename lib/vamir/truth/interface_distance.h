#pragma once
// How far a reconstruction's interfaces lie from the true surfaces the fractions came from: per
// material pair, the distance from the reconstruction to the truth and back (two-sided
// Hausdorff), which the metric cannot see (a method can match every cell's volume and still place
// the interface wrongly inside the cells).
#include <cstdint>
#include <vector>

#include "vamir/grid.h"
#include "vamir/reconstruction.h"
#include "vamir/truth/truth_surface.h"

namespace vamir::inline truth {

/// The unit of the distances' "cell widths" figures: the grid's extent over its cell count,
/// averaged over its axes (the cell edge of a uniform cubic grid). World units.
double mean_cell_width(const Grid& grid);

struct DistanceOptions {
  /// Samples per cell width along a face: the sample spacing is cell_width / this. At 8 the
  /// figures of a PLIC sphere at 16^3 move by under 1% when it is doubled (tests/truth_test.cpp),
  /// those of the explicit strategy's smoother meshes by less.
  double samples_per_cell = 8;
};

/// Distances in world units over one sample set: the area-weighted mean, the 95th percentile of
/// the area (the distance below which 95% of the surface lies) and the maximum.
struct DistanceFigures {
  double mean = 0;
  double p95 = 0;
  double max = 0;
};

/// The distances of one material pair's interfaces.
struct PairDistance {
  MaterialPair pair;
  double reconstructed_area = 0;  ///< of the reconstruction's faces of the pair (length in 2D)
  double true_area = 0;           ///< of the truth's pieces of the pair
  /// Both sides have the pair; otherwise the figures are 0 and the areas count as unmatched.
  bool matched = false;
  DistanceFigures to_truth;    ///< from the reconstruction's samples to the true surface
  DistanceFigures from_truth;  ///< from the true surface's samples to the reconstruction
  /// Both sample sets pooled: mean and p95 over the two surfaces' area, max the two-sided
  /// Hausdorff distance max(to_truth.max, from_truth.max).
  DistanceFigures two_sided;
  std::int64_t samples = 0;  ///< of both sides
};

struct InterfaceDistance {
  /// The unit of the "cell widths" figures: the grid's extent over its cell count, averaged over
  /// its axes (the cell edge for a uniform cubic grid). World units.
  double cell_width = 0;
  double spacing = 0;               ///< of the samples, world units
  std::vector<PairDistance> pairs;  ///< every pair of either side, ordered by pair
  /// Every matched pair's samples pooled (pair = {-1, -1}); each sample is measured against the
  /// other side's interfaces of its own pair.
  PairDistance all;
  double unmatched_reconstructed_area = 0;  ///< of pairs the truth does not have
  double unmatched_true_area = 0;           ///< of pairs the reconstruction does not have
};

/// The distances between `reconstruction`'s interfaces and `truth`'s, pair by pair. Faces with
/// outside_material on a side (the domain boundary) or the same material on both are not
/// interfaces and are skipped on both sides. Each side is sampled (detail/surface_samples.h) and
/// every sample's distance to the other side's faces of the same pair is exact (a bounding-volume
/// hierarchy over them, detail/face_tree.h; spheres and their pieces in closed form,
/// sphere_distance). Deterministic for any thread count: samples are laid out in face order,
/// their distances computed in parallel into fixed slots and summed in order.
/// \throw UsageError when the dimensions of the grid, reconstruction and truth differ,
///        samples_per_cell is not positive, or a face names a vertex that does not exist.
InterfaceDistance interface_distance(const Grid& grid, const Reconstruction& reconstruction,
                                     const TruthSurface& truth,
                                     const DistanceOptions& options = {});

}  // namespace vamir::inline truth
