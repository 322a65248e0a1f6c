#include "vamir/picture/render3d.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include "vamir/error.h"

namespace vamir::inline picture {
namespace {

constexpr double pi = 3.14159265358979323846;
/// Share of the image left free around the fitted bounding box.
constexpr double frame_margin = 0.06;
/// Lambert shading: ambient share plus the diffuse share times |cos| of the light's angle.
constexpr double ambient = 0.3;
constexpr double diffuse = 0.7;
/// Colour of faces whose value is not finite.
constexpr Rgb no_value_color{150, 150, 150};

void check_range(bool ok, const char* what, double value, const char* rule) {
  if (ok) return;
  std::ostringstream msg;
  msg << "3D picture option " << what << " is " << value << "; the rule is " << rule;
  throw UsageError(msg.str());
}

void check_options(const Render3dOptions& o) {
  check_range(o.width >= 16 && o.width <= 8192, "width", o.width, "16 to 8192");
  check_range(o.height >= 16 && o.height <= 8192, "height", o.height, "16 to 8192");
  check_range(o.supersampling >= 1 && o.supersampling <= 4, "supersampling", o.supersampling,
              "1 to 4");
  check_range(std::isfinite(o.azimuth_degrees), "azimuth_degrees", o.azimuth_degrees, "finite");
  check_range(std::abs(o.elevation_degrees) < 90, "elevation_degrees", o.elevation_degrees,
              "between -90 and 90 (exclusive)");
  check_range(std::isfinite(o.error_max) && o.error_max >= 0, "error_max", o.error_max,
              "a finite value >= 0 (0: the largest value)");
}

void check_inputs(const Reconstruction& r, const Render3dOptions& o,
                  const std::vector<double>* values) {
  if (r.dimension != 3)
    throw UsageError("a 3D picture needs a 3D reconstruction; got a " +
                     std::to_string(r.dimension) +
                     "D one (2D reconstructions are drawn by render_2d)");
  for (std::size_t f = 0; f < r.faces.size(); ++f)
    for (const std::uint32_t v : r.faces[f].vertex)
      if (v >= r.points.size())
        throw InputError("reconstruction face " + std::to_string(f) + " names point " +
                         std::to_string(v) + " but there are " + std::to_string(r.points.size()) +
                         " points");
  if (o.coloring == SurfaceColoring::face_values && (!values || values->size() != r.faces.size()))
    throw UsageError("face_values colouring needs one value per face (" +
                     std::to_string(r.faces.size()) + "); got " +
                     (values ? std::to_string(values->size()) : std::string("none")));
}

/// An orthographic camera: screen x along `right`, screen y along `up`, depth along `towards`
/// (larger is nearer the viewer).
struct Camera {
  Vec3 right, up, towards, light;
  double scale = 1;  ///< samples per world unit
  double x0 = 0, y0 = 0;
  int columns = 1, rows = 1;

