#pragma once
// The metric (DESIGN: "The metric"): exact per-cell, per-material volumes of a reconstruction's
// closed regions, computed from its faces alone, and the error figures derived from them.
#include <cstdint>
#include <span>
#include <vector>

#include "vamir/fractions.h"
#include "vamir/problem.h"
#include "vamir/reconstruction.h"

namespace vamir {

/// Per cell, the volume (world units; area in 2D) of each material's region inside it, stored
/// sparsely (CSR, sorted by material within a cell; volumes of exactly 0 omitted). Only materials
/// >= 0 are recorded (the outside is not).
class RegionVolumes {
 public:
  CellIndex cell_count() const { return CellIndex(offsets_.size()) - 1; }
  std::span<const MaterialFraction> cell(CellIndex c) const {
    return {entries_.data() + offsets_[c], std::size_t(offsets_[c + 1] - offsets_[c])};
  }
  double of(CellIndex c, MaterialId m) const;

  std::vector<std::int64_t> offsets_{0};
  std::vector<MaterialFraction> entries_;  ///< .fraction holds the volume
};

/// Exact volumes of every material region in every cell of `grid`. Each face adds its signed
/// contribution to the region on its back (outward normal) and subtracts it from its front.
/// Deterministic for any thread count.
RegionVolumes region_volumes(const Grid& grid, const Reconstruction& reconstruction);

struct MaterialVolume {
  double reconstructed = 0;  ///< world units
  double given = 0;
};

/// The figures the metric reports. eps(c, i) = reconstructed - given fraction of material i in c.
struct Score {
  double e_mixed = 0;           ///< the paper's E: mean over mixed cells of max_i |eps(c, i)|
  double e_max = 0;             ///< max over all cells of max_i |eps(c, i)|
  double e_all = 0;             ///< mean over all cells of max_i |eps(c, i)|
  double partition_defect = 0;  ///< max over cells of |sum_i reconstructed fraction - 1|
  std::int64_t open_edges = 0;  ///< edges (3D) or endpoints (2D) where a region is not closed
  double crack_measure = 0;     ///< total length (3D) of open edges; count of open endpoints (2D)
  CellIndex mixed_cells = 0;
  std::int64_t faces = 0;
  std::int64_t vertices = 0;
  std::vector<MaterialVolume> materials;  ///< indexed by material id
  std::vector<double> cell_error;         ///< max_i |eps(c, i)| per cell, for pseudocolor
};

/// Scores `reconstruction` against `problem`'s fractions, from the faces alone.
/// \throw UsageError when the reconstruction's dimension differs from the grid's or a face names a
/// material outside the problem.
Score score(const Problem& problem, const Reconstruction& reconstruction);

/// Per-cell max_i |eps(c, i)| and the summary figures from already computed volumes.
Score score(const Problem& problem, const Reconstruction& reconstruction, const RegionVolumes& volumes);

/// Smoothness: the mean angle (radians) between the normals of faces sharing an edge (3D) or a
/// vertex (2D) and separating the same two materials, oriented consistently. 0 for a plane.
double mean_normal_angle(const Reconstruction& reconstruction);

}  // namespace vamir
