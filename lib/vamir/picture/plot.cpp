#include "vamir/picture/plot.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "vamir/error.h"

namespace vamir::inline picture {
namespace {

constexpr Rgb white{255, 255, 255};
constexpr Rgb ink{30, 30, 30};
constexpr Rgb grid_color{225, 225, 225};
constexpr double curve_width = 2.2;
constexpr int tick_length = 6;
/// Aim for about this many labelled ticks on a linear axis.
constexpr int linear_ticks = 6;

void check_range(bool ok, const char* what, double value, const char* rule) {
  if (ok) return;
  std::ostringstream msg;
  msg << "plot option " << what << " is " << value << "; the rule is " << rule;
  throw UsageError(msg.str());
}

// ---- Canvas ---------------------------------------------------------------------------------

class Canvas {
 public:
  Canvas(int width, int height) {
    image_.width = width;
    image_.height = height;
    image_.pixels.assign(std::size_t(width) * height, white);
  }
  Image take() { return std::move(image_); }
  int width() const { return image_.width; }
  int height() const { return image_.height; }

  void blend(int x, int y, Rgb c, double alpha) {
    if (x < 0 || y < 0 || x >= image_.width || y >= image_.height || !(alpha > 0)) return;
    Rgb& p = image_.pixels[std::size_t(y) * image_.width + x];
    const double a = std::min(alpha, 1.0);
    const auto mix = [a](std::uint8_t from, std::uint8_t to) {
      return std::uint8_t(std::lround(from + (to - from) * a));
    };
    p = {mix(p.r, c.r), mix(p.g, c.g), mix(p.b, c.b)};
  }

  void fill_rect(int x0, int y0, int x1, int y1, Rgb c) {
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) blend(x, y, c, 1);
  }

  /// An anti-aliased line of `width` pixels: each pixel covered by the distance to the segment.
  void line(double ax, double ay, double bx, double by, double width, Rgb c) {
    const double reach = width / 2 + 0.5;
    const int x0 = int(std::floor(std::min(ax, bx) - reach)),
              x1 = int(std::ceil(std::max(ax, bx) + reach));
    const int y0 = int(std::floor(std::min(ay, by) - reach)),
              y1 = int(std::ceil(std::max(ay, by) + reach));
    const double dx = bx - ax, dy = by - ay, length2 = dx * dx + dy * dy;
    for (int y = std::max(0, y0); y <= std::min(height() - 1, y1); ++y)
      for (int x = std::max(0, x0); x <= std::min(this->width() - 1, x1); ++x) {
        const double px = x + 0.5, py = y + 0.5;
        const double t =
            length2 > 0 ? std::clamp(((px - ax) * dx + (py - ay) * dy) / length2, 0.0, 1.0) : 0;
        const double d = std::hypot(px - (ax + t * dx), py - (ay + t * dy));
        blend(x, y, c, std::clamp(reach - d, 0.0, 1.0) * std::min(width, 1.0));
      }
  }

 private:
  Image image_;
};

// ---- Text -----------------------------------------------------------------------------------

std::vector<char32_t> code_points(const std::string& utf8) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < utf8.size();) {
    const unsigned char c = static_cast<unsigned char>(utf8[i]);
    const int length = c < 0x80         ? 1
                       : (c >> 5) == 6  ? 2
                       : (c >> 4) == 14 ? 3
                       : (c >> 3) == 30 ? 4
                                        : 1;
    char32_t cp = length == 1 ? c : c & (0x7f >> length);
    for (int k = 1; k < length && i + k < utf8.size(); ++k) cp = (cp << 6) | (utf8[i + k] & 0x3f);
    out.push_back(cp);
    i += std::size_t(length);
  }
  return out;
}

/// Coverage of rendered text, `width` x `height`, and where its baseline lies.
struct TextMask {
  int width = 0, height = 0, baseline = 0;
  std::vector<std::uint8_t> alpha;
};

