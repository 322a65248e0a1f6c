#pragma once
// The metric (docs/ARCHITECTURE.md, "The metric"): exact per-cell, per-material volumes of a
// reconstruction's closed regions, computed from its faces alone, and the errors derived from them.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "vamir/fractions.h"
#include "vamir/problem.h"
#include "vamir/reconstruction.h"

namespace vamir::inline metric {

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
///
/// Method: the divergence theorem with prisms projected along the last grid axis (z in 3D, y in
/// 2D) onto the grid's bottom plane. Each face's projection is clipped to the column footprints;
/// in the layers the face passes through the linear height is integrated exactly over the clipped
/// polygon (segment), and the layers wholly beneath it get its signed projected area times their
/// width, accumulated per column and swept down once. Cost: linear in the face-cell crossings
/// plus the output size.
///
/// Faces may extend beyond the grid: the parts outside the grid's footprint are dropped, the parts
/// above its top fill the layers beneath them and the parts below its bottom reach no cell, so a
/// closed region that leaves the domain still gets its exact volume in every cell. A region that
/// is not closed (see Score::open_edges) gets the volume of its faces' prisms, i.e. a crack leaks
/// down its column. Volumes are exact to rounding: a cell a region does not reach may carry a
/// volume of a few ulps of the cell volume where the region's faces above it do not cancel
/// bit for bit.
/// \throw UsageError when the reconstruction's dimension differs from the grid's, a face names a
/// vertex that does not exist or a material below -1 or at or above max_materials, or the grid
/// exceeds the size limits of limits.h.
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
  /// Undirected edges (3D) or vertices (2D), matched by vertex index, where for some material the
  /// uses by its faces oriented outward (as given for the back material, reversed for the front)
  /// do not cancel; 0 when every region is closed.
  std::int64_t open_edges = 0;
  double crack_measure = 0;  ///< total length (3D) of open edges; count of open endpoints (2D)
  CellIndex mixed_cells = 0;
  std::int64_t faces = 0;
  std::int64_t vertices = 0;              ///< points of the reconstruction
  std::vector<MaterialVolume> materials;  ///< indexed by material id
  std::vector<double> cell_error;         ///< max_i |eps(c, i)| per cell, for pseudocolor
};

/// Scores `reconstruction` against `problem`'s fractions, from the faces alone.
/// \throw UsageError when the reconstruction's dimension differs from the grid's or a face names a
/// material outside the problem.
Score score(const Problem& problem, const Reconstruction& reconstruction);

/// Per-cell max_i |eps(c, i)| and the summary figures from already computed volumes.
/// Mixed cells are those of the given fractions (vamir::is_mixed). Sums are compensated and run
/// in a fixed order, so the figures do not depend on the thread count.
/// \throw UsageError as above, or when `volumes` or the fractions do not have the grid's cells.
Score score(const Problem& problem, const Reconstruction& reconstruction,
            const RegionVolumes& volumes);

/// The first edge (3D; in 2D the vertex, given twice) where some region of `reconstruction` is
/// not closed, as counted in Score::open_edges: an edge of a hole, or of a face oriented against
/// its neighbours (its uses then add up instead of cancelling). Edges are ordered by their lower,
/// then their higher vertex index; nullopt when every region is closed.
/// \throw UsageError when a face names a vertex that does not exist.
std::optional<std::array<std::uint32_t, 2>> first_open_edge(const Reconstruction& reconstruction);

/// Smoothness: the mean angle (radians) between the normals of faces sharing an edge (3D) or a
/// vertex (2D) and separating the same two materials, oriented consistently (towards the higher
/// material id). Every two such faces at an edge (vertex) make one sample; degenerate faces and
/// faces with the same material on both sides are skipped. 0 for a plane or without samples.
/// \throw UsageError when a face names a vertex that does not exist.
double mean_normal_angle(const Reconstruction& reconstruction);

}  // namespace vamir::inline metric
