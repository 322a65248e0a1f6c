// `vamir generate CASE [--res N] [--materials K] [--seed S] -o FILE [--format F] [--layout L]`
// `vamir generate mesh --from SURFACE [--from SURFACE ...] [--res N] [--padding P | --grid G]
//  -o FILE`. FILE: .vtk, .vti, .vtr (fraction_io.h), .npy (npy_io.h) or .vdb (vdb_fractions.h).
#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>

#include "commands.h"
#include "input.h"
#include "limit_options.h"
#include "output_paths.h"
#include "vamir/cases/cases.h"
#include "vamir/cases/surface_fractions.h"
#include "vamir/error.h"
#include "vamir/io/fraction_io.h"
#include "vamir/meshio/reconstruction_io.h"

namespace vamir::cli {
namespace {

struct GenerateArguments {
  std::string name;
  CaseOptions options;
  std::vector<std::string> surfaces;  ///< mesh: the closed surfaces, one material each
  int padding = SurfaceGridOptions{}.padding;
  std::string grid;  ///< mesh: take the grid of this fraction file instead of fitting one
  std::string output;
  std::string format = "auto";
  std::string layout = "array_per_material";
};

constexpr const char* mesh_case = "mesh";

std::vector<std::string> generate_names() {
  std::vector<std::string> names = case_names();
  names.emplace_back(mesh_case);
  return names;
}

std::string case_list() {
  std::string text = "Cases:\n";
  for (const auto& name : case_names()) text += "  " + name + ": " + case_description(name) + "\n";
  return text + "  " + mesh_case +
         ": the exact fractions of closed, outward-oriented triangle meshes (--from, one material "
         "each, named after the file; OBJ, OFF, STL, PLY, VTK polydata) on a grid fitted around "
         "them, the rest `background` (default 64 cells along the longest axis)\n";
}

// Each --from file is a material named after its stem (meshio::read_region reads every format).
Problem surface_case(const GenerateArguments& args, const CLI::App& cmd) {
  std::vector<NamedSurface> surfaces;
  for (const std::string& path : args.surfaces)
    surfaces.push_back({std::filesystem::path(path).stem().string(), path,
                        read_region(path, 0, 3, args.options.memory)});
  if (!args.grid.empty()) {
    if (cmd.count("--res") > 0 || cmd.count("--padding") > 0)
      throw UsageError("--grid takes the whole grid from " + args.grid +
                       "; give it without --res and --padding");
    return surface_fractions(surfaces,
                             read_problem(args.grid, {.memory = args.options.memory}).grid);
  }
  SurfaceGridOptions grid;
  if (args.options.resolution > 0) grid.resolution = args.options.resolution;
  grid.padding = args.padding;
  grid.memory = args.options.memory;
  return surface_fractions(surfaces, grid);
}

/// One value when every axis has it, else the values joined by commas (as --spacing reads them).
std::string axis_list(const std::vector<double>& values) {
  std::ostringstream out;
  out << std::setprecision(17);
  const bool same =
      std::all_of(values.begin(), values.end(), [&](double v) { return v == values[0]; });
  for (std::size_t a = 0; a < (same ? 1 : values.size()); ++a) out << (a ? "," : "") << values[a];
  return out.str();
}

// A .npy file holds no grid geometry: say what reads it back onto the same grid.
void print_npy_geometry(const Grid& grid, const std::string& path) {
  const CellCoord n = grid.cells();
  std::vector<double> spacing, origin;
  for (int axis = 0; axis < grid.dimension; ++axis) {
    spacing.push_back((grid.nodes[axis].back() - grid.nodes[axis].front()) / n[axis]);
    origin.push_back(grid.nodes[axis].front());
  }
  std::cerr << "vamir: note: " << path << " holds no grid geometry; read it back with --spacing "
            << axis_list(spacing) << " --origin " << axis_list(origin) << "\n";
}

void run_generate(const GenerateArguments& args, const CLI::App& cmd) {
  const bool mesh = args.name == mesh_case;
  if (mesh == args.surfaces.empty())
    throw UsageError(mesh ? "generate mesh needs at least one --from SURFACE"
                          : "--from is only for generate mesh");
  if (!mesh && !args.grid.empty()) throw UsageError("--grid is only for generate mesh");
  check_output_file("-o", args.output);
  std::vector<NamedPath> inputs;
  for (const std::string& surface : args.surfaces) inputs.push_back({"--from", surface});
  if (!args.grid.empty()) inputs.push_back({"--grid", args.grid});
  check_distinct_paths(inputs, {{"-o", args.output}});
  const Problem problem = mesh ? surface_case(args, cmd) : generate_case(args.name, args.options);
  WriteOptions write;
  write.format = format_from_name(args.format);
  write.layout = layout_from_name(args.layout);
  write_problem(problem, args.output, write);
  if (lower_extension(args.output) == ".npy") print_npy_geometry(problem.grid, args.output);
}

}  // namespace

void add_generate_command(CLI::App& app) {
  auto args = std::make_shared<GenerateArguments>();
  CLI::App* cmd =
      app.add_subcommand("generate", "Write one of the paper's analytic cases as a fraction file");
  cmd->footer(case_list());
  cmd->add_option("CASE", args->name, "Case name (see the list below)")
      ->required()
      ->check(CLI::IsMember(generate_names()));
  cmd->add_option("--res", args->options.resolution,
                  "Cells per axis (0: the case's default; heightfield scales x and y)")
      ->check(CLI::Range(0, std::numeric_limits<int>::max()));
  cmd->add_option("--materials", args->options.materials,
                  "Number of materials for voronoi (0: default 8; at most " +
                      std::to_string(max_voronoi_sites) + ")")
      ->check(CLI::Range(0, std::numeric_limits<int>::max()));
  cmd->add_option("--from", args->surfaces,
                  "mesh: a closed surface file (repeat for more materials)");
  cmd->add_option("--padding", args->padding,
                  "mesh: cells of background beyond the surfaces on each side")
      ->check(CLI::Range(0, std::numeric_limits<int>::max()));
  add_seed_option(cmd, args->options.random_seed, "Random seed of the random cases (voronoi)");
  add_memory_option(cmd, args->options.memory);
  cmd->add_option("-o,--output", args->output,
                  "Output fraction file (.vtk, .vti, .vtr, .npy or .vdb)")
      ->required();
  std::vector<std::string> formats;
  for (const auto name : format_names()) formats.emplace_back(name);
  cmd->add_option(
         "--format", args->format,
         "File format and encoding of VTK files (auto: by extension, .vtk binary, .vti/.vtr raw "
         "appended; .npy and .vdb: auto only)")
      ->check(CLI::IsMember(formats));
  cmd->add_option("--layout", args->layout,
                  "array_per_material (one array vf_<name> each) or multi_component (one array "
                  "`fractions`)")
      ->check(CLI::IsMember({"array_per_material", "multi_component"}));
  cmd->add_option("--grid", args->grid,
                  "mesh: the grid of this fraction file (.vtk, .vti, .vtr, .vdb) instead of one "
                  "fitted around the surfaces");
  cmd->callback([args, cmd] { run_generate(*args, *cmd); });
}

}  // namespace vamir::cli