class Font {
 public:
  Font(const std::string& file, int pixels) {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec))
      throw InputError(file +
                       ": the plot font is missing (DejaVu Sans, Debian package "
                       "fonts-dejavu-core; choose another with the font option)");
    if (const FT_Error e = FT_Init_FreeType(&library_))
      throw InputError("FreeType cannot start (error " + std::to_string(e) + ")");
    if (const FT_Error e = FT_New_Face(library_, file.c_str(), 0, &face_)) {
      FT_Done_FreeType(library_);
      throw InputError(file + ": FreeType cannot read the font file (error " + std::to_string(e) +
                       ")");
    }
    FT_Set_Pixel_Sizes(face_, 0, FT_UInt(pixels));
  }
  ~Font() {
    FT_Done_Face(face_);
    FT_Done_FreeType(library_);
  }
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  TextMask render(const std::string& text) const {
    const int ascent = int(face_->size->metrics.ascender >> 6);
    const int descent = int(-(face_->size->metrics.descender >> 6));
    TextMask mask;
    mask.baseline = ascent;
    mask.height = ascent + descent + 1;
    const std::vector<char32_t> chars = code_points(text);
    int width = 0;
    for (const char32_t c : chars)
      if (FT_Load_Char(face_, c, FT_LOAD_DEFAULT) == 0) width += int(face_->glyph->advance.x >> 6);
    mask.width = std::max(width, 1);
    mask.alpha.assign(std::size_t(mask.width) * mask.height, 0);
    int pen = 0;
    for (const char32_t c : chars) {
      if (FT_Load_Char(face_, c, FT_LOAD_RENDER) != 0) continue;
      const FT_GlyphSlot g = face_->glyph;
      for (unsigned row = 0; row < g->bitmap.rows; ++row)
        for (unsigned col = 0; col < g->bitmap.width; ++col) {
          const int x = pen + g->bitmap_left + int(col),
                    y = mask.baseline - g->bitmap_top + int(row);
          if (x < 0 || y < 0 || x >= mask.width || y >= mask.height) continue;
          std::uint8_t& a = mask.alpha[std::size_t(y) * mask.width + x];
          a = std::max(a, g->bitmap.buffer[row * g->bitmap.pitch + col]);
        }
      pen += int(g->advance.x >> 6);
    }
    return mask;
  }

 private:
  FT_Library library_ = nullptr;
  FT_Face face_ = nullptr;
};

enum class Align { left, centre, right };

/// Draws text with its baseline at y (horizontal) or, rotated a quarter turn counterclockwise,
/// centred on (x, y).
void draw_text(Canvas& canvas, const TextMask& m, int x, int y, Align align, Rgb c) {
  const int left = align == Align::left     ? x
                   : align == Align::centre ? x - m.width / 2
                                            : x - m.width;
  for (int row = 0; row < m.height; ++row)
    for (int col = 0; col < m.width; ++col)
      canvas.blend(left + col, y - m.baseline + row, c,
                   m.alpha[std::size_t(row) * m.width + col] / 255.0);
}

void draw_text_vertical(Canvas& canvas, const TextMask& m, int x, int y, Rgb c) {
  // Rotated counterclockwise: the text's column runs upwards, its rows to the right.
  for (int row = 0; row < m.height; ++row)
    for (int col = 0; col < m.width; ++col)
      canvas.blend(x - m.height / 2 + row, y + m.width / 2 - col, c,
                   m.alpha[std::size_t(row) * m.width + col] / 255.0);
}

// ---- Axes -----------------------------------------------------------------------------------

struct Tick {
  double value = 0;
  bool labelled = true;
};

struct Axis {
  AxisScale scale = AxisScale::linear;
  double lo = 0, hi = 1;
  std::vector<Tick> ticks;

  double unit(double v) const {
    if (scale == AxisScale::log)
      return (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
    return (v - lo) / (hi - lo);
  }
};

double nice_step(double span) {
  const double raw = span / linear_ticks;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0})
    if (m * magnitude >= raw) return m * magnitude;
  return 10 * magnitude;
}

/// From the tick at or below lo to the tick at or above hi, in 1-2-5 steps.
Axis linear_axis(double lo, double hi) {
  if (!(hi > lo)) {
    const double half = lo != 0 ? std::abs(lo) * 0.5 : 0.5;
    lo -= half;
    hi += half;
  }
  const double step = nice_step(hi - lo);
  Axis a;
  a.lo = std::floor(lo / step) * step;
  a.hi = std::ceil(hi / step) * step;
  for (double k = std::ceil(a.lo / step - 1e-9); k * step <= a.hi + 1e-9 * step; ++k)
    a.ticks.push_back({k * step == 0 ? 0.0 : k * step, true});
  return a;
}

