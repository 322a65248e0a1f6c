// `vamir score FRACTIONS [MESH] [--region MATERIAL=FILE ...] [--truth SPEC ...]
// [--samples-per-cell S] [--spacing H..] [--origin X..] [--json]`
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.h"
#include "input.h"
#include "report.h"
#include "truth_options.h"
#include "vamir/analysis/region_surfaces.h"
#include "vamir/api/truth_files.h"
#include "vamir/error.h"
#include "vamir/meshio/reconstruction_io.h"
#include "vamir/metric/score.h"

namespace vamir::cli {
namespace {

struct ScoreArguments {
  std::string fractions;
  ReadOptions input;
  std::string mesh;
  std::vector<std::string> regions;
  TruthArguments truth;
  bool json = false;
};

MaterialId material_by_name_or_id(const Problem& problem, const std::string& key) {
  for (int m = 0; m < problem.material_count(); ++m)
    if (problem.materials[m] == key) return m;
  try {
    std::size_t used = 0;
    const int id = std::stoi(key, &used);
    if (used == key.size() && id >= 0 && id < problem.material_count()) return id;
  } catch (const std::exception&) {
  }
  throw UsageError("--region: no material '" + key + "' (known: " + comma_list(problem.materials) +
                   ")");
}

Reconstruction regions_reconstruction(const Problem& problem,
                                      const std::vector<std::string>& regions,
                                      const MemoryLimit& memory) {
  std::vector<Reconstruction> parts;
  std::vector<char> given(problem.material_count(), 0);
  for (const auto& region : regions) {
    const auto eq = region.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == region.size())
      throw UsageError("--region expects MATERIAL=FILE, got '" + region + "'");
    const MaterialId m = material_by_name_or_id(problem, region.substr(0, eq));
    if (given[m])
      throw UsageError("--region: material '" + problem.materials[m] + "' is given twice");
    given[m] = 1;
    const std::string path = region.substr(eq + 1);
    Reconstruction part = read_region(path, m, problem.grid.dimension, memory);
    // An inward-oriented surface would subtract its volume from the cells: refuse it.
    if (analysis::region_components(part, m).volume < 0)
      throw InputError(path +
                       ": the surface encloses a negative volume; its faces must be "
                       "oriented outward (reverse them)");
    parts.push_back(std::move(part));
  }
  Reconstruction merged = merge(std::move(parts));
  merged.materials = problem.materials;
  return merged;
}

// A mesh of another problem: the metric would score it by material number alone.
void check_mesh_fits(const Problem& problem, const Reconstruction& r, const ScoreArguments& args) {
  if (r.dimension != problem.grid.dimension)
    throw InputError(args.mesh + ": a " + std::to_string(r.dimension) + "D mesh, but " +
                     args.fractions + " is " + std::to_string(problem.grid.dimension) + "D");
  for (const Face& f : r.faces)
    for (const MaterialId m : {f.front, f.back})
      if (m >= problem.material_count())
        throw InputError(args.mesh + ": a face names material " + std::to_string(m) + ", but " +
                         args.fractions + " has " + std::to_string(problem.material_count()) +
                         " materials");
  if (!r.materials.empty() && r.materials != problem.materials)
    throw InputError(args.mesh + ": its materials (" + comma_list(r.materials) +
                     ") are not those of " + args.fractions + " (" + comma_list(problem.materials) +
                     ")");
}

void run_score(const ScoreArguments& args) {
  if (args.mesh.empty() == args.regions.empty())
    throw UsageError("score needs either a MESH file or --region MATERIAL=FILE options (not both)");
  const Problem problem = read_problem(args.fractions, args.input);
  const Reconstruction reconstruction =
      args.mesh.empty() ? regions_reconstruction(problem, args.regions, args.input.memory)
                        : read_reconstruction(args.mesh, args.input.memory);
  if (!args.mesh.empty()) check_mesh_fits(problem, reconstruction, args);
  const Score s = score(problem, reconstruction);
  std::optional<InterfaceDistance> distance;
  if (!args.truth.specs.empty())
    distance = interface_distance(problem.grid, reconstruction,
                                  read_truth(problem, args.truth.specs, args.input.memory),
                                  args.truth.distance);
  if (args.json) {
    nlohmann::json j = score_json(problem, s);
    if (distance) j["truth"] = distance_json(problem, *distance, args.truth.distance);
    std::cout << std::setw(2) << j << "\n";
  } else {
    std::cout << (args.mesh.empty() ? std::string("regions") : args.mesh) << " scored against "
              << args.fractions << ":\n";
    print_score(std::cout, problem, s);
    if (distance) print_distance(std::cout, problem, *distance);
  }
}

}  // namespace

void add_score_command(CLI::App& app) {
  auto args = std::make_shared<ScoreArguments>();
  CLI::App* cmd = app.add_subcommand(
      "score",
      "Score a reconstruction against fractions with the exact metric, from its faces alone");
  cmd->add_option("FRACTIONS", args->fractions, "Fraction file (.vtk, .vti, .vtr, .npy, .vdb)")
      ->required();
  add_input_options(cmd, args->input);
  cmd->add_option("MESH", args->mesh,
                  "Reconstruction file (.vtk/.vtp/.ply/.obj with front and back materials)");
  cmd->add_option(
      "--region", args->regions,
      "MATERIAL=FILE: a closed, outward-oriented surface of one material (OBJ, OFF, STL, "
      "PLY, VTK polydata); repeat for each material");
  add_truth_options(cmd, args->truth);
  cmd->add_flag("--json", args->json, "Print JSON");
  cmd->callback([args] { run_score(*args); });
}

}  // namespace vamir::cli
