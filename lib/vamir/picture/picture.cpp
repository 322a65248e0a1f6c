#include "vamir/picture/picture.h"

#include <png.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "vamir/atomic_file.h"
#include "vamir/error.h"
#include "vamir/limits.h"

namespace vamir::inline picture {
namespace {

static_assert(sizeof(Rgb) == 3, "Image::pixels is handed to libpng as packed RGB bytes");

/// How far the grid lines darken what lies under them: faint, so regions stay readable.
constexpr double grid_line_strength = 0.22;
/// Cells the error colouring leaves out (pure and exact): a grey outside the blue-to-red map.
constexpr Rgb error_free_color{226, 226, 226};

constexpr std::array<Rgb, 10> tableau10 = {{{78, 121, 167},
                                            {242, 142, 43},
                                            {225, 87, 89},
                                            {118, 183, 178},
                                            {89, 161, 79},
                                            {237, 201, 72},
                                            {176, 122, 161},
                                            {255, 157, 167},
                                            {156, 117, 95},
                                            {186, 176, 172}}};

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

double unit_from_bits(std::uint64_t bits) { return double(bits >> 11) * 0x1.0p-53; }

std::uint8_t to_byte(double v) { return std::uint8_t(std::lround(std::clamp(v, 0.0, 255.0))); }

Rgb from_hsv(double hue_degrees, double saturation, double value) {
  const double c = value * saturation;
  const double h = hue_degrees / 60.0;
  const double x = c * (1 - std::abs(std::fmod(h, 2.0) - 1));
  const int sector = int(h) % 6;
  const std::array<std::array<double, 3>, 6> rgb = {
      {{c, x, 0}, {x, c, 0}, {0, c, x}, {0, x, c}, {x, 0, c}, {c, 0, x}}};
  const double m = value - c;
  return {to_byte(255 * (rgb[sector][0] + m)), to_byte(255 * (rgb[sector][1] + m)),
          to_byte(255 * (rgb[sector][2] + m))};
}

struct Color {
  double r = 0, g = 0, b = 0;
};

Color color_of(Rgb c) { return {double(c.r), double(c.g), double(c.b)}; }

Color mix(Color a, Color b, double t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}

Rgb to_rgb(Color c) { return {to_byte(c.r), to_byte(c.g), to_byte(c.b)}; }

// ---- Checks -------------------------------------------------------------------------------

void check_range(bool ok, const char* what, double value, const char* rule) {
  if (ok) return;
  std::ostringstream msg;
  msg << "picture option " << what << " is " << value << "; the rule is " << rule;
  throw UsageError(msg.str());
}

void check_options(const PictureOptions& o) {
  check_range(o.pixels_per_cell >= 1 && o.pixels_per_cell <= 1024, "pixels_per_cell",
              o.pixels_per_cell, "1 to 1024");
  check_range(o.max_side >= 1 && o.max_side <= 16384, "max_side", o.max_side, "1 to 16384");
  check_range(o.supersampling >= 1 && o.supersampling <= 16, "supersampling", o.supersampling,
              "1 to 16");
  check_range(o.line_width_px >= 0 && o.line_width_px <= 64, "line_width_px", o.line_width_px,
              "0 to 64 pixels");
  check_range(std::isfinite(o.error_max) && o.error_max >= 0, "error_max", o.error_max,
              "a finite value >= 0 (0: the largest cell error)");
}

void check_inputs(const Problem& problem, const Reconstruction& r) {
  if (problem.grid.dimension != 2 || r.dimension != 2) {
    std::ostringstream msg;
    msg << "a 2D picture needs a 2D grid and a 2D reconstruction; got a " << problem.grid.dimension
        << "D grid and a " << r.dimension << "D reconstruction";
    throw UsageError(msg.str());
  }
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    if (!std::isfinite(r.points[i].x) || !std::isfinite(r.points[i].y)) {
      std::ostringstream msg;
      msg.precision(17);
      msg << "reconstruction point " << i << " is (" << r.points[i].x << ", " << r.points[i].y
          << "); the rule is finite coordinates";
      throw InputError(msg.str());
    }
  }
  const MaterialId materials = problem.material_count();
  for (std::size_t f = 0; f < r.faces.size(); ++f) {
    const Face& face = r.faces[f];
    for (int v = 0; v < 2; ++v) {
      if (face.vertex[v] >= r.points.size()) {
        std::ostringstream msg;
        msg << "reconstruction face " << f << " names point " << face.vertex[v] << " but there are "
            << r.points.size() << " points";
        throw InputError(msg.str());
      }
    }
    for (const MaterialId m : {face.front, face.back}) {
      if (m != outside_material && (m < 0 || m >= materials)) {
        std::ostringstream msg;
        msg << "reconstruction face " << f << " names material " << m << " but the problem has "
            << materials << " materials (and " << outside_material << " for the outside)";
        throw InputError(msg.str());
      }
    }
  }
}

void check_cell_error(const Problem& problem, const std::vector<double>* cell_error) {
  if (problem.fractions.cell_count() != problem.grid.cell_count())
    throw UsageError("cell_error colouring needs the problem's fractions of every cell");
  if (!cell_error || CellIndex(cell_error->size()) != problem.grid.cell_count()) {
    std::ostringstream msg;
    msg << "cell_error colouring needs one error per cell (" << problem.grid.cell_count()
        << " cells); got " << (cell_error ? std::to_string(cell_error->size()) : "none");
    throw UsageError(msg.str());
  }
  for (std::size_t c = 0; c < cell_error->size(); ++c) {
    const double e = (*cell_error)[c];
    if (!std::isfinite(e) || e < 0) {
      std::ostringstream msg;
      msg << "cell_error of cell " << c << " is " << e << "; the rule is finite and >= 0";
      throw UsageError(msg.str());
    }
  }
}

// ---- Geometry in pixel units ----------------------------------------------------------------

/// The map from world units to pixel units: X to the right, Y up from the bottom of the domain
/// (pixel row r counted from the bottom covers Y in [r, r + 1)).
struct Frame {
  int width = 1;
  int height = 1;
  Vec3 lo;
  double x_scale = 1;  ///< pixels per world unit along x
  double y_scale = 1;  ///< pixels per world unit along y

