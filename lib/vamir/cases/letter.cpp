// letter-a: a serif capital A on a 20 x 20 grid (paper Fig. 6, top), from the outline of the
// glyph in DejaVu Serif read with FreeType. Cell areas are exact for the outline polygon: every
// edge is split at the grid lines and each piece adds its trapezoid to the left (Green's theorem),
// which integrates the winding number, so the counter (a contour of opposite orientation) is a
// hole.
#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_BBOX_H
#include FT_OUTLINE_H

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "vamir/cases/common.h"
#include "vamir/cases/models.h"
#include "vamir/error.h"

namespace vamir::inline cases {
namespace {

const std::string letter_source = "case letter-a";

// Owners of FreeType handles.
struct FontLibrary {
  FT_Library handle = nullptr;
  FontLibrary() {
    if (FT_Init_FreeType(&handle)) throw InputError(letter_source + ": FreeType failed to start");
  }
  ~FontLibrary() { FT_Done_FreeType(handle); }
  FontLibrary(const FontLibrary&) = delete;
  FontLibrary& operator=(const FontLibrary&) = delete;
};

struct FontFace {
  FT_Face handle = nullptr;
  FontFace(FT_Library library, const std::string& file) {
    if (!std::filesystem::exists(file))
      throw InputError(letter_source + ": the font file " + file +
                       " (DejaVu Serif, Debian package fonts-dejavu-core) is missing");
    if (const FT_Error error = FT_New_Face(library, file.c_str(), 0, &handle))
      throw InputError(letter_source + ": FreeType cannot read the font file " + file + " (error " +
                       std::to_string(error) + ")");
  }
  ~FontFace() { FT_Done_Face(handle); }
  FontFace(const FontFace&) = delete;
  FontFace& operator=(const FontFace&) = delete;
};

// Collects the outline as polygons in the unit square, flattening curved pieces uniformly into
// enough chords that none is further than `tolerance` from its curve.
struct OutlineBuilder {
  double scale = 1, centre_x = 0, centre_y = 0, tolerance = 1e-10;
  std::vector<std::vector<Vec3>> contours;
  Vec3 current;

