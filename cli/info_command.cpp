// `vamir info FILE [--spacing H..] [--origin X..] [--json]`
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "input.h"
#include "vamir/problem.h"

namespace vamir::cli {
namespace {

struct InfoArguments {
  std::string path;
  ReadOptions input;
  bool json = false;
};

nlohmann::json info_json(const Problem& problem, const ProblemSummary& s) {
  nlohmann::json j;
  const CellCoord n = problem.grid.cells();
  j["dimension"] = problem.grid.dimension;
  j["cells"] = problem.grid.dimension == 3 ? nlohmann::json{n[0], n[1], n[2]} : nlohmann::json{n[0], n[1]};
  j["uniform"] = problem.grid.is_uniform();
  nlohmann::json spacing = nlohmann::json::array();
  for (int axis = 0; axis < problem.grid.dimension; ++axis)
    spacing.push_back((problem.grid.nodes[axis].back() - problem.grid.nodes[axis].front()) / n[axis]);
  j["mean_spacing"] = spacing;
  const Box b = problem.grid.bounds();
  j["bounds"] = {{b.lo.x, b.lo.y, b.lo.z}, {b.hi.x, b.hi.y, b.hi.z}};
  j["materials"] = nlohmann::json::array();
  for (int m = 0; m < problem.material_count(); ++m)
    j["materials"].push_back({{"name", problem.materials[m]}, {"volume", s.material_volumes[m]}});
  j["mixed_cells"] = s.mixed_cells;
  j["pure_cells"] = s.pure_cells;
  j["max_materials_per_cell"] = s.max_materials_per_cell;
  j["fields"] = nlohmann::json::array();
  for (const auto& f : problem.fields) j["fields"].push_back(f.name);
  return j;
}

void print_text(const std::string& path, const Problem& problem, const ProblemSummary& s) {
  const CellCoord n = problem.grid.cells();
  const double total = double(problem.grid.cell_count());
  std::cout << path << ": " << problem.grid.dimension << "D, " << n[0] << " x " << n[1];
  if (problem.grid.dimension == 3) std::cout << " x " << n[2];
  std::cout << " cells, " << (problem.grid.is_uniform() ? "uniform" : "rectilinear") << " spacing\n";
  const Box b = problem.grid.bounds();
  std::cout << std::setprecision(6) << "  domain: [" << b.lo.x << ", " << b.hi.x << "] x [" << b.lo.y
            << ", " << b.hi.y << "]";
  if (problem.grid.dimension == 3) std::cout << " x [" << b.lo.z << ", " << b.hi.z << "]";
  std::cout << "\n  materials: " << problem.material_count() << "\n";
  const int shown = std::min(problem.material_count(), 32);
  for (int m = 0; m < shown; ++m)
    std::cout << "    " << std::setw(3) << m << "  " << std::left << std::setw(16) << problem.materials[m]
              << std::right << " volume " << std::setprecision(12) << s.material_volumes[m] << "\n";
  if (shown < problem.material_count())
    std::cout << "    ... " << problem.material_count() - shown << " more (see --json)\n";
  std::cout << std::setprecision(4) << "  pure cells: " << s.pure_cells << " ("
            << 100.0 * s.pure_cells / total << "%), mixed cells: " << s.mixed_cells << " ("
            << 100.0 * s.mixed_cells / total << "%)\n"
            << "  max materials in one cell: " << s.max_materials_per_cell << "\n";
  for (const auto& f : problem.fields) std::cout << "  cell field: " << f.name << "\n";
}

void run_info(const InfoArguments& args) {
  const Problem problem = read_problem(args.path, args.input);
  const ProblemSummary s = summarize(problem);
  if (args.json)
    std::cout << std::setw(2) << info_json(problem, s) << "\n";
  else
    print_text(args.path, problem, s);
}

}  // namespace

void add_info_command(CLI::App& app) {
  auto args = std::make_shared<InfoArguments>();
  CLI::App* cmd = app.add_subcommand("info", "Describe a fraction file: grid, materials, mixed cells");
  cmd->add_option("FILE", args->path, "Fraction file (.vtk, .vti, .vtr, .npy, .vdb)")->required();
  add_input_options(cmd, args->input);
  cmd->add_flag("--json", args->json, "Print JSON");
  cmd->callback([args] { run_info(*args); });
}

}  // namespace vamir::cli