Axis log_axis(double lo, double hi) {
  int first = int(std::floor(std::log10(lo))), last = int(std::ceil(std::log10(hi)));
  if (last <= first) last = first + 1;
  Axis a;
  a.scale = AxisScale::log;
  a.lo = std::pow(10.0, first);
  a.hi = std::pow(10.0, last);
  const bool dense = last - first < 2;
  for (int e = first; e <= last; ++e) {
    const double decade = std::pow(10.0, e);
    a.ticks.push_back({decade, true});
    if (e == last) break;
    for (int m = 2; m <= 9; ++m) a.ticks.push_back({m * decade, dense && (m == 2 || m == 5)});
  }
  return a;
}

std::string tick_label(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

bool drawable(double x, double y, AxisScale y_scale) {
  return std::isfinite(x) && std::isfinite(y) && (y_scale == AxisScale::linear || y > 0);
}

void check(const std::vector<PlotSeries>& series, const PlotOptions& o) {
  check_range(o.width >= 200 && o.width <= 8192, "width", o.width, "200 to 8192");
  check_range(o.height >= 150 && o.height <= 8192, "height", o.height, "150 to 8192");
  check_range(o.font_pixels >= 6 && o.font_pixels <= 200, "font_pixels", o.font_pixels, "6 to 200");
  for (const PlotSeries& s : series)
    if (s.x.size() != s.y.size())
      throw UsageError("plot series '" + s.label + "' has " + std::to_string(s.x.size()) +
                       " x values and " + std::to_string(s.y.size()) + " y values");
}

std::string trim(std::string s) {
  const auto blank = [](unsigned char c) { return std::isspace(c) != 0; };
  while (!s.empty() && blank(s.back())) s.pop_back();
  std::size_t i = 0;
  while (i < s.size() && blank(s[i])) ++i;
  return s.substr(i);
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(trim(field));
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

}  // namespace

Image plot_series(const std::vector<PlotSeries>& series, const PlotOptions& options) {
  check(series, options);
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
  for (const PlotSeries& s : series)
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!drawable(s.x[i], s.y[i], options.y_scale)) continue;
      x_lo = std::min(x_lo, s.x[i]);
      x_hi = std::max(x_hi, s.x[i]);
      y_lo = std::min(y_lo, s.y[i]);
      y_hi = std::max(y_hi, s.y[i]);
    }
  if (!(x_hi >= x_lo))
    throw UsageError(options.y_scale == AxisScale::log
                         ? "nothing to plot: no point has a finite x and a y > 0 for the log axis"
                         : "nothing to plot: no point has finite x and y");
  const Axis x_axis = linear_axis(x_lo, x_hi);
  const Axis y_axis =
      options.y_scale == AxisScale::log ? log_axis(y_lo, y_hi) : linear_axis(y_lo, y_hi);

  const Font font(options.font_file, options.font_pixels);
  const int text = options.font_pixels;
  int label_width = 0;
  for (const Tick& t : y_axis.ticks)
    if (t.labelled) label_width = std::max(label_width, font.render(tick_label(t.value)).width);
  const int left = label_width + tick_length + 2 * text + 8;
  const int right = 24;
  const int top = options.title.empty() ? text + 8 : 3 * text;
  const int bottom = 3 * text + tick_length + 8;
  const int plot_w = options.width - left - right, plot_h = options.height - top - bottom;
  check_range(plot_w >= 40 && plot_h >= 40, "width or height",
              std::min(options.width, options.height), "large enough for the axes and labels");
  const auto px = [&](double x) { return left + x_axis.unit(x) * plot_w; };
  const auto py = [&](double y) { return top + plot_h - y_axis.unit(y) * plot_h; };

  Canvas canvas(options.width, options.height);
  for (const Tick& t : y_axis.ticks) {
    const double y = py(t.value);
    canvas.line(left, y, left + plot_w, y, 1, t.labelled ? grid_color : Rgb{242, 242, 242});
    canvas.line(left - (t.labelled ? tick_length : tick_length / 2), y, left, y, 1, ink);
    if (t.labelled)
      draw_text(canvas, font.render(tick_label(t.value)), left - tick_length - 4,
                int(y + text / 3.0), Align::right, ink);
  }
  for (const Tick& t : x_axis.ticks) {
    const double x = px(t.value);
    canvas.line(x, top, x, top + plot_h, 1, grid_color);
    canvas.line(x, top + plot_h, x, top + plot_h + tick_length, 1, ink);
    draw_text(canvas, font.render(tick_label(t.value)), int(x),
              top + plot_h + tick_length + text + 2, Align::centre, ink);
  }
  canvas.line(left, top, left, top + plot_h, 1.2, ink);
  canvas.line(left, top + plot_h, left + plot_w, top + plot_h, 1.2, ink);
  canvas.line(left, top, left + plot_w, top, 1, ink);
  canvas.line(left + plot_w, top, left + plot_w, top + plot_h, 1, ink);

  for (std::size_t k = 0; k < series.size(); ++k) {
    const PlotSeries& s = series[k];
    const Rgb color = material_color(MaterialId(k));
    bool have_previous = false;
    double last_x = 0, last_y = 0;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!drawable(s.x[i], s.y[i], options.y_scale)) {
        have_previous = false;
        continue;
      }
      const double x = px(s.x[i]), y = py(s.y[i]);
      if (have_previous)
        canvas.line(last_x, last_y, x, y, curve_width, color);
      else
        canvas.line(x, y, x, y, curve_width + 1, color);
      have_previous = true;
      last_x = x;
      last_y = y;
    }
  }
  if (series.size() > 1) {
    int row = top + text + 6;
    for (std::size_t k = 0; k < series.size(); ++k, row += text + 6) {
      const TextMask label = font.render(series[k].label);
      const int x = left + plot_w - label.width - 12;
      canvas.line(x - 30, row - text / 3.0, x - 6, row - text / 3.0, curve_width,
                  material_color(MaterialId(k)));
      draw_text(canvas, label, x, row, Align::left, ink);
    }
  }
  draw_text(canvas, font.render(options.x_label), left + plot_w / 2, options.height - text / 2 - 2,
            Align::centre, ink);
  draw_text_vertical(canvas, font.render(options.y_label), text, top + plot_h / 2, ink);
  if (!options.title.empty())
    draw_text(canvas, font.render(options.title), left + plot_w / 2, 2 * text, Align::centre, ink);
  return canvas.take();
}

