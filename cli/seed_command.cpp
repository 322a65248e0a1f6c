// `vamir seed FILE [--D 5] [--seed S] [--potts-sweeps N] -o MESH [--surfaces PREFIX] [--json]`
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "input.h"
#include "limit_options.h"
#include "output_paths.h"
#include "report.h"
#include "vamir/analysis/region_surfaces.h"
#include "vamir/analysis/split_regions.h"
#include "vamir/api/memory_estimate.h"
#include "vamir/error.h"
#include "vamir/io/fraction_io.h"
#include "vamir/meshio/reconstruction_io.h"
#include "vamir/output_transaction.h"
#include "vamir/stopwatch.h"
#include "vamir/topology/seed.h"
#include "vamir/topology/seed_mesh.h"

namespace vamir::cli {
namespace {

struct SeedArguments {
  std::string input;
  ReadOptions input_options;
  SeedOptions options;
  std::string output;
  std::string surfaces;
  std::string surface_format = "ply";
  bool json = false;
};

struct Timings {
  double read = 0, seed = 0, mesh = 0, write = 0;
};

// Writes every material's closed surface to PREFIX<material>.<format> in `outputs`; returns their
// components, by material id.
std::vector<analysis::RegionComponents> write_surfaces(const SeedArguments& args,
                                                       const Reconstruction& mesh,
                                                       OutputTransaction& outputs) {
  std::vector<analysis::RegionComponents> components;
  std::vector<MaterialId> written;
  std::vector<NamedPath> paths{{"-o", args.output}};
  for (MaterialId m = 0; m < MaterialId(mesh.materials.size()); ++m) {
    components.push_back(analysis::region_components(mesh, m));
    if (components.back().surface_components == 0) continue;
    written.push_back(m);
    paths.push_back({"--surfaces", args.surfaces + analysis::region_file_stem(mesh, m) + "." +
                                       args.surface_format});
  }
  check_distinct_paths({{"the input", args.input}}, paths);
  for (std::size_t i = 0; i < written.size(); ++i)
    analysis::write_region_surface(analysis::region_surface(mesh, written[i]),
                                   outputs.file(paths[i + 1].path));
  return components;
}

double share(CellIndex part, CellIndex whole) { return whole > 0 ? double(part) / whole : 0.0; }

nlohmann::json seed_json(const Seed& seed, const Reconstruction& mesh,
                         const std::vector<analysis::RegionComponents>& components,
                         const Timings& t) {
  const SeedStatistics& s = seed.statistics;
  nlohmann::json j = seed_statistics_json(seed.subdivisions, s);
  j["cells"] = seed.grid.cell_count();
  j["marching_share"] = share(s.marching_cells, s.mixed_cells);
  j["faces"] = mesh.faces.size();
  j["vertices"] = mesh.points.size();
  if (!components.empty()) {
    j["materials"] = nlohmann::json::array();
    for (std::size_t m = 0; m < components.size(); ++m)
      j["materials"].push_back({{"name", mesh.materials[m]},
                                {"surface_components", components[m].surface_components},
                                {"solid_components", components[m].solid_components},
                                {"volume", components[m].volume}});
  }
  j["seconds"] = {{"read", t.read}, {"seed", t.seed}, {"mesh", t.mesh}, {"write", t.write}};
  return j;
}

void print_text(const SeedArguments& args, const Seed& seed, const Reconstruction& mesh,
                const std::vector<analysis::RegionComponents>& components, const Timings& t) {
  const SeedStatistics& s = seed.statistics;
  std::cout << args.output << ": seed mesh of " << args.input << " (D = " << seed.subdivisions
            << ")\n"
            << std::setprecision(4) << "  mixed cells: " << s.mixed_cells << " of "
            << seed.grid.cell_count() << "\n"
            << "    set by rule-based marching: " << s.marching_cells << " ("
            << 100 * share(s.marching_cells, s.mixed_cells) << "%)\n"
            << "    set by the discretized boundary method: " << s.discrete_cells << " ("
            << 100 * share(s.discrete_cells, s.mixed_cells) << "%), " << s.potts_sweeps
            << " Potts sweeps, " << s.bridged_islands << " islands bridged (" << s.bridge_subcells
            << " subcells), " << s.dropped_slivers << " slivers dropped\n"
            << "  faces: " << mesh.faces.size() << ", vertices: " << mesh.points.size() << "\n";
  for (std::size_t m = 0; m < components.size(); ++m)
    std::cout << "  " << mesh.materials[m] << ": " << components[m].surface_components
              << " surface components, " << components[m].solid_components << " solid, volume "
              << std::setprecision(12) << components[m].volume << std::setprecision(4) << "\n";
  std::cout << std::setprecision(3) << "  seconds: read " << t.read << ", seed " << t.seed
            << ", mesh " << t.mesh << ", write " << t.write << "\n";
}

// Refuses an output name the mesh writer would refuse, before the work rather than after it.
void check_output(const std::string& path) {
  const MeshFormat format = mesh_format_from_path(path);
  if (format == MeshFormat::off || format == MeshFormat::stl)
    throw UsageError(path + ": OFF and STL hold no materials; write .vtk, .vtp, .ply or .obj");
}

void run_seed(const SeedArguments& args) {
  check_output(args.output);
  check_output_file("-o", args.output);
  if (!args.surfaces.empty()) check_output_file("--surfaces", args.surfaces + "material");
  check_distinct_paths({{"the input", args.input}}, {{"-o", args.output}});
  Stopwatch clock;
  Timings t;
  ReadOptions read = args.input_options;
  read.memory.bytes_per_cell_after = reconstruct_bytes_per_cell;
  const Problem problem = read_problem(args.input, read);
  ReconstructOptions estimate;
  estimate.seed = args.options;
  estimate.memory = args.input_options.memory;
  check_reconstruct_memory(problem, estimate);
  if (!args.surfaces.empty() && problem.grid.dimension != 3)
    throw UsageError("--surfaces writes closed 3D surfaces, but " + args.input + " is 2D");
  t.read = clock.lap();
  const Seed labels = seed(problem, args.options);
  t.seed = clock.lap();
  Reconstruction mesh = seed_mesh(labels);
  mesh.materials = problem.materials;
  t.mesh = clock.lap();
  // The mesh and the surfaces as one transaction (output_transaction.h).
  OutputTransaction outputs;
  write_reconstruction(mesh, outputs.file(args.output));
  std::vector<analysis::RegionComponents> components;
  if (!args.surfaces.empty()) components = write_surfaces(args, mesh, outputs);
  outputs.commit();
  t.write = clock.lap();
  if (args.json)
    std::cout << std::setw(2) << seed_json(labels, mesh, components, t) << "\n";
  else
    print_text(args, labels, mesh, components, t);
}

}  // namespace

void add_seed_command(CLI::App& app) {
  auto args = std::make_shared<SeedArguments>();
  CLI::App* cmd = app.add_subcommand(
      "seed", "Run the topology pipeline and write the blocky seed mesh between subcell labels");
  cmd->add_option("FILE", args->input, "Fraction file (.vtk, .vti, .vtr, .npy, .vdb)")->required();
  add_input_options(cmd, args->input_options);
  cmd->add_option("-D,--D,--subdivisions", args->options.subdivisions, "Subcells per cell axis")
      ->capture_default_str();
  add_seed_option(cmd, args->options.random_seed,
                  "Seed of the quenched Potts model's random choices");
  cmd->add_option("--potts-sweeps", args->options.max_sweeps, "Cap on quenched Potts sweeps")
      ->capture_default_str();
  cmd->add_option("--noise-floor", args->options.noise_floor,
                  "Fractions below this are solver haze and get no subcells (0 keeps every one)")
      ->capture_default_str();
  cmd->add_flag("--bridge-islands", args->options.bridge_islands,
                "Join the islands of spray, films and filaments thinner than a cell to their "
                "material by one-subcell bridges");
  cmd->add_option("-o,--output", args->output, "Output mesh (.vtk, .vtp, .ply or .obj)")
      ->required();
  cmd->add_option("--surfaces", args->surfaces,
                  "Also write each material's closed surface to PREFIX<material>.<format> and "
                  "report its components");
  cmd->add_option("--surface-format", args->surface_format, "Format of --surfaces")
      ->check(CLI::IsMember({"ply", "obj", "stl"}))
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "Print the statistics as JSON");
  cmd->callback([args] { run_seed(*args); });
}

}  // namespace vamir::cli
