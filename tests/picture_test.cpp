// 2D pictures: region fill by winding, interface and grid lines, error pseudocolor, PNG output.
#include "vamir/picture/picture.h"

#include <gtest/gtest.h>
#include <png.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <utility>

#include "vamir/error.h"

using namespace vamir;

namespace {

constexpr int ppc = 24;  // pixels per unit cell in these tests: the 4x4 domain is 96 x 96 pixels

struct Pixel {
  int column, row;
};

/// The pixel holding world point (x, y) of the [0, 4]^2 domain (row 0 at the top).
Pixel pixel_at(double x, double y) { return {int(x * ppc), int((4 - y) * ppc)}; }

Rgb at(const Image& image, double x, double y) {
  const Pixel p = pixel_at(x, y);
  return image.at(p.column, p.row);
}

/// Builds a 2D reconstruction from directed segments, sharing points with equal coordinates.
class Builder {
 public:
  /// The segment a -> b with `right` on its right (its front: the normal (dy, -dx) points right)
  /// and `left` on its left (its back).
  void segment(Vec3 a, Vec3 b, MaterialId right, MaterialId left) {
    r_.faces.push_back({{point(a), point(b), point(b)}, right, left});
  }
  /// An open polyline with `right` on its right and `left` on its left.
  void chain(const std::vector<Vec3>& points, MaterialId right, MaterialId left) {
    for (std::size_t i = 0; i + 1 < points.size(); ++i)
      segment(points[i], points[i + 1], right, left);
  }
  /// A closed polygon with `inside` on its left (counter-clockwise) and `outside` on its right.
  void polygon(std::vector<Vec3> corners, MaterialId inside, MaterialId outside) {
    corners.push_back(corners.front());
    chain(corners, outside, inside);
  }
  Reconstruction result() const { return r_; }

 private:
  std::uint32_t point(Vec3 p) {
    const auto [it, added] = index_.try_emplace({p.x, p.y}, std::uint32_t(r_.points.size()));
    if (added) r_.points.push_back(p);
    return it->second;
  }

  Reconstruction r_{2, {}, {}, {}};
  std::map<std::pair<double, double>, std::uint32_t> index_;
};

double overlap(double lo, double hi, double a, double b) {
  return std::max(0.0, std::min(hi, b) - std::max(lo, a));
}

/// A 4 x 4 grid of unit cells with material 1 filling the box [x0, x1] x [y0, y1] inside
/// material 0, with the exact fractions.
Problem box_problem(double x0, double x1, double y0, double y1) {
  Problem p;
  p.grid = make_uniform_grid(2, {4, 4, 1}, {0, 0, 0}, {1, 1, 1});
  p.materials = {"outer", "box"};
  p.fractions = Fractions::from_dense(16, 2, [&](CellIndex c, int m) {
    const CellCoord ij = p.grid.coord(c);
    const double inside = overlap(ij[0], ij[0] + 1, x0, x1) * overlap(ij[1], ij[1] + 1, y0, y1);
    return m == 1 ? inside : 1 - inside;
  });
  return p;
}

Reconstruction box_reconstruction(double x0, double x1, double y0, double y1) {
  Builder b;
  b.polygon({{0, 0}, {4, 0}, {4, 4}, {0, 4}}, 0, outside_material);
  b.polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, 1, 0);
  return b.result();
}

// The rectangle [1.5, 2.5] x [2, 3.5]: in the top half, with edges on pixel boundaries.
Problem square_problem() { return box_problem(1.5, 2.5, 2, 3.5); }
Reconstruction square() { return box_reconstruction(1.5, 2.5, 2, 3.5); }

/// Four materials meeting at J = (2.3, 1.7): 0 bottom left, 1 bottom right, 2 top right, 3 top
/// left, separated by straight segments from J to the four sides.
Reconstruction junction() {
  const Vec3 j{2.3, 1.7}, top{2, 4}, bottom{2.8, 0}, left{0, 2.2}, right{4, 1.2};
  Builder b;
  b.segment(j, top, 2, 3);
  b.segment(j, right, 1, 2);
  b.segment(j, bottom, 0, 1);
  b.segment(j, left, 3, 0);
  const Vec3 corners[4] = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  b.segment(corners[0], bottom, outside_material, 0);
  b.segment(bottom, corners[1], outside_material, 1);
  b.segment(corners[1], right, outside_material, 1);
  b.segment(right, corners[2], outside_material, 2);
  b.segment(corners[2], top, outside_material, 2);
  b.segment(top, corners[3], outside_material, 3);
  b.segment(corners[3], left, outside_material, 3);
  b.segment(left, corners[0], outside_material, 0);
  return b.result();
}

