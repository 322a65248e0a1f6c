// `vamir reconstruct FILE [--strategy explicit] -o MESH [--report R.json] [--trace T.csv]
//  [--truth SPEC ... [--samples-per-cell S]] [--seed S] [--D 5] [--alpha A] [--beta B] [--tau T]
//  [--max-sweeps N] [--tolerance E]
//  [--fields NAME,...] [--split-regions DIR [--split-format ply|obj|stl]] [--save-levelsets
//  OUT.vdb] [--time all|T1,T2,... -o OUT_{time}.vtp]`, or `vamir reconstruct FILE1 FILE2 ... |
//  SERIES.pvd -o OUT_{time}.vtp`: the facade's reconstruct (api/reconstruct.h) and its output
//  files, once or per step (series.h).
#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "commands.h"
#include "evolution_options.h"
#include "input.h"
#include "interrupt.h"
#include "output_paths.h"
#include "progress.h"
#include "report.h"
#include "series.h"
#include "truth_options.h"
#include "vamir/analysis/split_regions.h"
#include "vamir/error.h"
#include "vamir/output_transaction.h"
#include "vamir/vamir.h"

namespace vamir::cli {
namespace {

struct ReconstructArguments {
  std::vector<std::string> inputs;  ///< one input, or the steps of a series
  std::string input;                ///< the one being reconstructed
  std::string strategy = "explicit";
  std::string output;
  std::string report;
  std::string trace;
  std::string save_levelsets;
  ResultFileOptions result_file;
  std::string split_directory;
  std::string split_format = "ply";
  ReadOptions input_options;
  EvolutionArguments evolution;
  TruthArguments truth;
};

void check_outputs(const ReconstructArguments& args) {
  check_result_path(args.output, args.result_file);
  check_output_file("-o", args.output);
  if (!args.report.empty()) check_output_file("--report", args.report);
  if (!args.trace.empty()) check_output_file("--trace", args.trace);
  if (!args.save_levelsets.empty()) {
    if (args.strategy != "levelset") throw UsageError("--save-levelsets needs --strategy levelset");
    if (lower_extension(args.save_levelsets) != ".vdb")
      throw UsageError("--save-levelsets " + args.save_levelsets +
                       ": level sets are written as .vdb");
    check_output_file("--save-levelsets", args.save_levelsets);
  }
  if (!args.split_directory.empty()) {
    analysis::region_format_from_name(args.split_format);
    check_output_directory("--split-regions", args.split_directory);
  }
  std::vector<NamedPath> inputs;
  for (const std::string& input : args.inputs) inputs.push_back({"the input", input});
  check_distinct_paths(inputs, {{"-o", args.output},
                                {"--report", args.report},
                                {"--trace", args.trace},
                                {"--save-levelsets", args.save_levelsets},
                                {"--split-regions", args.split_directory}});
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Writes every output of one reconstruction into `outputs`, which the caller commits (with a
/// series' collection); returns the one-line summary to print once committed.
std::string reconstruct_one(const ReconstructArguments& args, const CLI::App& cmd,
                            OutputTransaction& outputs) {
  check_outputs(args);
  const std::string levelsets =
      args.save_levelsets.empty() ? "" : outputs.file(args.save_levelsets);
  const StrategyRegistry registry = default_registry({.save_levelsets = levelsets});
  ReconstructOptions options = evolution_options(args.evolution, cmd);
  options.strategy = args.strategy;
  options.registry = &registry;
  options.cancel = interrupt_flag();
  options.memory = args.input_options.memory;
  const ProgressBar progress(int(find_parameter(check_options(options), "max_sweeps").value_or(0)));
  options.progress = [&](const TracePoint& t) { progress(t); };

  auto start = std::chrono::steady_clock::now();
  ReadOptions read = args.input_options;
  read.memory.bytes_per_cell_after = reconstruct_bytes_per_cell;
  const Problem problem = read_problem(args.input, read);
  const double read_seconds = seconds_since(start);
  if (!args.split_directory.empty() && problem.grid.dimension != 3)
    throw UsageError("--split-regions writes closed surfaces of 3D regions; " + args.input +
                     " is 2D");
  check_result_path(args.output, args.result_file, &problem);
  std::optional<TruthSurface> truth;
  if (!args.truth.specs.empty())
    truth = read_truth(problem, args.truth.specs, args.input_options.memory);

  const ReconstructResult result = reconstruct(problem, options);
  progress.finish();

  start = std::chrono::steady_clock::now();
  throw_if_cancelled(options.cancel);
  if (!args.split_directory.empty()) {
    analysis::SplitOptions split;
    split.format = analysis::region_format_from_name(args.split_format);
    analysis::split_regions(result.reconstruction, outputs.directory(args.split_directory), split);
  }
  throw_if_cancelled(options.cancel);
  write_result(problem, result, outputs.file(args.output), args.result_file);
  if (!args.trace.empty()) write_trace(result.trace, outputs.file(args.trace));
  const double write_seconds = seconds_since(start);
  std::optional<InterfaceDistance> distance;
  if (truth)
    distance = interface_distance(problem.grid, result.reconstruction, *truth, args.truth.distance);

  if (!args.report.empty()) {
    nlohmann::json report = reconstruct_json(problem, result);
    report["input"] = args.input;
    report["output"] = args.output;
    report["seconds"]["read"] = read_seconds;
    report["seconds"]["write"] = write_seconds;
    if (distance) report["truth"] = distance_json(problem, *distance, args.truth.distance);
    outputs.write(args.report, [&](std::ostream& out) { out << std::setw(2) << report << "\n"; });
  }
  const Score& s = result.score;
  std::ostringstream summary;
  summary << args.output << ": " << s.faces << " faces, " << s.vertices << " vertices, "
          << result.iterations << " iterations; E = " << std::setprecision(4) << 100 * s.e_mixed
          << "% (metric), max " << 100 * s.e_max << "%, open edges " << s.open_edges << "\n";
  if (distance) print_distance(summary, problem, *distance);
  return summary.str();
}

/// One reconstruction, or one per step of a series (series.h).
void run_reconstruct(const ReconstructArguments& args, const CLI::App& cmd) {
  if (!is_series(args.inputs, args.input_options)) {
    ReconstructArguments one = args;
    one.input = args.inputs.front();
    // Every output is written under a temporary name and renamed into place only once all of
    // them are complete (output_transaction.h): a failure or a signal leaves the earlier files.
    OutputTransaction outputs;
    const std::string summary = reconstruct_one(one, cmd, outputs);
    outputs.commit(interrupt_flag());
    std::cout << summary;
    return;
  }
  run_series(args.inputs, args.input_options, {"", args.output, args.report, args.trace},
             [&](const SeriesInput& input, const SeriesStep& step, OutputTransaction& outputs) {
               ReconstructArguments one = args;
               one.input = input.path;
               one.input_options = input.options;
               one.output = step.output, one.report = step.report, one.trace = step.trace;
               return reconstruct_one(one, cmd, outputs);
             });
}

}  // namespace

void add_reconstruct_command(CLI::App& app) {
  auto args = std::make_shared<ReconstructArguments>();
  CLI::App* cmd = app.add_subcommand(
      "reconstruct", "Reconstruct smooth, volume-accurate interfaces from a fraction file");
  cmd->add_option("FILE", args->inputs,
                  "Fraction file (.vtk, .vti, .vtr, .vtu, their parallel .pv* indexes, .npy, .vdb) "
                  "or OpenFOAM case; several files, or a .pvd collection, are a series "
                  "(-o OUT_{time}.vtp)")
      ->required();
  add_input_options(cmd, args->input_options, TimeSeries::series);
  cmd->add_option("--strategy", args->strategy,
                  "Evolution strategy (" + comma_list(default_registry().names()) + ")")
      ->capture_default_str();
  cmd->add_option("-o,--output", args->output,
                  "Output mesh (.vtk/.vtp with front_material, back_material and cell_error; .ply; "
                  ".obj) or a .png picture")
      ->required();
  cmd->add_option("--report", args->report, "Write a JSON report (every figure from the metric)");
  cmd->add_option("--trace", args->trace,
                  "Write the convergence trace as CSV (sweep, the strategy's own error estimate)");
  cmd->add_option("--fields", args->result_file.fields,
                  "Cell fields of the input to interpolate onto the mesh's points (trilinear)")
      ->delimiter(',');
  cmd->add_option("--split-regions", args->split_directory,
                  "3D: also write one closed surface per material into this directory");
  cmd->add_option("--split-format", args->split_format,
                  "Format of --split-regions: ply, obj or stl")
      ->capture_default_str();
  cmd->add_option("--save-levelsets", args->save_levelsets,
                  "levelset: write the final level sets, one FloatGrid per material (.vdb)");
  add_evolution_options(cmd, args->evolution);
  add_truth_options(cmd, args->truth);
  cmd->callback([args, cmd] { run_reconstruct(*args, *cmd); });
}

}  // namespace vamir::cli
