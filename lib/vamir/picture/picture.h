#pragma once
// 2D pictures of reconstructions, in the manner of the paper's Fig. 6 (section 6): every material's
// region filled with its own colour, the interfaces drawn as dark lines over a faint cell grid, and
// optionally the per-cell error shown as a blue-to-red pseudocolor (as in Figs. 7 and 8).
#include <cstdint>
#include <string>
#include <vector>

#include "vamir/fractions.h"
#include "vamir/problem.h"
#include "vamir/reconstruction.h"

namespace vamir::inline picture {

/// How the regions are filled.
enum class PictureColoring {
  materials,   ///< each material in its categorical colour (material_color)
  cell_error,  ///< every cell mixed in the problem or with an error above mixed_threshold in its
               ///< error colour (error_color), the other cells light grey; materials are told
               ///< apart by the interface lines alone, so no material colour reads as an error
};

/// Whether the faint lines along the grid's cell boundaries are drawn.
enum class GridLines { shown, hidden };

struct PictureOptions {
  int pixels_per_cell = 24;  ///< pixels along the shorter mean cell side; in [1, 1024]
  int max_side = 2048;    ///< the longest image side is capped to this many pixels; in [1, 16384]
  int supersampling = 4;  ///< fill samples per pixel along each axis (anti-aliasing); in [1, 16]
  PictureColoring coloring = PictureColoring::materials;
  GridLines grid = GridLines::shown;
  double line_width_px = 2;  ///< interface line width in pixels; 0 draws none; in [0, 64]
  double error_max = 0;      ///< error at the red end of the colour map; 0 = the largest cell error
};

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

/// An 8-bit RGB picture. Row 0 is the top of the domain (largest y), column 0 its left (smallest
/// x): the picture is never mirrored, whatever the image convention.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<Rgb> pixels;  ///< row-major, width * height
  /// Pixels where some fill sample lies in no material region or in several (a region that is not
  /// closed, or regions that overlap); those samples show defect_color.
  std::int64_t defect_pixels = 0;

  const Rgb& at(int column, int row) const { return pixels[std::size_t(row) * width + column]; }
};

/// The categorical colour of material m >= 0: Tableau 10 for the first ten, then colours derived
/// from a hash of m (never close to defect_color).
Rgb material_color(MaterialId m);
/// The colour of fill samples that belong to no region or to several.
inline constexpr Rgb defect_color{255, 0, 255};
/// The colour of the interface lines.
inline constexpr Rgb line_color{25, 25, 25};
/// The blue-to-red pseudocolor of t in [0, 1] (clamped): blue, cyan, green, yellow, red.
Rgb error_color(double t);

/// Renders a 2D reconstruction over the domain of `problem`'s grid. Each pixel's fill is the mean
/// of supersampling^2 samples; a sample's material is the one whose region contains it, found by
/// the winding of the faces crossing its row (front side = the normal (q.y - p.y, p.x - q.x) of a
/// segment p -> q). Grid lines are 1 pixel wide; interface lines are drawn for faces between two
/// distinct materials >= 0 (not along the domain boundary, not for faces with the same material
/// on both sides). `cell_error` (one value per cell, e.g. Score::cell_error) is read only for
/// PictureColoring::cell_error. Deterministic for any thread count.
/// \throw UsageError when the grid or the reconstruction is not 2D, an option is out of range, or
/// cell_error colouring is asked without one finite, non-negative error per cell.
/// \throw InputError when a face names a point or a material (other than outside_material) that
/// does not exist, or a point is not finite.
Image render_2d(const Problem& problem, const Reconstruction& reconstruction,
                const PictureOptions& options = {},
                const std::vector<double>* cell_error = nullptr);

/// Writes `image` as an 8-bit RGB PNG file, atomically (write_atomically).
/// \throw InputError when the image cannot be encoded or the file cannot be written.
void write_png(const Image& image, const std::string& path);

/// render_2d, then write_png. Returns the number of defect pixels (0 for a valid reconstruction).
std::int64_t write_picture_2d(const Problem& problem, const Reconstruction& reconstruction,
                              const std::string& path, const PictureOptions& options = {},
                              const std::vector<double>* cell_error = nullptr);

}  // namespace vamir::picture
