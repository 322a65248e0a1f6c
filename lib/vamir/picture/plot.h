#pragma once
// Line plots of convergence traces (error per sweep): axes with ticks and labels, a log or linear
// y axis, one curve per series; text drawn with FreeType.
#include <string>
#include <vector>

#include "vamir/picture/picture.h"

namespace vamir::inline picture {

/// The font the plots use unless told otherwise (Debian package fonts-dejavu-core).
inline constexpr const char* default_plot_font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;  ///< the same length
};

enum class AxisScale { linear, log };

struct PlotOptions {
  int width = 900;   ///< pixels; in [200, 8192]
  int height = 560;  ///< pixels; in [150, 8192]
  AxisScale y_scale = AxisScale::log;
  std::string title;
  std::string x_label = "sweep";
  std::string y_label = "error";
  std::string font_file = default_plot_font;
  int font_pixels = 15;  ///< text height; in [6, 200]
};

/// Draws every series as a polyline in its categorical colour (material_color of its index),
/// with a legend when there is more than one. The axes span the data: on a log axis from the
/// decade below the smallest positive value to the decade above the largest, ticks at decades
/// (and at 2 and 5 when the span is under two decades); on a linear axis (x always) from the
/// 1-2-5 step at or below the smallest value to the one at or above the largest.
/// Points that are not finite, and on a log axis points with y <= 0, are left out (the curve
/// breaks there).
/// \throw UsageError when an option is out of range, a series' x and y differ in length, or no
/// point can be drawn (none at all, or, on a log axis, none with y > 0).
/// \throw InputError when the font file cannot be read.
Image plot_series(const std::vector<PlotSeries>& series, const PlotOptions& options = {});

/// Reads a convergence trace: CSV with a header line naming the columns, the first column the
/// x values (e.g. `sweep`) and every further column a series named by its header (e.g.
/// `estimated_error`, as `vamir reconstruct --trace` writes, or `error`). Blank lines are skipped.
/// \throw InputError naming the file and the line when it cannot be read, has no header or no
/// second column, a row with another number of fields than the header, or a field that is not a
/// number.
std::vector<PlotSeries> read_trace(const std::string& path);

}  // namespace vamir::picture