std::vector<PlotSeries> read_trace(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(
        path + ": " +
        (std::filesystem::exists(path, ec) ? "is not a regular file" : "no such file"));
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the file");
  std::string line;
  std::vector<std::string> header;
  int number = 0;
  while (header.empty() && std::getline(in, line)) {
    ++number;
    if (!trim(line).empty()) header = split_csv(trim(line));
  }
  if (header.size() < 2)
    throw InputError(path +
                     ": a trace needs a header line with at least two columns (e.g. "
                     "sweep,estimated_error)");
  std::vector<PlotSeries> series;
  for (std::size_t k = 1; k < header.size(); ++k) series.push_back({header[k], {}, {}});
  while (std::getline(in, line)) {
    ++number;
    line = trim(line);
    if (line.empty()) continue;
    const std::vector<std::string> fields = split_csv(line);
    if (fields.size() != header.size())
      throw InputError(path + ": line " + std::to_string(number) + " has " +
                       std::to_string(fields.size()) + " fields; the header has " +
                       std::to_string(header.size()));
    std::vector<double> values;
    for (const std::string& f : fields) {
      double v = 0;
      const auto [end, error] = std::from_chars(f.data(), f.data() + f.size(), v);
      if (error != std::errc() || end != f.data() + f.size() || f.empty())
        throw InputError(path + ": line " + std::to_string(number) + ": '" + f +
                         "' is not a number");
      values.push_back(v);
    }
    for (std::size_t k = 1; k < values.size(); ++k) {
      series[k - 1].x.push_back(values[0]);
      series[k - 1].y.push_back(values[k]);
    }
  }
  return series;
}

}  // namespace vamir::picture