  double x(double world) const { return (world - lo.x) * x_scale; }
  double y(double world) const { return (world - lo.y) * y_scale; }
};

/// Square pixels where rounding allows: pixels_per_cell along the shorter of the mean cell width
/// and height, scaled down so that the longest side fits max_side.
Frame picture_frame(const Grid& grid, const PictureOptions& options) {
  const Box box = grid.bounds();
  const CellCoord n = grid.cells();
  const double extent_x = box.hi.x - box.lo.x;
  const double extent_y = box.hi.y - box.lo.y;
  double scale = options.pixels_per_cell / std::min(extent_x / n[0], extent_y / n[1]);
  const double longest = std::max(extent_x, extent_y) * scale;
  if (longest > options.max_side) scale *= options.max_side / longest;
  Frame frame;
  frame.width = std::max(1, int(std::lround(std::min(extent_x * scale, double(options.max_side)))));
  frame.height =
      std::max(1, int(std::lround(std::min(extent_y * scale, double(options.max_side)))));
  frame.lo = box.lo;
  frame.x_scale = frame.width / extent_x;
  frame.y_scale = frame.height / extent_y;
  return frame;
}

struct Point2 {
  double x = 0, y = 0;
};

/// A face in pixel units, its endpoints ordered by y for the scanline fill.
struct PixelSegment {
  Point2 lo, hi;   ///< lo.y <= hi.y
  int upward = 0;  ///< +1 when the face runs from lo to hi, -1 when from hi to lo
  MaterialId front = outside_material;
  MaterialId back = outside_material;
};

/// The faces in a pixel-unit frame with `samples` samples per pixel, shifted so that sample k sits
/// at coordinate k (the sample at pixel coordinate (k + 0.5) / samples).
std::vector<PixelSegment> sample_segments(const Reconstruction& r, const Frame& frame,
                                          int samples) {
  std::vector<Point2> points(r.points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    points[i] = {frame.x(r.points[i].x) * samples - 0.5, frame.y(r.points[i].y) * samples - 0.5};
  std::vector<PixelSegment> segments;
  segments.reserve(r.faces.size());
  for (const Face& f : r.faces) {
    const Point2 p = points[f.vertex[0]];
    const Point2 q = points[f.vertex[1]];
    if (p.y == q.y) continue;  // crosses no scanline
    if (p.y < q.y)
      segments.push_back({p, q, +1, f.front, f.back});
    else
      segments.push_back({q, p, -1, f.front, f.back});
  }
  return segments;
}

/// The integer scanlines s a segment crosses under the half-open rule lo.y <= s < hi.y, clamped to
/// [0, rows); empty when first > last. The half-open rule counts a shared vertex exactly once.
struct ScanRange {
  int first = 0, last = -1;
};

ScanRange scan_range(const PixelSegment& s, int rows) {
  const double first = std::max(0.0, std::ceil(s.lo.y));
  const double last = std::min(double(rows - 1), std::ceil(s.hi.y) - 1);
  if (first > last) return {};
  return {int(first), int(last)};
}

/// Per pixel row (counted from the bottom), the segments crossing one of its sample rows (CSR).
struct RowBuckets {
  std::vector<std::int64_t> offsets;
  std::vector<std::uint32_t> segments;
};

RowBuckets bucket_rows(const std::vector<PixelSegment>& segments, int pixel_rows, int samples) {
  RowBuckets b;
  b.offsets.assign(std::size_t(pixel_rows) + 1, 0);
  const int sample_rows = pixel_rows * samples;
  for (const PixelSegment& s : segments) {
    const ScanRange range = scan_range(s, sample_rows);
    for (int row = range.first / samples; range.first <= range.last && row <= range.last / samples;
         ++row)
      ++b.offsets[row + 1];
  }
  for (int row = 0; row < pixel_rows; ++row) b.offsets[row + 1] += b.offsets[row];
  b.segments.resize(std::size_t(b.offsets.back()));
  std::vector<std::int64_t> fill(b.offsets.begin(), b.offsets.end() - 1);
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const ScanRange range = scan_range(segments[i], sample_rows);
    for (int row = range.first / samples; range.first <= range.last && row <= range.last / samples;
         ++row)
      b.segments[fill[row]++] = std::uint32_t(i);
  }
  return b;
}

// ---- Fill: the winding of every material along each sample row -------------------------------

struct Crossing {
  double x = 0;
  int upward = 0;
  MaterialId front = outside_material;
  MaterialId back = outside_material;
};

/// The winding of each material along one scanline. A face running upward has its front on its
/// right: crossing it to the right enters the front material and leaves the back one (and the
/// reverse for a face running downward). The outside is not tracked: it never fills the domain.
class Winding {
 public:
  explicit Winding(int materials)
      : winding_(std::size_t(materials), 0), listed_(std::size_t(materials), 0) {}