  /// Sample coordinates: column to the right, row downwards; depth towards the viewer.
  Vec3 project(const Vec3& p) const {
    return {(dot(p, right) - x0) * scale, (y0 - dot(p, up)) * scale, dot(p, towards)};
  }
};

Vec3 normalized(const Vec3& v) { return (1 / norm(v)) * v; }

Camera fitted_camera(const Reconstruction& r, const Render3dOptions& o) {
  const double az = o.azimuth_degrees * pi / 180, el = o.elevation_degrees * pi / 180;
  Camera c;
  c.towards = {std::cos(el) * std::sin(az), -std::cos(el) * std::cos(az), std::sin(el)};
  c.right = normalized(cross({0, 0, 1}, c.towards));
  c.up = cross(c.towards, c.right);
  // A light above and to the left of the viewer, so that facing surfaces are bright and slopes
  // stay distinguishable.
  c.light = normalized(c.towards + 0.45 * c.up - 0.35 * c.right);
  c.columns = o.width * o.supersampling;
  c.rows = o.height * o.supersampling;
  double lo_x = std::numeric_limits<double>::infinity(), hi_x = -lo_x, lo_y = lo_x, hi_y = -lo_x;
  for (const Vec3& p : r.points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    lo_x = std::min(lo_x, dot(p, c.right));
    hi_x = std::max(hi_x, dot(p, c.right));
    lo_y = std::min(lo_y, dot(p, c.up));
    hi_y = std::max(hi_y, dot(p, c.up));
  }
  if (!(hi_x >= lo_x)) lo_x = hi_x = lo_y = hi_y = 0;
  const double span_x = std::max(hi_x - lo_x, 1e-300), span_y = std::max(hi_y - lo_y, 1e-300);
  c.scale = (1 - 2 * frame_margin) * std::min(c.columns / span_x, c.rows / span_y);
  c.x0 = (lo_x + hi_x) / 2 - c.columns / 2.0 / c.scale;
  c.y0 = (lo_y + hi_y) / 2 + c.rows / 2.0 / c.scale;
  return c;
}

/// The octant of the bounding box nearest the camera: beyond the box centre along every axis
/// towards the viewer.
class CutawayOctant {
 public:
  CutawayOctant(const Reconstruction& r, const Camera& c, Cutaway cutaway)
      : active_(cutaway == Cutaway::octant) {
    if (!active_ || r.points.empty()) return;
    Vec3 lo = r.points.front(), hi = lo;
    for (const Vec3& p : r.points)
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], p[a]);
        hi[a] = std::max(hi[a], p[a]);
      }
    centre_ = 0.5 * (lo + hi);
    for (int a = 0; a < 3; ++a) side_[a] = c.towards[a] >= 0 ? 1 : -1;
  }
  bool removes(const std::array<Vec3, 3>& p) const {
    if (!active_) return false;
    const Vec3 centroid = (1.0 / 3) * (p[0] + p[1] + p[2]);
    for (int a = 0; a < 3; ++a)
      if ((centroid[a] - centre_[a]) * side_[a] <= 0) return false;
    return true;
  }

 private:
  bool active_;
  Vec3 centre_;
  std::array<double, 3> side_{};
};

struct Color {
  double r = 0, g = 0, b = 0;
};

Color shade(Rgb base, double intensity) {
  return {base.r * intensity, base.g * intensity, base.b * intensity};
}

/// The colour of a face before shading, or nothing when the face is not drawn.
class FacePalette {
 public:
  FacePalette(const Render3dOptions& o, const std::vector<double>* values)
      : options_(o), values_(values) {
    if (o.coloring != SurfaceColoring::face_values) return;
    error_max_ = o.error_max;
    if (error_max_ == 0)
      for (const double v : *values)
        if (std::isfinite(v)) error_max_ = std::max(error_max_, v);
  }

  bool drawn(const Face& f) const {
    if (f.front == f.back) return false;
    const bool boundary = f.front == outside_material || f.back == outside_material;
    return !boundary || options_.boundary == BoundaryFaces::shown;
  }

  /// `front_visible`: the viewer is on the face's front side, so it sees the region behind it.
  Rgb base(std::size_t face, const Face& f, bool front_visible) const {
    if (options_.coloring == SurfaceColoring::face_values) {
      const double v = (*values_)[face];
      if (!std::isfinite(v)) return no_value_color;
      return error_color(error_max_ > 0 ? v / error_max_ : 0);
    }
    MaterialId m = front_visible ? f.back : f.front;
    if (m == outside_material) m = front_visible ? f.front : f.back;
    return material_color(m);
  }

 private:
  const Render3dOptions& options_;
  const std::vector<double>* values_;
  double error_max_ = 0;
};

/// The samples: nearest depth and colour per sample.
struct Raster {
  int columns = 0, rows = 0;
  std::vector<double> depth;
  std::vector<Color> color;
};

double edge(const Vec3& a, const Vec3& b, double x, double y) {
  return (b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x);
}

