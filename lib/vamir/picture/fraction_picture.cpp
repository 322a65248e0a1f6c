#include "vamir/picture/fraction_picture.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "vamir/error.h"

namespace vamir::inline picture {
namespace {

/// How far the grid lines darken the cells under them.
constexpr double grid_line_strength = 0.22;

void check_range(bool ok, const char* what, double value, const std::string& rule) {
  if (ok) return;
  std::ostringstream msg;
  msg << "fraction picture option " << what << " is " << value << "; the rule is " << rule;
  throw UsageError(msg.str());
}

/// For each pixel along an axis, the cell index at its centre and whether a cell boundary crosses
/// the pixel (a grid line).
struct PixelAxis {
  std::vector<int> cell;
  std::vector<std::uint8_t> line;
};

PixelAxis pixel_axis(const Grid& grid, int axis, int pixels) {
  const double lo = grid.nodes[axis].front(), hi = grid.nodes[axis].back();
  const double per_pixel = (hi - lo) / pixels;
  PixelAxis a{std::vector<int>(std::size_t(pixels)),
              std::vector<std::uint8_t>(std::size_t(pixels), 0)};
  for (int p = 0; p < pixels; ++p) a.cell[p] = grid.locate(axis, lo + (p + 0.5) * per_pixel);
  for (int p = 0; p + 1 < pixels; ++p)
    if (a.cell[p] != a.cell[p + 1]) a.line[p] = 1;
  return a;
}

std::uint8_t to_byte(double v) { return std::uint8_t(std::lround(std::clamp(v, 0.0, 255.0))); }

}  // namespace

Image render_fractions(const Problem& problem, const FractionPictureOptions& options) {
  const Grid& grid = problem.grid;
  const CellCoord n = grid.cells();
  check_range(options.pixels_per_cell >= 1 && options.pixels_per_cell <= 1024, "pixels_per_cell",
              options.pixels_per_cell, "1 to 1024");
  check_range(options.max_side >= 16 && options.max_side <= 16384, "max_side", options.max_side,
              "16 to 16384");
  const int layers = grid.dimension == 3 ? n[2] : 1;
  check_range(options.slice >= -1 && options.slice < layers, "slice", options.slice,
              "-1 (the middle layer) or 0 to " + std::to_string(layers - 1));
  const int layer = options.slice >= 0 ? options.slice : layers / 2;

  const Box box = grid.bounds();
  const double extent_x = box.hi.x - box.lo.x, extent_y = box.hi.y - box.lo.y;
  double scale = options.pixels_per_cell / std::min(extent_x / n[0], extent_y / n[1]);
  scale = std::min(scale, options.max_side / std::max(extent_x, extent_y));
  const int width = std::max(1, int(std::lround(extent_x * scale)));
  const int height = std::max(1, int(std::lround(extent_y * scale)));
  const PixelAxis columns = pixel_axis(grid, 0, width);
  const PixelAxis rows = pixel_axis(grid, 1, height);

  std::vector<Rgb> palette;
  for (MaterialId m = 0; m < problem.material_count(); ++m) palette.push_back(material_color(m));
  Image image;
  image.width = width;
  image.height = height;
  image.pixels.resize(std::size_t(width) * height);
  for (int row = 0; row < height; ++row) {
    const int from_bottom = height - 1 - row;
    for (int col = 0; col < width; ++col) {
      const CellIndex c = grid.index({columns.cell[col], rows.cell[from_bottom], layer});
      double r = 0, g = 0, b = 0;
      for (const MaterialFraction& e : problem.fractions.cell(c)) {
        const Rgb& m = palette[std::size_t(e.material)];
        r += e.fraction * m.r;
        g += e.fraction * m.g;
        b += e.fraction * m.b;
      }
      const bool line =
          options.grid == GridLines::shown && (columns.line[col] || rows.line[from_bottom]);
      const double shade = line ? 1 - grid_line_strength : 1;
      image.pixels[std::size_t(row) * width + col] = {to_byte(r * shade), to_byte(g * shade),
                                                      to_byte(b * shade)};
    }
  }
  return image;
}

}  // namespace vamir::picture