Problem junction_problem() {
  Problem p;
  p.grid = make_uniform_grid(2, {4, 4, 1}, {0, 0, 0}, {1, 1, 1});
  p.materials = {"a", "b", "c", "d"};
  p.fractions = Fractions::from_dense(16, 4, [](CellIndex, int m) { return m == 0 ? 1.0 : 0.0; });
  return p;
}

PictureOptions without_grid() {
  PictureOptions o;
  o.grid = GridLines::hidden;
  return o;
}

std::filesystem::path output_dir() {
  const auto dir = std::filesystem::temp_directory_path() / "vamir_picture_test";
  std::filesystem::create_directories(dir);
  return dir;
}

Rgb blend(Rgb a, Rgb b, double t) {
  const auto channel = [t](int x, int y) { return std::uint8_t(std::lround(x + (y - x) * t)); };
  return {channel(a.r, b.r), channel(a.g, b.g), channel(a.b, b.b)};
}

void expect_near(Rgb actual, Rgb expected) {
  EXPECT_NEAR(actual.r, expected.r, 1);
  EXPECT_NEAR(actual.g, expected.g, 1);
  EXPECT_NEAR(actual.b, expected.b, 1);
}

}  // namespace

TEST(Picture, SquareFillsInsideAndOutside) {
  const Image image = render_2d(square_problem(), square(), without_grid());
  EXPECT_EQ(image.width, 96);
  EXPECT_EQ(image.height, 96);
  EXPECT_EQ(image.pixels.size(), 96u * 96u);
  EXPECT_EQ(image.defect_pixels, 0);
  EXPECT_EQ(at(image, 0.5, 0.5), material_color(0));
  EXPECT_EQ(at(image, 3.5, 3.8), material_color(0));
  EXPECT_EQ(at(image, 1.75, 2.6), material_color(1));
  EXPECT_EQ(at(image, 2.4, 3.4), material_color(1));
  // The domain boundary is not an interface: no line along it.
  EXPECT_EQ(image.at(0, 84), material_color(0));
  EXPECT_EQ(image.at(95, 0), material_color(0));
}

TEST(Picture, InterfaceLinesAreDarkAndTwoPixelsWide) {
  const Image image = render_2d(square_problem(), square(), without_grid());
  // The left side x = 1.5 is the boundary between pixel columns 35 and 36: both centres lie half
  // a pixel from it (full coverage), their neighbours 1.5 pixels (none).
  const int row = pixel_at(2, 2.75).row;
  EXPECT_EQ(image.at(34, row), material_color(0));
  EXPECT_EQ(image.at(35, row), line_color);
  EXPECT_EQ(image.at(36, row), line_color);
  EXPECT_EQ(image.at(37, row), material_color(1));
  // The top side y = 3.5 lies between rows 11 and 12.
  const int column = pixel_at(2, 2.75).column;
  EXPECT_EQ(image.at(column, 10), material_color(0));
  EXPECT_EQ(image.at(column, 11), line_color);
  EXPECT_EQ(image.at(column, 12), line_color);
  EXPECT_EQ(image.at(column, 13), material_color(1));
}

TEST(Picture, YAxisPointsUp) {
  // Material 1 fills the top half [0, 4] x [2, 4]; the interface y = 2 is between rows 47 and 48.
  Builder b;
  b.chain({{0, 2}, {0, 0}, {4, 0}, {4, 2}}, outside_material, 0);
  b.chain({{4, 2}, {4, 4}, {0, 4}, {0, 2}}, outside_material, 1);
  b.segment({4, 2}, {0, 2}, 1, 0);
  const Image image = render_2d(box_problem(0, 4, 2, 4), b.result(), without_grid());
  EXPECT_EQ(image.defect_pixels, 0);
  for (int column : {0, 50, 95}) {
    EXPECT_EQ(image.at(column, 0), material_color(1));
    EXPECT_EQ(image.at(column, 45), material_color(1));
    EXPECT_EQ(image.at(column, 50), material_color(0));
    EXPECT_EQ(image.at(column, 95), material_color(0));
  }
}

TEST(Picture, FourMaterialJunction) {
  const Image image = render_2d(junction_problem(), junction(), without_grid());
  EXPECT_EQ(image.defect_pixels, 0);
  EXPECT_EQ(at(image, 0.6, 0.6), material_color(0));
  EXPECT_EQ(at(image, 3.4, 0.5), material_color(1));
  EXPECT_EQ(at(image, 3.4, 3.4), material_color(2));
  EXPECT_EQ(at(image, 0.6, 3.4), material_color(3));
  EXPECT_EQ(at(image, 2.3, 1.7), line_color);
  // Every pixel is a mix of the four materials and the line colour, never of the outside.
  for (const Rgb c : image.pixels) EXPECT_NE(c, defect_color);
}

