// Pictures beyond the 2D reconstruction: headless 3D pictures, fraction pictures, convergence
// plots and trace files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "block_meshes.h"
#include "vamir/error.h"
#include "vamir/picture/fraction_picture.h"
#include "vamir/picture/plot.h"
#include "vamir/picture/render3d.h"

using namespace vamir;
namespace fs = std::filesystem;

namespace {

std::array<std::vector<double>, 3> lattice(int n) {
  std::array<std::vector<double>, 3> nodes;
  for (auto& axis : nodes)
    for (int i = 0; i <= n; ++i) axis.push_back(double(i) / n);
  return nodes;
}

/// Whether `c` is `base` scaled by one factor in (0, 1] (Lambert shading of a flat colour), to
/// rounding.
bool is_shade_of(Rgb c, Rgb base) {
  const double s = double(c.r + c.g + c.b) / (base.r + base.g + base.b);
  return s > 0 && s <= 1.0001 && std::abs(c.r - s * base.r) <= 1.5 &&
         std::abs(c.g - s * base.g) <= 1.5 && std::abs(c.b - s * base.b) <= 1.5;
}

std::int64_t count_pixels(const Image& image, const std::function<bool(Rgb)>& pick) {
  return std::count_if(image.pixels.begin(), image.pixels.end(), pick);
}

TEST(Render3d, HiddenDomainBoundaryShowsTheInterface) {
  // Material 0 below z = 1/2, material 1 above: from above, the viewer looks down at the plane
  // and sees the region behind it, material 0; material 1's colour never shows.
  const Reconstruction r = vamir::testing::block_reconstruction(
      lattice(2), [](int, int, int k) { return k == 0 ? 0 : 1; });
  Render3dOptions o;
  o.width = 200;
  o.height = 160;
  const Image image = render_3d(r, o);
  ASSERT_EQ(image.width, 200);
  ASSERT_EQ(image.height, 160);
  EXPECT_TRUE(is_shade_of(image.at(100, 80), material_color(0)));
  const std::int64_t plane =
      count_pixels(image, [](Rgb c) { return is_shade_of(c, material_color(0)); });
  EXPECT_GT(plane, 200 * 160 / 10);
  EXPECT_EQ(count_pixels(image,
                         [](Rgb c) {
                           return c != Rgb{255, 255, 255} && is_shade_of(c, material_color(1)) &&
                                  !is_shade_of(c, material_color(0));
                         }),
            0);
  EXPECT_EQ(image.at(0, 0), (Rgb{255, 255, 255}));  // background beyond the framed box
  // Deterministic.
  EXPECT_EQ(render_3d(r, o).pixels, image.pixels);

  // With the boundary shown the box's top (material 1 behind it) hides the plane.
  o.boundary = BoundaryFaces::shown;
  const Image box = render_3d(r, o);
  EXPECT_TRUE(is_shade_of(box.at(100, 80), material_color(1)));
}

TEST(Render3d, CutawayOpensTheInnerBlock) {
  // A block of material 1 ([1/4, 3/4]^3) in material 0. Whole, the view's centre shows the block;
  // with the near octant cut away it looks into the block at its far walls from inside, behind
  // which lies material 0.
  const auto inner = [](int i) { return i == 1 || i == 2; };
  const Reconstruction r = vamir::testing::block_reconstruction(
      lattice(4), [&](int i, int j, int k) { return inner(i) && inner(j) && inner(k) ? 1 : 0; });
  Render3dOptions o;
  o.width = o.height = 120;
  EXPECT_TRUE(is_shade_of(render_3d(r, o).at(60, 60), material_color(1)));
  o.cutaway = Cutaway::octant;
  EXPECT_TRUE(is_shade_of(render_3d(r, o).at(60, 60), material_color(0)));
}

TEST(Render3d, FaceValuesInPseudocolor) {
  const Reconstruction r = vamir::testing::block_reconstruction(
      lattice(2), [](int, int, int k) { return k == 0 ? 0 : 1; });
  Render3dOptions o;
  o.width = o.height = 64;
  o.coloring = SurfaceColoring::face_values;
  const std::vector<double> values(r.faces.size(), 0.25);
  o.error_max = 0.25;
  const Image red = render_3d(r, o, &values);
  EXPECT_TRUE(is_shade_of(red.at(32, 32), error_color(1)));
  o.error_max = 1;
  EXPECT_TRUE(is_shade_of(render_3d(r, o, &values).at(32, 32), error_color(0.25)));
  const std::vector<double> short_list(3, 0.0);
  EXPECT_THROW(render_3d(r, o, &short_list), UsageError);
  o.width = 4;
  EXPECT_THROW(render_3d(r, o, &values), UsageError);
  Reconstruction flat;
  flat.dimension = 2;
  EXPECT_THROW(render_3d(flat), UsageError);
}

TEST(FractionPicture, CellsBlendTheirMaterialsColours) {
  Problem p;
  p.grid = make_uniform_grid(2, {2, 1, 1}, {0, 0, 0}, {1, 1, 1});
  p.materials = {"a", "b"};
  p.fractions = Fractions::from_cells({{{0, 1.0}}, {{0, 0.5}, {1, 0.5}}});
  FractionPictureOptions o;
  o.pixels_per_cell = 20;
  o.grid = GridLines::hidden;
  const Image image = render_fractions(p, o);
  ASSERT_EQ(image.width, 40);
  ASSERT_EQ(image.height, 20);
  EXPECT_EQ(image.at(5, 10), material_color(0));
  const Rgb a = material_color(0), b = material_color(1), mixed = image.at(30, 10);
  EXPECT_NEAR(mixed.r, (a.r + b.r) / 2.0, 0.51);
  EXPECT_NEAR(mixed.g, (a.g + b.g) / 2.0, 0.51);
  EXPECT_NEAR(mixed.b, (a.b + b.b) / 2.0, 0.51);
  o.grid = GridLines::shown;
  const Image grid = render_fractions(p, o);
  EXPECT_LT(grid.at(19, 10).r, image.at(19, 10).r);  // the line between the two cells
  o.slice = 1;
  EXPECT_THROW(render_fractions(p, o), UsageError);
}

TEST(Plot, LogAxisCurveAndLabels) {
  PlotSeries s{"estimated_error", {}, {}};
  for (int i = 0; i <= 50; ++i) {
    s.x.push_back(i);
    s.y.push_back(0.2 * std::pow(0.9, i));
  }
  s.y[10] = 0;  // left out on the log axis
  PlotOptions o;
  o.title = "convergence";
  const Image image = plot_series({s}, o);
  ASSERT_EQ(image.width, o.width);
  ASSERT_EQ(image.height, o.height);
  const Rgb curve = material_color(0);
  EXPECT_GT(count_pixels(image, [&](Rgb c) { return c == curve; }), 200);
  const std::int64_t dark =
      count_pixels(image, [](Rgb c) { return c.r < 80 && c.g < 80 && c.b < 80; });
  EXPECT_GT(dark, 500);  // axes, ticks and text
  EXPECT_EQ(plot_series({s}, o).pixels, image.pixels);

  PlotSeries negative{"e", {1, 2}, {-1, 0}};
  EXPECT_THROW(plot_series({negative}), UsageError);
  o.y_scale = AxisScale::linear;
  EXPECT_NO_THROW(plot_series({negative}, o));
  o.font_file = "/nonexistent/font.ttf";
  EXPECT_THROW(plot_series({s}, o), InputError);
  EXPECT_THROW(plot_series({PlotSeries{"x", {1, 2}, {1}}}), UsageError);
}

TEST(Plot, TraceFiles) {
  const fs::path dir = fs::temp_directory_path() / ("vamir_render_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream((dir / name).string()) << text;
    return (dir / name).string();
  };
  const std::vector<PlotSeries> two = read_trace(
      write("two.csv", "sweep,estimated_error,metric\n0,0.5,0.4\n\n1,0.25,0.2\r\n2,1e-3,nan\n"));
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0].label, "estimated_error");
  EXPECT_EQ(two[1].label, "metric");
  EXPECT_EQ(two[0].x, (std::vector<double>{0, 1, 2}));
  EXPECT_EQ(two[0].y, (std::vector<double>{0.5, 0.25, 1e-3}));
  EXPECT_TRUE(std::isnan(two[1].y[2]));
  for (const auto& [name, text, expected] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"empty.csv", "", "header"},
           {"one.csv", "sweep\n1\n", "header"},
           {"fields.csv", "sweep,error\n1,2,3\n", "line 2 has 3 fields"},
           {"number.csv", "sweep,error\n1,0.5\n2,abc\n", "line 3: 'abc' is not a number"}}) {
    const std::string file = write(name, text);
    try {
      read_trace(file);
      ADD_FAILURE() << name;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(file + ": ", 0), 0u) << e.what();
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(read_trace((dir / "missing.csv").string()), InputError);
  fs::remove_all(dir);
}

}  // namespace
