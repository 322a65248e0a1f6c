// `vamir compare FILE [--strategies a,b,...] [--truth SPEC ... [--samples-per-cell S]] [--json]
//  [--plot OUT.png] [--render DIR] [--seed S] [--D 5] [--alpha A] [--beta B] [--tau T]
//  [--max-sweeps N] [--tolerance E]`
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "commands.h"
#include "compare_table.h"
#include "evolution_options.h"
#include "input.h"
#include "interrupt.h"
#include "output_paths.h"
#include "report.h"
#include "truth_options.h"
#include "vamir/analysis/region_surfaces.h"
#include "vamir/api/memory_estimate.h"
#include "vamir/api/registry.h"
#include "vamir/api/truth_files.h"
#include "vamir/error.h"
#include "vamir/io/fraction_io.h"
#include "vamir/output_transaction.h"
#include "vamir/picture/chart.h"
#include "vamir/picture/picture.h"
#include "vamir/strategy/compare.h"

namespace vamir::cli {
namespace {

struct CompareArguments {
  std::string input;
  ReadOptions input_options;
  std::vector<std::string> strategies;
  bool json = false;
  std::string plot;
  std::string render;
  EvolutionArguments evolution;
  TruthArguments truth;
};

// Each row's distance to the truth, in row order (empty without --truth).
std::vector<InterfaceDistance> row_distances(const Problem& problem, const Comparison& c,
                                             const std::optional<TruthSurface>& truth,
                                             const DistanceOptions& options) {
  std::vector<InterfaceDistance> distances;
  if (truth)
    for (const ComparisonRow& row : c.rows)
      distances.push_back(interface_distance(problem.grid, row.reconstruction, *truth, options));
  return distances;
}

// All pairs pooled, two-sided, in cell widths: one line per strategy under the comparison table.
void print_distance_table(std::ostream& out, const Comparison& c,
                          const std::vector<InterfaceDistance>& distances) {
  out << "\ndistance to the truth, all pairs, two-sided (cell widths):\n"
      << "  strategy              mean        p95        max\n";
  for (std::size_t k = 0; k < c.rows.size(); ++k) {
    const DistanceFigures& f = distances[k].all.two_sided;
    const double h = distances[k].cell_width;
    out << "  " << std::left << std::setw(18) << c.rows[k].strategy << std::right
        << std::setprecision(4) << std::setw(10) << f.mean / h << " " << std::setw(10) << f.p95 / h
        << " " << std::setw(10) << f.max / h << "\n";
  }
}

nlohmann::json comparison_json(const Problem& problem, const Comparison& c,
                               const std::vector<InterfaceDistance>& distances,
                               const CompareArguments& args) {
  nlohmann::json j;
  j["input"] = args.input;
  const SeedStatistics& st = c.seed_statistics;
  j["seed"] = {{"subdivisions", c.subdivisions},      {"mixed_cells", st.mixed_cells},
               {"marching_cells", st.marching_cells}, {"discrete_cells", st.discrete_cells},
               {"potts_sweeps", st.potts_sweeps},     {"seconds", c.seed_seconds}};
  j["noise_floor"] = noise_floor_json(problem, c.noise_floor);
  j["strategies"] = nlohmann::json::array();
  for (std::size_t k = 0; k < c.rows.size(); ++k) {
    const ComparisonRow& row = c.rows[k];
    nlohmann::json r = score_json(problem, row.score);
    if (!distances.empty()) r["truth"] = distance_json(problem, distances[k], args.truth.distance);
    r["name"] = row.strategy;
    r["cleaned"] = cleaned_score_json(row.cleaned_score);
    r["mean_normal_angle"] = row.mean_normal_angle;
    r["interface_mismatch"] = row.interface_mismatch;
    r["seconds"] = row.seconds;
    r["iterations"] = row.iterations;
    // Topology beside the volumes: connected pieces of every material's region (region_components).
    for (MaterialId m = 0; m < problem.material_count(); ++m)
      r["materials"][m]["components"] =
          analysis::region_components(row.reconstruction, m).solid_components;
    for (const auto& [name, value] : row.parameters) r["parameters"][name] = value;
    j["strategies"].push_back(r);
  }
  return j;
}

void write_plot(const Comparison& c, const CompareArguments& args, OutputTransaction& outputs) {
  std::vector<ChartBar> bars;
  for (const ComparisonRow& row : c.rows) bars.push_back({row.strategy, row.score.e_mixed});
  ChartOptions options;
  options.title =
      "E per method (log scale): " + std::filesystem::path(args.input).filename().string();
  options.y_label = "E";
  write_png(log_bar_chart(bars, options), outputs.file(args.plot));
}

void write_renders(const Problem& problem, const Comparison& c, const CompareArguments& args,
                   OutputTransaction& outputs) {
  const std::filesystem::path directory = outputs.directory(args.render);
  std::vector<std::pair<std::string, Image>> strip;
  for (const ComparisonRow& row : c.rows) {
    const Image image = render_2d(problem, row.reconstruction);
    write_png(image, (directory / (row.strategy + ".png")).string());
    strip.emplace_back(row.strategy, image);
  }
  write_png(labelled_strip(strip), (directory / "compare.png").string());
}

void check_outputs(const CompareArguments& args) {
  if (!args.plot.empty() && lower_extension(args.plot) != ".png")
    throw UsageError("--plot " + args.plot + ": the chart is written as PNG; name it .png.");
  if (!args.plot.empty()) check_output_file("--plot", args.plot);
  if (!args.render.empty()) check_output_directory("--render", args.render);
  check_distinct_paths({{"the input", args.input}},
                       {{"--plot", args.plot}, {"--render", args.render}});
}

void run_compare(CompareArguments& args, const CLI::App& cmd) {
  const ReconstructOptions run = evolution_options(args.evolution, cmd);
  check_outputs(args);
  const StrategyRegistry registry = default_registry();

  ReadOptions read = args.input_options;
  read.memory.bytes_per_cell_after = reconstruct_bytes_per_cell;
  const Problem problem = read_problem(args.input, read);
  ReconstructOptions estimate = run;
  estimate.memory = args.input_options.memory;
  check_reconstruct_memory(problem, estimate);
  std::optional<TruthSurface> truth;
  if (!args.truth.specs.empty())
    truth = read_truth(problem, args.truth.specs, args.input_options.memory);
  if (!args.render.empty() && problem.grid.dimension != 2)
    throw UsageError("--render draws 2D problems only; " + args.input + " is 3D.");

  ComparisonOptions options;
  options.strategies = args.strategies;
  options.seed = run.seed;
  options.parameters = run.evolution;
  options.cancel = interrupt_flag();
  options.keep_meshes = KeepMeshes::yes;  // for the components and the pictures
  if (isatty(STDERR_FILENO) != 0)
    options.starting = [](const std::string& name) {
      std::fprintf(stderr, "running %s ...\n", name.c_str());
    };
  const Comparison comparison = compare_strategies(problem, registry, options);
  const auto distances = row_distances(problem, comparison, truth, args.truth.distance);

  // The chart and the pictures as one transaction (output_transaction.h).
  OutputTransaction outputs;
  if (!args.plot.empty()) write_plot(comparison, args, outputs);
  if (!args.render.empty()) write_renders(problem, comparison, args, outputs);
  outputs.commit(options.cancel);
  if (args.json) {
    std::cout << std::setw(2) << comparison_json(problem, comparison, distances, args) << "\n";
  } else {
    print_comparison_table(std::cout, comparison, args.input);
    if (truth) print_distance_table(std::cout, comparison, distances);
  }
}

}  // namespace

void add_compare_command(CLI::App& app) {
  auto args = std::make_shared<CompareArguments>();
  CLI::App* cmd = app.add_subcommand("compare",
                                     "Run every strategy and baseline from the same input and Seed "
                                     "and score each with the metric");
  cmd->add_option("FILE", args->input, "Fraction file (.vtk, .vti, .vtr, .npy, .vdb)")->required();
  add_input_options(cmd, args->input_options);
  cmd->add_option("--strategies", args->strategies,
                  "Comma-separated strategies to run, in order (default: all: " +
                      comma_list(default_registry().names()) + ")")
      ->delimiter(',');
  cmd->add_flag("--json", args->json, "Print JSON instead of the table");
  cmd->add_option("--plot", args->plot,
                  "Write E per method as a log-scale bar chart (PNG), as the paper's Table 2");
  cmd->add_option(
      "--render", args->render,
      "2D problems: write one picture per method and compare.png, side by side, into this folder");
  add_evolution_options(cmd, args->evolution);
  add_truth_options(cmd, args->truth);
  cmd->callback([args, cmd] { run_compare(*args, *cmd); });
}

}  // namespace vamir::cli