  void clear() {
    for (const MaterialId m : touched_) {
      winding_[m] = 0;
      listed_[m] = 0;
    }
    touched_.clear();
  }
  void cross(const Crossing& c) {
    add(c.front, c.upward);
    add(c.back, -c.upward);
  }
  /// The one material with positive winding, or outside_material when none or several have.
  MaterialId material() {
    MaterialId found = outside_material;
    int positive = 0;
    for (std::size_t i = 0; i < touched_.size();) {
      const MaterialId m = touched_[i];
      if (winding_[m] == 0) {
        listed_[m] = 0;
        touched_[i] = touched_.back();
        touched_.pop_back();
        continue;
      }
      if (winding_[m] > 0) {
        found = m;
        ++positive;
      }
      ++i;
    }
    return positive == 1 ? found : outside_material;
  }

 private:
  void add(MaterialId m, int delta) {
    if (m == outside_material) return;
    if (!listed_[m]) {
      listed_[m] = 1;
      touched_.push_back(m);
    }
    winding_[m] += delta;
  }

  std::vector<int> winding_;
  std::vector<std::uint8_t> listed_;  ///< whether m is in touched_ (its winding may be back at 0)
  std::vector<MaterialId> touched_;   ///< the materials whose winding may be nonzero
};

/// What a sample's colour depends on besides its material: in cell_error colouring, the error
/// colour of highlighted cells.
struct FillStyle {
  const Problem* problem = nullptr;
  std::vector<Rgb> palette;                         ///< per material
  const std::vector<double>* cell_error = nullptr;  ///< null: colour by material only
  double error_max = 0;

