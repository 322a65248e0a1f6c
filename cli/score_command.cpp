// `vamir score FRACTIONS [MESH] [--region MATERIAL=FILE ...] [--spacing H..] [--origin X..] [--json]`
#include <iomanip>
#include <iostream>
#include <memory>

#include "commands.h"
#include "input.h"
#include "report.h"
#include "vamir/error.h"
#include "vamir/reconstruction_io.h"
#include "vamir/score.h"

namespace vamir::cli {
namespace {

struct ScoreArguments {
  std::string fractions;
  InputOptions input;
  std::string mesh;
  std::vector<std::string> regions;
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
  std::string known;
  for (const auto& name : problem.materials) known += (known.empty() ? "" : ", ") + name;
  throw UsageError("--region: no material '" + key + "' (known: " + known + ")");
}

Reconstruction regions_reconstruction(const Problem& problem, const std::vector<std::string>& regions) {
  std::vector<Reconstruction> parts;
  for (const auto& region : regions) {
    const auto eq = region.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == region.size())
      throw UsageError("--region expects MATERIAL=FILE, got '" + region + "'");
    const MaterialId m = material_by_name_or_id(problem, region.substr(0, eq));
    parts.push_back(read_region(region.substr(eq + 1), m, problem.grid.dimension));
  }
  Reconstruction merged = merge(std::move(parts));
  merged.materials = problem.materials;
  return merged;
}

void run_score(const ScoreArguments& args) {
  if (args.mesh.empty() == args.regions.empty())
    throw UsageError("score needs either a MESH file or --region MATERIAL=FILE options (not both)");
  const Problem problem = read_problem(args.fractions, args.input);
  const Reconstruction reconstruction =
      args.mesh.empty() ? regions_reconstruction(problem, args.regions) : read_reconstruction(args.mesh);
  const Score s = score(problem, reconstruction);
  if (args.json) {
    std::cout << std::setw(2) << score_json(problem, s) << "\n";
  } else {
    std::cout << (args.mesh.empty() ? std::string("regions") : args.mesh) << " scored against "
              << args.fractions << ":\n";
    print_score(std::cout, problem, s);
  }
}

}  // namespace

void add_score_command(CLI::App& app) {
  auto args = std::make_shared<ScoreArguments>();
  CLI::App* cmd = app.add_subcommand(
      "score", "Score a reconstruction against fractions with the exact metric, from its faces alone");
  cmd->add_option("FRACTIONS", args->fractions, "Fraction file (.vtk, .vti, .vtr, .npy, .vdb)")->required();
  add_input_options(cmd, args->input);
  cmd->add_option("MESH", args->mesh,
                  "Reconstruction file (.vtk/.vtp polydata with front_material/back_material)");
  cmd->add_option("--region", args->regions,
                  "MATERIAL=FILE: a closed, outward-oriented surface of one material (OBJ, OFF, STL, "
                  "VTK polydata); repeat for each material");
  cmd->add_flag("--json", args->json, "Print JSON");
  cmd->callback([args] { run_score(*args); });
}

}  // namespace vamir::cli