  Vec3 map(const FT_Vector* v) const {
    return {0.5 + (double(v->x) - centre_x) * scale, 0.5 + (double(v->y) - centre_y) * scale, 0};
  }
  void line(const Vec3& to) {
    contours.back().push_back(to);
    current = to;
  }
  // Chords of a uniform subdivision deviate by at most |B''| / (8 n^2).
  int chords(double second_derivative_bound) const {
    return std::clamp(int(std::ceil(std::sqrt(second_derivative_bound / (8 * tolerance)))), 1,
                      1 << 20);
  }
  void conic(const Vec3& c, const Vec3& to) {
    const Vec3 p0 = current;
    const int n = chords(2 * norm(p0 - 2 * c + to));
    for (int s = 1; s <= n; ++s) {
      const double t = double(s) / n, u = 1 - t;
      line(s == n ? to : u * u * p0 + 2 * u * t * c + t * t * to);
    }
  }
  void cubic(const Vec3& c1, const Vec3& c2, const Vec3& to) {
    const Vec3 p0 = current;
    const int n = chords(6 * std::max(norm(p0 - 2 * c1 + c2), norm(c1 - 2 * c2 + to)));
    for (int s = 1; s <= n; ++s) {
      const double t = double(s) / n, u = 1 - t;
      line(s == n ? to : u * u * u * p0 + 3 * u * u * t * c1 + 3 * u * t * t * c2 + t * t * t * to);
    }
  }
};

OutlineBuilder& builder(void* user) { return *static_cast<OutlineBuilder*>(user); }

int move_to(const FT_Vector* to, void* user) {
  OutlineBuilder& b = builder(user);
  b.contours.emplace_back();
  b.line(b.map(to));
  return 0;
}
int line_to(const FT_Vector* to, void* user) {
  builder(user).line(builder(user).map(to));
  return 0;
}
int conic_to(const FT_Vector* control, const FT_Vector* to, void* user) {
  OutlineBuilder& b = builder(user);
  b.conic(b.map(control), b.map(to));
  return 0;
}
int cubic_to(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user) {
  OutlineBuilder& b = builder(user);
  b.cubic(b.map(c1), b.map(c2), b.map(to));
  return 0;
}

// Area of each cell under the winding number of the closed polygons: for every edge piece inside
// a cell, the integral of (x - x_cell) dy, plus the piece's dy times the full width of every cell
// to its left in the same row (accumulated afterwards, right to left).
std::vector<double> winding_areas(const Grid& grid,
                                  const std::vector<std::vector<Vec3>>& contours) {
  const auto& xs = grid.nodes[0];
  const auto& ys = grid.nodes[1];
  const int nx = int(xs.size()) - 1, ny = int(ys.size()) - 1;
  std::vector<double> area(std::size_t(nx) * ny, 0.0), carry(area.size(), 0.0);
  std::vector<double> cuts;
  const auto add_crossings = [&](const std::vector<double>& lines, double a, double b) {
    const auto lo = std::upper_bound(lines.begin(), lines.end(), std::min(a, b));
    const auto hi = std::lower_bound(lines.begin(), lines.end(), std::max(a, b));
    for (auto it = lo; it < hi; ++it) cuts.push_back((*it - a) / (b - a));
  };
  for (const auto& contour : contours) {
    for (std::size_t e = 0; e < contour.size(); ++e) {
      const Vec3 p = contour[e], q = contour[(e + 1) % contour.size()];
      if (p.y == q.y) continue;  // no dy
      cuts.assign({0.0, 1.0});
      add_crossings(xs, p.x, q.x);
      add_crossings(ys, p.y, q.y);
      std::sort(cuts.begin(), cuts.end());
      const auto at = [&](double t) { return t == 1 ? q : p + t * (q - p); };
      for (std::size_t s = 0; s + 1 < cuts.size(); ++s) {
        if (!(cuts[s + 1] > cuts[s])) continue;
        const Vec3 a = at(cuts[s]), b = at(cuts[s + 1]), mid = at(0.5 * (cuts[s] + cuts[s + 1]));
        const int i = grid.locate(0, mid.x), j = grid.locate(1, mid.y);
        const std::size_t c = std::size_t(j) * nx + i;
        area[c] += (0.5 * (a.x + b.x) - xs[i]) * (b.y - a.y);
        carry[c] += b.y - a.y;
      }
    }
  }
  for (int j = 0; j < ny; ++j) {
    double left_of = 0;
    for (int i = nx - 1; i >= 0; --i) {
      const std::size_t c = std::size_t(j) * nx + i;
      area[c] += left_of * (xs[i + 1] - xs[i]);
      left_of += carry[c];
    }
  }
  return area;
}

}  // namespace

std::vector<std::vector<Vec3>> models::letter_a_outline(const std::string& font_file) {
  FontLibrary library;
  FontFace face(library.handle, font_file);
  if (const FT_Error error =
          FT_Load_Char(face.handle, 'A', FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP))
    throw InputError(letter_source + ": FreeType cannot load the glyph 'A' of " + font_file +
                     " (error " + std::to_string(error) + ")");
  FT_Outline* outline = &face.handle->glyph->outline;
  FT_BBox box;
  FT_Outline_Get_BBox(outline, &box);
  const double width = double(box.xMax - box.xMin), height = double(box.yMax - box.yMin);
  if (outline->n_contours < 1 || !(width > 0) || !(height > 0))
    throw InputError(letter_source + ": the glyph 'A' of " + font_file + " is empty");
  OutlineBuilder b;
  b.scale = 0.9 / std::max(width, height);
  b.centre_x = 0.5 * double(box.xMin + box.xMax);
  b.centre_y = 0.5 * double(box.yMin + box.yMax);
  const FT_Outline_Funcs funcs = {move_to, line_to, conic_to, cubic_to, 0, 0};
  if (FT_Outline_Decompose(outline, &funcs, &b))
    throw InputError(letter_source + ": FreeType cannot decompose the glyph 'A' of " + font_file);
  // Decomposition closes every contour back to its first point; polygons are implicitly closed.
  for (auto& contour : b.contours)
    if (contour.size() > 1 && contour.back() == contour.front()) contour.pop_back();
  return b.contours;
}

Problem generators::letter_a_case(int resolution) {
  const auto contours = models::letter_a_outline();
  Problem p;
  p.grid = unit_grid(2, resolution, letter_source);
  p.materials = {"background", "letter"};
  std::vector<double> area = winding_areas(p.grid, contours);
  // TrueType outlines run clockwise: orient so the letter counts positively.
  double total = 0;
  for (const double a : area) total += a;
  if (total < 0)
    for (double& a : area) a = -a;
  for (CellIndex c = 0; c < p.grid.cell_count(); ++c) {
    const double f = area[c] / p.grid.cell_volume(c);
    if (f < -1e-9 || f > 1 + 1e-9) {
      std::ostringstream msg;
      msg << letter_source << ": the glyph's contours overlap (winding fraction " << f
          << " in cell " << c << "); only non-overlapping contours are supported";
      throw InputError(msg.str());
    }
  }
  p.fractions = collect_fractions(
      p.grid, p.material_count(), [&](const CellCoord& c, std::vector<MaterialFraction>& out) {
        const double letter = area[p.grid.index(c)] / p.grid.cell_volume(c);
        out = {{0, 1 - letter}, {1, letter}};
      });
  return p;
}

}  // namespace vamir::cases