  /// The error tint of cell c, or nothing when the cell is not highlighted.
  bool tint(CellIndex c, Color& tint) const {
    const double e = (*cell_error)[c];
    if (!is_mixed(problem->fractions.cell(c)) && !(e > mixed_threshold)) return false;
    tint = color_of(error_color(error_max > 0 ? e / error_max : 0));
    return true;
  }
};

/// Accumulates the fill of one pixel row (counted from the bottom) from its sample rows.
struct RowFill {
  std::vector<Color> sum;
  std::vector<std::uint8_t> defect;
};

class RowFiller {
 public:
  RowFiller(const std::vector<PixelSegment>& segments, const RowBuckets& buckets,
            const FillStyle& style, const Frame& frame, int samples,
            const std::vector<int>& sample_cell_x, const std::vector<int>& sample_cell_y)
      : segments_(segments),
        buckets_(buckets),
        style_(style),
        samples_(samples),
        columns_(frame.width * samples),
        sample_cell_x_(sample_cell_x),
        sample_cell_y_(sample_cell_y),
        nx_(style.problem->grid.cells()[0]),
        winding_(style.problem->material_count()) {
    fill_.sum.resize(std::size_t(frame.width));
    fill_.defect.resize(std::size_t(frame.width));
  }

  const RowFill& fill(int pixel_row) {
    std::fill(fill_.sum.begin(), fill_.sum.end(), Color{});
    std::fill(fill_.defect.begin(), fill_.defect.end(), std::uint8_t(0));
    for (int s = pixel_row * samples_; s < (pixel_row + 1) * samples_; ++s)
      fill_sample_row(pixel_row, s);
    return fill_;
  }

 private:
  void fill_sample_row(int pixel_row, int s) {
    crossings_.clear();
    const double y = s;
    for (std::int64_t i = buckets_.offsets[pixel_row]; i < buckets_.offsets[pixel_row + 1]; ++i) {
      const PixelSegment& seg = segments_[buckets_.segments[i]];
      if (!(seg.lo.y <= y && y < seg.hi.y)) continue;
      const double x = seg.lo.x + (y - seg.lo.y) * (seg.hi.x - seg.lo.x) / (seg.hi.y - seg.lo.y);
      crossings_.push_back({x, seg.upward, seg.front, seg.back});
    }
    std::sort(crossings_.begin(), crossings_.end(),
              [](const Crossing& a, const Crossing& b) { return a.x < b.x; });
    winding_.clear();
    const CellIndex row_cell = CellIndex(nx_) * sample_cell_y_[s];
    std::size_t next = 0;
    for (int k = 0; k < columns_;) {
      while (next < crossings_.size() && crossings_[next].x <= k)
        winding_.cross(crossings_[next++]);
      int end = columns_;
      if (next < crossings_.size() && crossings_[next].x < columns_)
        end = int(std::ceil(crossings_[next].x));
      paint(k, end, winding_.material(), row_cell);
      k = end;
    }
  }

