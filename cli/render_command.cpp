// `vamir render FILE -o OUT.png [--color material|error] [--fractions F] [--width W] [--height H]
//  [--cutaway] [--boundary] [--no-grid] [--pixels-per-cell N] [--slice K] [--spacing..]
//  [--origin..]`
// FILE is a reconstruction (drawn in 2D or 3D) or a fraction file (its fractions drawn).
#include <algorithm>
#include <iostream>
#include <memory>

#include "commands.h"
#include "input.h"
#include "output_paths.h"
#include "vamir/error.h"
#include "vamir/meshio/field_interpolation.h"
#include "vamir/meshio/reconstruction_io.h"
#include "vamir/metric/score.h"
#include "vamir/picture/fraction_picture.h"
#include "vamir/picture/mesh_picture.h"
#include "vamir/picture/picture.h"
#include "vamir/picture/render3d.h"

namespace vamir::cli {
namespace {

struct RenderArguments {
  std::string input;
  std::string output;
  std::string color = "material";
  std::string fractions;
  ReadOptions input_options;
  Render3dOptions view;
  bool cutaway = false;
  bool boundary = false;
  bool no_grid = false;
  int pixels_per_cell = 24;
  int slice = -1;
  double error_scale_percent = 0;  ///< 0: the largest cell error
};

bool error_colour(const RenderArguments& args) { return args.color == "error"; }

// The error colour map's range, so the picture can be read: red is the largest value drawn, or
// the scale given (pictures compared side by side need one scale).
double print_error_scale(const RenderArguments& args, const std::vector<double>& values) {
  if (args.error_scale_percent > 0) {
    std::cout << "colour scale: blue 0 to red " << args.error_scale_percent
              << "% (--error-scale)\n";
    return args.error_scale_percent / 100;
  }
  const double largest = values.empty() ? 0 : *std::max_element(values.begin(), values.end());
  std::cout << "colour scale: blue 0 to red " << 100 * largest << "% (the largest cell error)\n";
  return 0;
}

Image render_mesh_2d(const RenderArguments& args, const Reconstruction& r) {
  PictureOptions o;
  o.pixels_per_cell = args.pixels_per_cell;
  o.grid = args.no_grid ? GridLines::hidden : GridLines::shown;
  if (args.fractions.empty()) {
    if (error_colour(args))
      throw UsageError("--color error needs --fractions (the metric's cell errors)");
    return render_mesh_2d(r);
  }
  const Problem problem = read_problem(args.fractions, args.input_options);
  if (!error_colour(args)) return render_2d(problem, r, o);
  const Score s = score(problem, r);
  o.coloring = PictureColoring::cell_error;
  o.error_max = print_error_scale(args, s.cell_error);
  return render_2d(problem, r, o, &s.cell_error);
}

Image render_mesh_3d(const RenderArguments& args, const ReconstructionFile& file) {
  Render3dOptions o = args.view;
  o.cutaway = args.cutaway ? Cutaway::octant : Cutaway::none;
  o.boundary = args.boundary ? BoundaryFaces::shown : BoundaryFaces::hidden;
  const Reconstruction& r = file.reconstruction;
  if (!error_colour(args)) return render_3d(r, o);
  o.coloring = SurfaceColoring::face_values;
  if (!args.fractions.empty()) {
    const Problem problem = read_problem(args.fractions, args.input_options);
    const std::vector<double> values =
        face_cell_values(problem.grid, r, score(problem, r).cell_error);
    o.error_max = print_error_scale(args, values);
    return render_3d(r, o, &values);
  }
  for (const DataArray& a : file.face_arrays)
    if (a.name == "cell_error") {
      o.error_max = print_error_scale(args, a.values);
      return render_3d(r, o, &a.values);
    }
  throw UsageError(args.input + " has no cell_error face array; give --fractions to score it");
}

void run_render(const RenderArguments& args) {
  if (lower_extension(args.output) != ".png")
    throw UsageError("-o " + args.output + ": render writes PNG pictures (.png)");
  check_output_file("-o", args.output);
  check_distinct_paths({{"the input", args.input}, {"--fractions", args.fractions}},
                       {{"-o", args.output}});
  Image image;
  if (is_reconstruction_file(args.input)) {
    const ReconstructionFile file = read_reconstruction_file(args.input, args.input_options.memory);
    image = file.reconstruction.dimension == 2 ? render_mesh_2d(args, file.reconstruction)
                                               : render_mesh_3d(args, file);
  } else {
    if (error_colour(args) || !args.fractions.empty())
      throw UsageError(args.input +
                       " is a fraction file: --color error and --fractions apply to meshes");
    FractionPictureOptions o;
    o.pixels_per_cell = args.pixels_per_cell;
    o.grid = args.no_grid ? GridLines::hidden : GridLines::shown;
    o.slice = args.slice;
    image = render_fractions(read_problem(args.input, args.input_options), o);
  }
  write_png(image, args.output);
  std::cout << args.output << ": " << image.width << " x " << image.height << " pixels";
  if (image.defect_pixels > 0)
    std::cout << ", " << image.defect_pixels
              << " pixels in no region or in several (regions not closed?)";
  std::cout << "\n";
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArguments>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Draw a reconstruction (2D or 3D) or a fraction file as a PNG picture");
  cmd->add_option(
         "FILE", args->input,
         "Reconstruction (.vtk/.vtp polydata, .ply, .obj) or fraction file (.vtk, .vti, .vtr, "
         ".npy, .vdb)")
      ->required();
  cmd->add_option("-o,--output", args->output, "Output picture (.png)")->required();
  cmd->add_option(
         "--color", args->color,
         "material: regions in categorical colours; error: the metric's per-cell error, blue "
         "to red (needs --fractions, or in 3D a cell_error face array in the mesh)")
      ->check(CLI::IsMember({"material", "error"}))
      ->capture_default_str();
  cmd->add_option(
      "--fractions", args->fractions,
      "Fraction file the mesh reconstructs: its grid is drawn (2D) and its cells scored "
      "for --color error");
  add_input_options(cmd, args->input_options);
  cmd->add_option("--pixels-per-cell", args->pixels_per_cell, "2D: pixels along a cell side")
      ->capture_default_str()
      ->check(CLI::Range(1, 1024));
  cmd->add_flag("--no-grid", args->no_grid, "2D: leave out the cell grid lines");
  cmd->add_option("--error-scale", args->error_scale_percent,
                  "--color error: the error at the red end, percent (default: the largest)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--slice", args->slice,
                  "3D fraction files: the z layer of cells drawn (-1: middle)")
      ->capture_default_str();
  cmd->add_option("--width", args->view.width, "3D: picture width in pixels")
      ->capture_default_str();
  cmd->add_option("--height", args->view.height, "3D: picture height in pixels")
      ->capture_default_str();
  cmd->add_option("--azimuth", args->view.azimuth_degrees,
                  "3D: camera azimuth, degrees from -y towards +x")
      ->capture_default_str();
  cmd->add_option("--elevation", args->view.elevation_degrees, "3D: camera elevation, degrees")
      ->capture_default_str();
  cmd->add_flag("--cutaway", args->cutaway, "3D: leave out the octant nearest the camera");
  cmd->add_flag("--boundary", args->boundary, "3D: also draw the faces on the domain boundary");
  cmd->callback([args] { run_render(*args); });
}

}  // namespace vamir::cli
