#include "vamir/picture/chart.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "vamir/error.h"

namespace vamir::inline picture {
namespace {

constexpr Rgb white{255, 255, 255};
constexpr Rgb ink{30, 30, 30};
constexpr Rgb grid_grey{215, 215, 215};

Image blank(int width, int height) {
  Image image;
  image.width = width;
  image.height = height;
  image.pixels.assign(std::size_t(width) * height, white);
  return image;
}

void blend(Image& image, int x, int y, Rgb colour, double alpha) {
  if (x < 0 || y < 0 || x >= image.width || y >= image.height || alpha <= 0) return;
  Rgb& p = image.pixels[std::size_t(y) * image.width + x];
  const auto mix = [&](std::uint8_t a, std::uint8_t b) {
    return std::uint8_t(std::lround(a + (b - a) * std::min(alpha, 1.0)));
  };
  p = {mix(p.r, colour.r), mix(p.g, colour.g), mix(p.b, colour.b)};
}

void fill(Image& image, int x0, int y0, int x1, int y1, Rgb colour) {
  for (int y = std::max(0, y0); y < std::min(image.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(image.width, x1); ++x)
      image.pixels[std::size_t(y) * image.width + x] = colour;
}

/// A FreeType face at one pixel size; text measured and drawn on its baseline.
class Font {
 public:
  Font(const std::string& path, int pixels) {
    if (FT_Init_FreeType(&library_) != 0) throw InputError("FreeType could not be initialized.");
    if (FT_New_Face(library_, path.c_str(), 0, &face_) != 0) {
      FT_Done_FreeType(library_);
      throw InputError(path + ": the chart font cannot be read.");
    }
    FT_Set_Pixel_Sizes(face_, 0, FT_UInt(pixels));
    ascent_ = int(face_->size->metrics.ascender >> 6);
  }
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;
  ~Font() {
    FT_Done_Face(face_);
    FT_Done_FreeType(library_);
  }

  int ascent() const { return ascent_; }

  int width(const std::string& text) const {
    int w = 0;
    for (unsigned char c : text)
      if (FT_Load_Char(face_, c, FT_LOAD_DEFAULT) == 0) w += int(face_->glyph->advance.x >> 6);
    return w;
  }

  /// Draws `text` with its left end at x and its baseline at y.
  void draw(Image& image, int x, int y, const std::string& text, Rgb colour) const {
    for (unsigned char c : text) {
      if (FT_Load_Char(face_, c, FT_LOAD_RENDER) != 0) continue;
      const FT_GlyphSlot g = face_->glyph;
      const FT_Bitmap& b = g->bitmap;
      for (unsigned row = 0; row < b.rows; ++row)
        for (unsigned col = 0; col < b.width; ++col)
          blend(image, x + g->bitmap_left + int(col), y - g->bitmap_top + int(row), colour,
                b.buffer[row * unsigned(std::abs(b.pitch)) + col] / 255.0);
      x += int(g->advance.x >> 6);
    }
  }

  void draw_centred(Image& image, int centre, int y, const std::string& text, Rgb colour) const {
    draw(image, centre - width(text) / 2, y, text, colour);
  }

 private:
  FT_Library library_ = nullptr;
  FT_Face face_ = nullptr;
  int ascent_ = 0;
};

void check_font_options(const ChartOptions& options) {
  if (options.font_pixels < 6 || options.font_pixels > 200)
    throw UsageError("The chart's font size must be 6 to 200 pixels.");
}

std::string tick_text(double value, const ChartOptions& options) {
  char text[64];
  std::snprintf(text, sizeof text, "%g%s", value * options.tick_scale, options.tick_suffix.c_str());
  return text;
}

}  // namespace

Image log_bar_chart(const std::vector<ChartBar>& bars, const ChartOptions& options) {
  if (bars.empty()) throw UsageError("A bar chart needs at least one bar.");
  if (options.width < 200 || options.width > 8192 || options.height < 150 || options.height > 8192)
    throw UsageError("The chart must be 200 to 8192 pixels wide and 150 to 8192 high.");
  check_font_options(options);
  double smallest = std::numeric_limits<double>::infinity(), largest = 0;
  for (const ChartBar& b : bars)
    if (b.value > 0 && std::isfinite(b.value)) {
      smallest = std::min(smallest, b.value);
      largest = std::max(largest, b.value);
    }
  if (!(largest > 0)) throw UsageError("A log-scale bar chart needs at least one positive value.");
  const Font font(options.font_file, options.font_pixels);
  const int line = options.font_pixels + options.font_pixels / 2;
  const int left = font.width(tick_text(smallest, options)) + line;
  const int top = 2 * line, bottom = options.height - 3 * line, right = options.width - line;
  const int plot_left = std::max(left, font.width(tick_text(largest, options)) + line);
  const double lo = std::floor(std::log10(smallest));
  double hi = std::ceil(std::log10(largest));
  if (hi <= lo) hi = lo + 1;
  const auto y_of = [&](double value) {
    return int(std::lround(bottom - (std::log10(value) - lo) / (hi - lo) * (bottom - top)));
  };

  Image image = blank(options.width, options.height);
  // A grid line at every decade, a label at every stride-th so that at most about 8 show.
  const int stride = std::max(1, int(std::ceil((hi - lo) / 8)));
  for (int decade = int(lo); decade <= int(hi); ++decade) {
    const double value = std::pow(10.0, decade);
    const int y = y_of(value);
    fill(image, plot_left, y, right, y + 1, grid_grey);
    if ((int(hi) - decade) % stride != 0) continue;
    const std::string text = tick_text(value, options);
    font.draw(image, plot_left - font.width(text) - line / 3, y + font.ascent() / 2, text, ink);
  }
  fill(image, plot_left, top, plot_left + 1, bottom + 1, ink);
  fill(image, plot_left, bottom, right, bottom + 1, ink);
  font.draw_centred(image, options.width / 2, line + font.ascent() / 2, options.title, ink);
  font.draw(image, line / 2, top - line / 2, options.y_label, ink);

  const double slot = double(right - plot_left) / double(bars.size());
  bool crowded = false;
  for (const ChartBar& b : bars) crowded |= font.width(b.label) > slot * 0.95;
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const int centre = plot_left + int(std::lround((double(i) + 0.5) * slot));
    const int half = std::max(1, int(slot * 0.3));
    const ChartBar& b = bars[i];
    const bool drawn = b.value > 0 && std::isfinite(b.value);
    const int y = drawn ? y_of(b.value) : bottom;
    if (drawn) fill(image, centre - half, y, centre + half, bottom, material_color(MaterialId(i)));
    char value[64];
    std::snprintf(value, sizeof value, "%.3g%s", drawn ? b.value * options.tick_scale : 0.0,
                  options.tick_suffix.c_str());
    font.draw_centred(image, centre, y - line / 3, value, ink);
    const int row = crowded && i % 2 == 1 ? 2 : 1;
    font.draw_centred(image, centre, bottom + row * line, b.label, ink);
  }
  return image;
}

Image labelled_strip(const std::vector<std::pair<std::string, Image>>& images,
                     const ChartOptions& options) {
  if (images.empty()) throw UsageError("A picture strip needs at least one picture.");
  check_font_options(options);
  const Font font(options.font_file, options.font_pixels);
  constexpr int gap = 8;
  const int band = 2 * options.font_pixels;
  int width = gap, height = 0;
  for (const auto& [label, image] : images) {
    width += std::max(image.width, font.width(label)) + gap;
    height = std::max(height, image.height);
  }
  Image strip = blank(width, height + band + gap);
  int x = gap;
  for (const auto& [label, image] : images) {
    const int slot = std::max(image.width, font.width(label));
    const int x0 = x + (slot - image.width) / 2;
    font.draw_centred(strip, x + slot / 2, band - options.font_pixels / 2, label, ink);
    for (int row = 0; row < image.height; ++row)
      for (int col = 0; col < image.width; ++col)
        strip.pixels[std::size_t(band + row) * strip.width + x0 + col] = image.at(col, row);
    x += slot + gap;
  }
  return strip;
}

}  // namespace vamir::picture
