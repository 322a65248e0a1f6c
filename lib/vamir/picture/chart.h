#pragma once
// The comparison's pictures: the paper's Table 2 as a log-scale bar chart of E per method, and
// pictures of several methods side by side, each under its name (Fig. 6); text drawn with
// FreeType.
#include <string>
#include <utility>
#include <vector>

#include "vamir/picture/picture.h"

namespace vamir::inline picture {

struct ChartBar {
  std::string label;
  double value = 0;  ///< > 0 to be drawn on the log axis; otherwise the slot shows "0"
};

struct ChartOptions {
  int width = 900;   ///< pixels; in [200, 8192]
  int height = 560;  ///< pixels; in [150, 8192]
  std::string title;
  std::string y_label;
  /// Tick labels are value * tick_scale followed by tick_suffix (e.g. 100 and "%").
  double tick_scale = 100;
  std::string tick_suffix = "%";
  std::string font_file = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  int font_pixels = 15;  ///< text height; in [6, 200]
};

/// A bar per entry in its categorical colour (material_color of its index), on a log axis from
/// the decade below the smallest positive value to the decade above the largest, with a grid
/// line at every decade (labeled at every one, or at every k-th so about 8 labels show), the
/// value over each bar and the label under it.
/// \throw UsageError when there is no bar, an option is out of range, or no value is positive.
/// \throw InputError when the font file cannot be read.
Image log_bar_chart(const std::vector<ChartBar>& bars, const ChartOptions& options = {});

/// The images left to right on white, 8 pixels apart, each with its label centred above it
/// (font_file and font_pixels of `options`; the other fields are not used).
/// \throw UsageError when there is no image. \throw InputError when the font cannot be read.
Image labelled_strip(const std::vector<std::pair<std::string, Image>>& images,
                     const ChartOptions& options = {});

}  // namespace vamir::picture