  void paint(int begin, int end, MaterialId m, CellIndex row_cell) {
    if (m == outside_material) {
      for (int k = begin; k < end; ++k) {
        const int pixel = k / samples_;
        add(pixel, color_of(defect_color));
        fill_.defect[pixel] = 1;
      }
      return;
    }
    const Color base = color_of(style_.palette[m]);
    if (!style_.cell_error) {
      for (int k = begin; k < end; ++k) add(k / samples_, base);
      return;
    }
    CellIndex cached = -1;
    Color color = base;
    for (int k = begin; k < end; ++k) {
      const CellIndex cell = row_cell + sample_cell_x_[k];
      if (cell != cached) {
        cached = cell;
        Color tint;
        color = style_.tint(cell, tint) ? tint : color_of(error_free_color);
      }
      add(k / samples_, color);
    }
  }

  void add(int pixel, Color c) {
    Color& sum = fill_.sum[pixel];
    sum.r += c.r;
    sum.g += c.g;
    sum.b += c.b;
  }

  const std::vector<PixelSegment>& segments_;
  const RowBuckets& buckets_;
  const FillStyle& style_;
  int samples_;
  int columns_;
  const std::vector<int>& sample_cell_x_;
  const std::vector<int>& sample_cell_y_;
  int nx_;
  Winding winding_;
  std::vector<Crossing> crossings_;
  RowFill fill_;
};

/// For every sample column (axis 0) or sample row (axis 1), the grid cell index along that axis.
std::vector<int> sample_cells(const Grid& grid, const Frame& frame, int axis, int samples) {
  const int pixels = axis == 0 ? frame.width : frame.height;
  const double scale = axis == 0 ? frame.x_scale : frame.y_scale;
  std::vector<int> cells(std::size_t(pixels) * samples);
  for (std::size_t k = 0; k < cells.size(); ++k)
    cells[k] = grid.locate(axis, frame.lo[axis] + (double(k) + 0.5) / samples / scale);
  return cells;
}

// ---- Lines ----------------------------------------------------------------------------------

double distance_to_segment(Point2 c, Point2 a, Point2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double length2 = dx * dx + dy * dy;
  double t = length2 > 0 ? ((c.x - a.x) * dx + (c.y - a.y) * dy) / length2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(c.x - (a.x + t * dx), c.y - (a.y + t * dy));
}

/// Per pixel (rows from the bottom), the coverage in [0, 1] of the interface lines: a pixel at
/// distance d from the nearest interface face is covered by clamp(w/2 + 1/2 - d) (a box filter
/// over a line of width w), scaled by w below one pixel. Overlapping lines take the maximum, so
/// joints are not darker than the lines.
std::vector<float> interface_coverage(const Reconstruction& r, const Frame& frame, double width) {
  std::vector<float> coverage(std::size_t(frame.width) * frame.height, 0.0f);
  if (width <= 0) return coverage;
  const double reach = width / 2 + 0.5;
  const double strength = std::min(width, 1.0);
  for (const Face& f : r.faces) {
    if (f.front == outside_material || f.back == outside_material || f.front == f.back) continue;
    const Vec3& p = r.points[f.vertex[0]];
    const Vec3& q = r.points[f.vertex[1]];
    const Point2 a{frame.x(p.x), frame.y(p.y)}, b{frame.x(q.x), frame.y(q.y)};
    const auto first = [&](double v) { return int(std::max(0.0, std::floor(v - reach))); };
    const auto last = [&](double v, int n) {
      return int(std::min(double(n - 1), std::ceil(v + reach)));
    };
    const int c0 = first(std::min(a.x, b.x)), c1 = last(std::max(a.x, b.x), frame.width);
    const int r0 = first(std::min(a.y, b.y)), r1 = last(std::max(a.y, b.y), frame.height);
    for (int row = r0; row <= r1; ++row) {
      for (int col = c0; col <= c1; ++col) {
        const double d = distance_to_segment({col + 0.5, row + 0.5}, a, b);
        const float cover = float(std::clamp(reach - d, 0.0, 1.0) * strength);
        float& cell = coverage[std::size_t(row) * frame.width + col];
        cell = std::max(cell, cover);
      }
    }
  }
  return coverage;
}

/// Per pixel column (axis 0) or row from the bottom (axis 1), the coverage of 1-pixel-wide lines
/// at the grid's node coordinates: the overlap of the pixel with the line.
std::vector<float> grid_coverage(const Grid& grid, const Frame& frame, int axis) {
  const int pixels = axis == 0 ? frame.width : frame.height;
  std::vector<float> coverage(std::size_t(pixels), 0.0f);
  for (const double node : grid.nodes[axis]) {
    const double at = axis == 0 ? frame.x(node) : frame.y(node);
    for (int p = int(std::floor(at - 1)); p <= int(std::ceil(at)); ++p) {
      if (p < 0 || p >= pixels) continue;
      const float overlap = float(std::max(0.0, 1 - std::abs(p + 0.5 - at)));
      coverage[p] = std::max(coverage[p], overlap);
    }
  }
  return coverage;
}

/// What is drawn over the fill: interface lines, then the faint grid under them.
struct Overlays {
  std::vector<float> lines;   ///< per pixel, rows from the bottom
  std::vector<float> grid_x;  ///< per pixel column
  std::vector<float> grid_y;  ///< per pixel row from the bottom
  bool grid_shown = true;
};

/// The final colours of one pixel row (counted from the bottom): the mean of its fill samples,
/// darkened by the grid lines, then covered by the interface lines.
void compose_row(const RowFill& fill, const Overlays& overlays, int row, int samples_per_pixel,
                 Rgb* out) {
  const int width = int(fill.sum.size());
  const double per_sample = 1.0 / samples_per_pixel;
  const Color ink = color_of(line_color);
  for (int col = 0; col < width; ++col) {
    const Color sum = fill.sum[col];
    Color c{sum.r * per_sample, sum.g * per_sample, sum.b * per_sample};
    if (overlays.grid_shown) {
      const double grid = std::max(overlays.grid_x[col], overlays.grid_y[row]);
      const double shade = 1 - grid_line_strength * grid;
      c = {c.r * shade, c.g * shade, c.b * shade};
    }
    out[col] = to_rgb(mix(c, ink, overlays.lines[std::size_t(row) * width + col]));
  }
}

FillStyle fill_style(const Problem& problem, const PictureOptions& options,
                     const std::vector<double>* cell_error) {
  FillStyle style;
  style.problem = &problem;
  for (MaterialId m = 0; m < problem.material_count(); ++m)
    style.palette.push_back(material_color(m));
  if (options.coloring == PictureColoring::cell_error) {
    style.cell_error = cell_error;
    style.error_max = options.error_max > 0
                          ? options.error_max
                          : *std::max_element(cell_error->begin(), cell_error->end());
  }
  return style;
}

// ---- PNG ------------------------------------------------------------------------------------

std::vector<unsigned char> encode_png(const Image& image) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = png_uint_32(image.width);
  png.height = png_uint_32(image.height);
  png.format = PNG_FORMAT_RGB;
  png_alloc_size_t size = 0;
  const void* pixels = image.pixels.data();
  std::vector<unsigned char> bytes;
  if (png_image_write_to_memory(&png, nullptr, &size, 0, pixels, 0, nullptr)) {
    bytes.resize(size);
    if (png_image_write_to_memory(&png, bytes.data(), &size, 0, pixels, 0, nullptr)) {
      bytes.resize(size);
      return bytes;
    }
  }
  const std::string message = png.message;
  png_image_free(&png);
  throw InputError("cannot encode the PNG image: " + message);
}

}  // namespace