TEST(Picture, AntiAliasedBoundaryMixesBothMaterials) {
  // A vertical interface at x = 2 + 1/48, through the middle of pixel column 48; without lines
  // that column is the mean of both materials' colours.
  const double x = 2 + 0.5 / ppc;
  PictureOptions o = without_grid();
  o.line_width_px = 0;
  const Image image = render_2d(box_problem(x, 4, 0, 4), box_reconstruction(x, 4, 0, 4), o);
  EXPECT_EQ(image.defect_pixels, 0);
  expect_near(image.at(48, 30), blend(material_color(0), material_color(1), 0.5));
  EXPECT_EQ(image.at(47, 30), material_color(0));
  EXPECT_EQ(image.at(49, 30), material_color(1));
}

TEST(Picture, SliversThinnerThanASampleAreNoDefect) {
  // A vertical strip of material 1 narrower than a sample: both its sides cross each scanline
  // between the same two samples, so material 0 leaves and re-enters before the next sample.
  PictureOptions o = without_grid();
  o.line_width_px = 0;
  const double x = 2 + 0.1 / ppc;
  const Image image = render_2d(box_problem(x, x + 0.01 / ppc, 0, 4),
                                box_reconstruction(x, x + 0.01 / ppc, 0, 4), o);
  EXPECT_EQ(image.defect_pixels, 0);
  EXPECT_EQ(image.at(48, 30), material_color(0));
}

TEST(Picture, GridLinesAreFaint) {
  const Image image = render_2d(square_problem(), square());
  // The line x = 1 is the boundary of columns 23 and 24: each is half covered by a faint line.
  const int row = pixel_at(0.5, 0.5).row;
  const Rgb base = material_color(0);
  const Rgb shaded = image.at(23, row);
  EXPECT_EQ(image.at(24, row), shaded);
  EXPECT_LT(shaded.r, base.r);
  EXPECT_GT(shaded.r, base.r * 0.8);
  EXPECT_EQ(image.at(12, row), base);
  EXPECT_EQ(image.defect_pixels, 0);
}

TEST(Picture, CellErrorColoursMixedAndWrongCellsAndGreysExactOnes) {
  const Problem problem = square_problem();
  std::vector<double> error(16, 0.0);
  error[problem.grid.index({1, 2, 0})] = 0.5;   // mixed: half of material 1
  error[problem.grid.index({3, 3, 0})] = 0.25;  // pure in the problem, but wrong
  PictureOptions o = without_grid();
  o.coloring = PictureColoring::cell_error;
  o.error_max = 1;
  const Image image = render_2d(problem, square(), o, &error);
  EXPECT_EQ(error_color(0.5), (Rgb{0, 255, 0}));
  // Cells in their error colour whatever their material; pure exact cells grey.
  expect_near(at(image, 1.75, 2.6), error_color(0.5));
  expect_near(at(image, 3.5, 3.5), error_color(0.25));
  const Rgb grey{226, 226, 226};
  EXPECT_EQ(at(image, 0.5, 0.5), grey);
  // A mixed cell with zero error is blue.
  expect_near(at(image, 2.25, 3.25), error_color(0));

  o.error_max = 0;  // the largest error, 0.5, maps to red
  const Image scaled = render_2d(problem, square(), o, &error);
  expect_near(at(scaled, 1.75, 2.6), Rgb{255, 0, 0});
}

TEST(Picture, OpenRegionsShowDefects) {
  // Without the domain boundary, material 0 is not closed: outside the square it has winding 0.
  Builder b;
  b.polygon({{1.5, 2}, {2.5, 2}, {2.5, 3.5}, {1.5, 3.5}}, 1, 0);
  const Image image = render_2d(square_problem(), b.result(), without_grid());
  EXPECT_EQ(at(image, 0.5, 0.5), defect_color);
  EXPECT_EQ(at(image, 1.75, 2.6), material_color(1));
  EXPECT_GT(image.defect_pixels, 96 * 96 - 24 * 36 - 1);
}

