// `vamir info FILE|CASE_DIR [--spacing H..] [--origin X..] [--time T] [--json]`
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

nlohmann::json cleanup_json(const ProblemRead& read) {
  const CleanupReport& c = *read.cleanup;
  return {{"time", read.time},
          {"processors", read.processors},
          {"cleanup",
           {{"changed_cells", c.changed_cells},
            {"clipped_cells", c.clipped_cells},
            {"renormalized_cells", c.renormalized_cells},
            {"max_change", c.max_change},
            {"max_outside", c.max_outside},
            {"max_sum_deviation", c.max_sum_deviation}}}};
}

/// What reading a case directory chose and changed: its time and the solver-tolerance cleanup.
void print_case(const ProblemRead& read) {
  const CleanupReport& c = *read.cleanup;
  std::cout << "  OpenFOAM case: time " << read.time;
  if (read.processors > 0) std::cout << ", " << read.processors << " processors";
  std::cout << std::setprecision(3) << "\n  solver-tolerance cleanup: " << c.changed_cells << " of "
            << c.cells << " cells changed, by at most " << c.max_change << " (fractions up to "
            << c.max_outside << " outside [0, 1], sums up to " << c.max_sum_deviation
            << " off 1)\n";
}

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
  const ProblemRead read = read_problem_with_report(args.path, args.input);
  const ProblemSummary s = summarize(read.problem);
  if (args.json) {
    nlohmann::json j = info_json(read.problem, s);
    const ValidationReport& v = read.problem.validation;
    j["validation"] = {{"changed_cells", v.changed_cells},
                       {"clipped_cells", v.clipped_cells},
                       {"renormalized_cells", v.renormalized_cells},
                       {"max_change", v.max_change}};
    if (read.cleanup) j["openfoam"] = cleanup_json(read);
    std::cout << std::setw(2) << j << "\n";
    return;
  }
  print_text(args.path, read.problem, s);
  const ValidationReport& v = read.problem.validation;
  std::cout << std::setprecision(3) << "  repaired within the solver tolerance: " << v.changed_cells
            << " cells (" << v.clipped_cells << " clipped, " << v.renormalized_cells
            << " renormalized), by at most " << v.max_change << "\n";
  if (read.cleanup) print_case(read);
}

}  // namespace

void add_info_command(CLI::App& app) {
  auto args = std::make_shared<InfoArguments>();
  CLI::App* cmd = app.add_subcommand("info", "Describe a fraction file: grid, materials, mixed cells");
  cmd->add_option("FILE", args->path,
                  "Fraction file (.vtk, .vti, .vtr, .vtu, .npy, .vdb) or OpenFOAM case directory")
      ->required();
  add_input_options(cmd, args->input);
  cmd->add_flag("--json", args->json, "Print JSON");
  cmd->callback([args] { run_info(*args); });
}

}  // namespace vamir::cli
