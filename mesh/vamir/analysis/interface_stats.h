#pragma once
// Statistics of a multi-material interface mesh: what users compute from interfaces
// (docs/ARCHITECTURE.md, "Its users") — interface area and connectivity per material pair,
// enclosed volume per material, discrete mean and Gaussian curvature of each interface, and the
// mesh's element quality.
//
// Curvature (3D), on each material pair's interface surface alone (the faces between materials a
// and b; domain-boundary faces never belong to one), at every vertex where that surface is a
// closed fan (its edges there are each shared by exactly two of the pair's faces; vertices on
// junction curves and on the domain boundary are skipped):
//  - mean curvature from the cotangent Laplacian of the positions (the mean curvature normal of
//    Meyer, Desbrun, Schroeder and Barr 2003), with the mixed Voronoi area of the vertex:
//    H = -<L x, n> / 2, L x = (1 / 2A) sum_j (cot alpha_ij + cot beta_ij) (x_j - x_i), n the
//    area-weighted vertex normal pointing from a to b (a < b);
//  - Gaussian curvature from the angle deficit: K = (2 pi - sum of the corner angles) / A.
// In 2D the interface is a set of curves; the curvature at a vertex joining two of the pair's
// segments is that of the circle through the vertex and its two neighbours (exact on a regular
// polygon inscribed in a circle), signed as H. Signs: a ball of material a inside material b has
// H = 1 / r > 0 and K = 1 / r^2; seen from b (b inside a) H is negative. A distribution's mean is
// the area-weighted mean over the sampled vertices (their mixed areas; in 2D half their two
// segments' lengths), which approximates the integral over the surface divided by its area;
// its quantiles and histogram count vertices unweighted.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "vamir/reconstruction.h"

namespace vamir::analysis {

/// The quantile levels every Distribution reports.
inline constexpr std::array<double, 5> distribution_levels = {0.05, 0.25, 0.5, 0.75, 0.95};

struct Histogram {
  double lo = 0, hi = 0;             ///< the bins split [lo, hi] evenly
  std::vector<std::int64_t> counts;  ///< values below lo (above hi) fall in the first (last) bin
};

/// A summary of sampled values. All figures are 0 (and the histogram empty) without samples.
struct Distribution {
  std::int64_t count = 0;
  double mean = 0;  ///< weighted as the producing figure states
  double min = 0, max = 0;
  std::array<double, distribution_levels.size()> quantiles{};  ///< at distribution_levels
  Histogram histogram;  ///< bins over the 1st to 99th percentile of the samples
  double median() const { return quantiles[2]; }
};

/// The interface between two materials a < b (both >= 0).
struct InterfacePairStats {
  MaterialId a = 0, b = 0;
  std::int64_t faces = 0;
  double area = 0;  ///< world units; length in 2D
  int components =
      0;  ///< connected pieces of the pair's faces (through shared edges; 2D: vertices)
  Distribution mean_curvature;      ///< 1 / world units; in 2D the curve's curvature
  Distribution gaussian_curvature;  ///< 1 / world units^2; empty in 2D
};

struct MaterialStats {
  MaterialId material = 0;
  double volume = 0;           ///< enclosed volume (area in 2D), world units (region_components)
  double surface_area = 0;     ///< its whole closed boundary, domain-boundary faces included
  double boundary_area = 0;    ///< the part on the domain boundary (faces with the outside)
  int surface_components = 0;  ///< as region_components
  int solid_components = 0;
  std::int64_t open_sides = 0;  ///< 0 when the region is closed
};

struct MeshQuality {
  std::int64_t faces = 0, vertices = 0;
  std::int64_t degenerate_faces = 0;  ///< zero area (3D) or zero length (2D); left out below
  Distribution min_angle;             ///< degrees, smallest corner angle per triangle (3D only)
  Distribution aspect_ratio;  ///< circumradius / (2 inradius) per triangle: 1 equilateral (3D only)
  Distribution edge_length;   ///< world units, each undirected edge (2D: segment) once
  Distribution valence;       ///< distinct neighbouring vertices per vertex used by a face
};

struct InterfaceStats {
  int dimension = 3;
  std::vector<std::string> materials;          ///< names as in the reconstruction (may be empty)
  std::vector<MaterialStats> material_stats;   ///< one per material id 0 .. max id used
  std::vector<InterfacePairStats> interfaces;  ///< pairs with at least one face, by (a, b)
  MeshQuality quality;
};

struct InterfaceStatsOptions {
  int histogram_bins = 20;  ///< bins of every histogram; in [1, 1000]
};

/// The statistics above. Means are all unweighted except the curvature means (see the top).
/// Deterministic for any thread count.
/// \throw UsageError when an option is out of range or the dimension is not 2 or 3.
/// \throw InputError when a face names a point that does not exist or a material below -1.
InterfaceStats interface_stats(const Reconstruction& reconstruction,
                               const InterfaceStatsOptions& options = {});

/// The Distribution of `values` with `weights` (one each, >= 0) for the mean, or an unweighted
/// mean when `weights` is empty. \throw UsageError when the sizes differ or bins is not in [1,
/// 1000].
Distribution distribution(std::vector<double> values, const std::vector<double>& weights = {},
                          int bins = 20);

}  // namespace vamir::analysis