TEST(Picture, SizeFollowsCellsAndIsCapped) {
  Problem p;
  p.grid = make_uniform_grid(2, {4, 2, 1}, {0, 0, 0}, {1, 2, 1});
  p.materials = {"a"};
  Builder b;
  b.polygon({{0, 0}, {4, 0}, {4, 4}, {0, 4}}, 0, outside_material);
  PictureOptions o;
  o.pixels_per_cell = 10;
  Image image = render_2d(p, b.result(), o);
  EXPECT_EQ(image.width, 40);  // 10 pixels along the shorter (x) side of a cell
  EXPECT_EQ(image.height, 40);
  o.max_side = 25;
  image = render_2d(p, b.result(), o);
  EXPECT_EQ(image.width, 25);
  EXPECT_EQ(image.height, 25);
  EXPECT_EQ(image.defect_pixels, 0);
}

TEST(Picture, SameImageForAnyThreadCount) {
  PictureOptions o;
  o.pixels_per_cell = 100;
  const Image many = render_2d(junction_problem(), junction(), o);
  const tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  const Image single = render_2d(junction_problem(), junction(), o);
  EXPECT_EQ(single.width, 400);
  EXPECT_EQ(many.pixels, single.pixels);
}

TEST(Picture, PngFileDecodesToTheSamePixels) {
  const std::string path = (output_dir() / "junction.png").string();
  const PictureOptions options;
  EXPECT_EQ(write_picture_2d(junction_problem(), junction(), path, options), 0);
  const Image expected = render_2d(junction_problem(), junction(), options);

  std::ifstream in(path, std::ios::binary);
  unsigned char signature[8] = {};
  in.read(reinterpret_cast<char*>(signature), 8);
  const unsigned char png_signature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  EXPECT_TRUE(std::equal(signature, signature + 8, png_signature));

  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_file(&png, path.c_str())) << png.message;
  EXPECT_EQ(int(png.width), expected.width);
  EXPECT_EQ(int(png.height), expected.height);
  png.format = PNG_FORMAT_RGB;
  std::vector<Rgb> decoded(std::size_t(png.width) * png.height);
  ASSERT_TRUE(png_image_finish_read(&png, nullptr, decoded.data(), 0, nullptr)) << png.message;
  EXPECT_EQ(decoded, expected.pixels);
}

TEST(Picture, WritesTheSquareWithErrorColoring) {
  const Problem problem = square_problem();
  std::vector<double> error(16, 0.0);
  error[problem.grid.index({1, 2, 0})] = 0.5;
  PictureOptions o;
  o.coloring = PictureColoring::cell_error;
  const auto path = output_dir() / "square_error.png";
  EXPECT_EQ(write_picture_2d(problem, square(), path.string(), o, &error), 0);
  EXPECT_GT(std::filesystem::file_size(path), 100u);
}

TEST(Picture, RejectsBadInput) {
  const Problem problem = square_problem();
  Reconstruction r3 = square();
  r3.dimension = 3;
  EXPECT_THROW(render_2d(problem, r3), UsageError);

  Reconstruction unknown = square();
  unknown.faces[0].back = 5;
  EXPECT_THROW(render_2d(problem, unknown), InputError);
  Reconstruction dangling = square();
  dangling.faces[0].vertex[1] = 99;
  EXPECT_THROW(render_2d(problem, dangling), InputError);
  Reconstruction infinite = square();
  infinite.points[0].x = INFINITY;
  EXPECT_THROW(render_2d(problem, infinite), InputError);

  PictureOptions o;
  o.pixels_per_cell = 0;
  EXPECT_THROW(render_2d(problem, square(), o), UsageError);
  o = {};
  o.coloring = PictureColoring::cell_error;
  EXPECT_THROW(render_2d(problem, square(), o), UsageError);
  const std::vector<double> short_errors(3, 0.0);
  EXPECT_THROW(render_2d(problem, square(), o, &short_errors), UsageError);

  const auto missing = output_dir() / "no_such_dir" / "x.png";
  EXPECT_THROW(write_picture_2d(problem, square(), missing.string()), InputError);
}

TEST(Palette, DistinctColorsAndDefectStandsOut) {
  for (MaterialId a = 0; a < 10; ++a)
    for (MaterialId b = a + 1; b < 10; ++b) EXPECT_NE(material_color(a), material_color(b));
  for (MaterialId m = 0; m < 2000; ++m) {
    const Rgb c = material_color(m);
    EXPECT_EQ(c, material_color(m));
    const int distance = std::abs(c.r - defect_color.r) + std::abs(c.g - defect_color.g) +
                         std::abs(c.b - defect_color.b);
    EXPECT_GT(distance, 60) << "material " << m;
  }
  EXPECT_EQ(error_color(0), (Rgb{0, 0, 255}));
  EXPECT_EQ(error_color(1), (Rgb{255, 0, 0}));
  EXPECT_EQ(error_color(2), (Rgb{255, 0, 0}));
}