Rgb material_color(MaterialId m) {
  if (m >= 0 && m < MaterialId(tableau10.size())) return tableau10[m];
  const std::uint64_t h1 = splitmix64(std::uint64_t(std::uint32_t(m)));
  const std::uint64_t h2 = splitmix64(h1);
  const std::uint64_t h3 = splitmix64(h2);
  // Hues skip the band around magenta (300 degrees) that defect_color uses; saturation and value
  // stay below its full intensity.
  double hue = unit_from_bits(h1) * 330;
  if (hue > 285) hue += 30;
  return from_hsv(hue, 0.45 + 0.35 * unit_from_bits(h2), 0.65 + 0.3 * unit_from_bits(h3));
}

Rgb error_color(double t) {
  static constexpr std::array<Rgb, 5> stops = {
      {{0, 0, 255}, {0, 255, 255}, {0, 255, 0}, {255, 255, 0}, {255, 0, 0}}};
  const double x = std::clamp(std::isnan(t) ? 0.0 : t, 0.0, 1.0) * (stops.size() - 1);
  const std::size_t i = std::min(std::size_t(x), stops.size() - 2);
  return to_rgb(mix(color_of(stops[i]), color_of(stops[i + 1]), x - double(i)));
}

Image render_2d(const Problem& problem, const Reconstruction& reconstruction,
                const PictureOptions& options, const std::vector<double>* cell_error) {
  check_options(options);
  check_inputs(problem, reconstruction);
  if (options.coloring == PictureColoring::cell_error) check_cell_error(problem, cell_error);

  const int samples = options.supersampling;
  const Frame frame = picture_frame(problem.grid, options);
  const std::vector<PixelSegment> segments = sample_segments(reconstruction, frame, samples);
  const RowBuckets buckets = bucket_rows(segments, frame.height, samples);
  const FillStyle style = fill_style(problem, options, cell_error);
  const std::vector<int> sample_cell_x = sample_cells(problem.grid, frame, 0, samples);
  const std::vector<int> sample_cell_y = sample_cells(problem.grid, frame, 1, samples);

  const Overlays overlays{interface_coverage(reconstruction, frame, options.line_width_px),
                          grid_coverage(problem.grid, frame, 0),
                          grid_coverage(problem.grid, frame, 1), options.grid == GridLines::shown};

  Image image;
  image.width = frame.width;
  image.height = frame.height;
  image.pixels.resize(std::size_t(frame.width) * frame.height);
  std::vector<std::int64_t> row_defects(std::size_t(frame.height), 0);
  tbb::parallel_for(
      tbb::blocked_range<int>(0, frame.height, 8), [&](const tbb::blocked_range<int>& rows) {
        RowFiller filler(segments, buckets, style, frame, samples, sample_cell_x, sample_cell_y);
        for (int row = rows.begin(); row < rows.end(); ++row) {
          const RowFill& fill = filler.fill(row);
          compose_row(fill, overlays, row, samples * samples,
                      &image.pixels[std::size_t(frame.height - 1 - row) * frame.width]);
          row_defects[row] = std::count(fill.defect.begin(), fill.defect.end(), std::uint8_t(1));
        }
      });
  for (const std::int64_t d : row_defects) image.defect_pixels += d;
  return image;
}

void write_png(const Image& image, const std::string& path) {
  if (image.width < 1 || image.height < 1 ||
      image.pixels.size() != std::size_t(image.width) * image.height)
    throw InputError(path + ": cannot write a PNG of an empty or inconsistent image");
  const std::vector<unsigned char> bytes = encode_png(image);
  write_atomically(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  });
}

std::int64_t write_picture_2d(const Problem& problem, const Reconstruction& reconstruction,
                              const std::string& path, const PictureOptions& options,
                              const std::vector<double>* cell_error) {
  const Image image = render_2d(problem, reconstruction, options, cell_error);
  write_png(image, path);
  return image.defect_pixels;
}

}  // namespace vamir::picture