/// Fills the samples whose centres lie inside the projected triangle or on its edges and that are
/// nearer than what they show; on equal depth the face drawn first stays.
void rasterize(const std::array<Vec3, 3>& s, Color color, Raster& raster) {
  const double area = edge(s[0], s[1], s[2].x, s[2].y);
  if (!(std::abs(area) > 0) || !std::isfinite(area)) return;
  const int c0 = std::max(0, int(std::floor(std::min({s[0].x, s[1].x, s[2].x}))));
  const int c1 = std::min(raster.columns - 1, int(std::ceil(std::max({s[0].x, s[1].x, s[2].x}))));
  const int r0 = std::max(0, int(std::floor(std::min({s[0].y, s[1].y, s[2].y}))));
  const int r1 = std::min(raster.rows - 1, int(std::ceil(std::max({s[0].y, s[1].y, s[2].y}))));
  for (int row = r0; row <= r1; ++row) {
    const double y = row + 0.5;
    for (int col = c0; col <= c1; ++col) {
      const double x = col + 0.5;
      const double w0 = edge(s[1], s[2], x, y) / area;
      const double w1 = edge(s[2], s[0], x, y) / area;
      const double w2 = 1 - w0 - w1;
      if (w0 < 0 || w1 < 0 || w2 < 0) continue;
      const double z = w0 * s[0].z + w1 * s[1].z + w2 * s[2].z;
      const std::size_t i = std::size_t(row) * raster.columns + col;
      if (z > raster.depth[i]) {
        raster.depth[i] = z;
        raster.color[i] = color;
      }
    }
  }
}

std::uint8_t to_byte(double v) { return std::uint8_t(std::lround(std::clamp(v, 0.0, 255.0))); }

Image downsample(const Raster& raster, const Render3dOptions& o) {
  Image image;
  image.width = o.width;
  image.height = o.height;
  image.pixels.resize(std::size_t(o.width) * o.height);
  const int s = o.supersampling;
  const double per_pixel = 1.0 / (s * s);
  for (int row = 0; row < o.height; ++row)
    for (int col = 0; col < o.width; ++col) {
      Color sum;
      for (int dy = 0; dy < s; ++dy)
        for (int dx = 0; dx < s; ++dx) {
          const Color& c = raster.color[std::size_t(row * s + dy) * raster.columns + col * s + dx];
          sum.r += c.r;
          sum.g += c.g;
          sum.b += c.b;
        }
      image.pixels[std::size_t(row) * o.width + col] = {
          to_byte(sum.r * per_pixel), to_byte(sum.g * per_pixel), to_byte(sum.b * per_pixel)};
    }
  return image;
}

}  // namespace

Image render_3d(const Reconstruction& reconstruction, const Render3dOptions& options,
                const std::vector<double>* face_values) {
  check_options(options);
  check_inputs(reconstruction, options, face_values);
  const Camera camera = fitted_camera(reconstruction, options);
  const FacePalette palette(options, face_values);
  const CutawayOctant cut(reconstruction, camera, options.cutaway);

  Raster raster;
  raster.columns = camera.columns;
  raster.rows = camera.rows;
  raster.depth.assign(std::size_t(raster.columns) * raster.rows,
                      -std::numeric_limits<double>::infinity());
  raster.color.assign(raster.depth.size(),
                      Color{double(options.background.r), double(options.background.g),
                            double(options.background.b)});
  for (std::size_t f = 0; f < reconstruction.faces.size(); ++f) {
    const Face& face = reconstruction.faces[f];
    if (!palette.drawn(face)) continue;
    const std::array<Vec3, 3> p{reconstruction.points[face.vertex[0]],
                                reconstruction.points[face.vertex[1]],
                                reconstruction.points[face.vertex[2]]};
    if (cut.removes(p)) continue;
    const Vec3 n = cross(p[1] - p[0], p[2] - p[0]);
    const double length = norm(n);
    if (!(length > 0) || !std::isfinite(length)) continue;
    const bool front_visible = dot(n, camera.towards) > 0;
    const double intensity = ambient + diffuse * std::abs(dot(n, camera.light)) / length;
    const Color color = shade(palette.base(f, face, front_visible), intensity);
    rasterize({camera.project(p[0]), camera.project(p[1]), camera.project(p[2])}, color, raster);
  }
  return downsample(raster, options);
}

}  // namespace vamir::picture
