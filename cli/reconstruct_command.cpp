// `vamir reconstruct FILE [--strategy explicit] -o MESH [--report R.json] [--trace T.csv]
//  [--seed S] [--D 5] [--alpha A] [--beta B] [--tau T] [--max-sweeps N] [--tolerance E]
//  [--fields NAME,...] [--split-regions DIR [--split-format ply|obj|stl]] [--save-levelsets
//  OUT.vdb]`
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.h"
#include "evolution_options.h"
#include "input.h"
#include "report.h"
#include "strategies.h"
#include "vamir/atomic_file.h"
#include "vamir/error.h"
#include "vamir/meshio/field_interpolation.h"
#include "vamir/picture/picture.h"
#include "vamir/picture/render3d.h"
#include "vamir/topology/seed_mesh.h"
#include "vamir/analysis/split_regions.h"
#include "vamir/meshio/reconstruction_io.h"
#include "vamir/metric/score.h"
#include "vamir/topology/seed.h"

namespace vamir::cli {
namespace {

struct ReconstructArguments {
  std::string input;
  std::string strategy = "explicit";
  std::string output;
  std::string report;
  std::string trace;
  std::string save_levelsets;
  std::vector<std::string> fields;
  std::string split_directory;
  std::string split_format = "ply";
  InputOptions input_options;
  EvolutionArguments evolution;
};

class Stopwatch {
 public:
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return seconds;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

// Fails before any work when the mesh path's format cannot be written.
void check_output_format(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext != ".vtk" && ext != ".vtp" && ext != ".ply" && ext != ".obj" && ext != ".png")
    throw UsageError(
        "-o " + path + ": " +
        (ext.empty() ? "no extension to name the format" : "unknown output format '" + ext + "'") +
        " (known: .vtk, .vtp, .ply, .obj, .png)");
}

// An output path whose directory is missing fails before the run, not after minutes of it.
void check_output_directory(const std::string& option, const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent))
    throw UsageError(option + " " + path + ": the directory " + parent.string() +
                     " does not exist");
  if (std::filesystem::is_directory(path))
    throw UsageError(option + " " + path + ": is a directory, not a file name");
}

void check_outputs(const ReconstructArguments& args) {
  check_output_format(args.output);
  check_output_directory("-o", args.output);
  if (!args.report.empty()) check_output_directory("--report", args.report);
  if (!args.trace.empty()) check_output_directory("--trace", args.trace);
  if (!args.save_levelsets.empty()) {
    if (args.strategy != "levelset") throw UsageError("--save-levelsets needs --strategy levelset");
    if (lower_extension(args.save_levelsets) != ".vdb")
      throw UsageError("--save-levelsets " + args.save_levelsets +
                       ": level sets are written as .vdb");
    check_output_directory("--save-levelsets", args.save_levelsets);
  }
  if (!args.split_directory.empty()) {
    region_format_from_name(args.split_format);
    if (std::filesystem::exists(args.split_directory) &&
        !std::filesystem::is_directory(args.split_directory))
      throw UsageError("--split-regions " + args.split_directory +
                       ": exists and is not a directory");
  }
  const std::string ext = lower_extension(args.output);
  if (!args.fields.empty() && (ext == ".obj" || ext == ".png"))
    throw UsageError("--fields needs a mesh format that carries point data (.vtk, .vtp, .ply)");
  for (std::size_t i = 0; i < args.fields.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (args.fields[i] == args.fields[j])
        throw UsageError("--fields names '" + args.fields[i] + "' twice");
}

// A progress line on stderr, only when stderr is a terminal.
class Progress {
 public:
  explicit Progress(int total) : total_(total), enabled_(isatty(STDERR_FILENO) != 0) {}
  void operator()(const TracePoint& t) const {
    if (!enabled_) return;
    constexpr int width = 30;
    const int filled = total_ > 0 ? std::min(width, t.sweep * width / total_) : 0;
    std::fprintf(stderr, "\r[%s%s] sweep %d/%d  E ~ %.4f%% ", std::string(filled, '#').c_str(),
                 std::string(width - filled, ' ').c_str(), t.sweep, total_, 100 * t.error);
    std::fflush(stderr);
  }
  void finish() const {
    if (enabled_) std::fprintf(stderr, "\n");
  }

 private:
  int total_;
  bool enabled_;
};

void write_mesh(const Problem& problem, const Reconstruction& r, const Score& s,
                const ReconstructArguments& args) {
  const std::string& path = args.output;
  if (lower_extension(path) == ".png") {
    // 2D as the paper's Fig. 6 (materials filled, the interface drawn, the grid faint); 3D as a
    // headless picture coloured by material.
    if (r.dimension == 2)
      write_picture_2d(problem, r, path);
    else
      write_png(render_3d(r), path);
    return;
  }
  MeshWriteOptions options;
  if (lower_extension(path) != ".obj") {
    options.face_arrays.push_back({"cell_error", face_cell_values(problem.grid, r, s.cell_error)});
    options.point_arrays = interpolate_fields(problem, r, args.fields);
  }
  write_reconstruction(r, path, options);
}

void write_trace(const std::vector<TracePoint>& trace, const std::string& path) {
  write_atomically(path, [&](std::ostream& out) {
    out << "sweep,estimated_error\n" << std::setprecision(17);
    for (const TracePoint& t : trace) out << t.sweep << ',' << t.error << '\n';
  });
}

nlohmann::json seed_statistics_json(const Seed& seed) {
  const SeedStatistics& s = seed.statistics;
  return {{"subdivisions", seed.subdivisions},
          {"mixed_cells", s.mixed_cells},
          {"marching_cells", s.marching_cells},
          {"discrete_cells", s.discrete_cells},
          {"potts_sweeps", s.potts_sweeps}};
}

void run_reconstruct(ReconstructArguments& args, const CLI::App& cmd) {
  const EvolutionParameters parameters = evolution_parameters(args.evolution, cmd);
  check_outputs(args);
  const StrategyRegistry registry = strategy_registry({.save_levelsets = args.save_levelsets});
  const std::unique_ptr<Strategy> strategy = registry.create(args.strategy, parameters);

  Stopwatch clock;
  nlohmann::json seconds;
  const Problem problem = read_problem(args.input, args.input_options);
  seconds["read"] = clock.lap();
  if (!args.split_directory.empty() && problem.grid.dimension != 3)
    throw UsageError("--split-regions writes closed surfaces of 3D regions; " + args.input +
                     " is 2D");
  // Unknown field names fail here, before the evolution's minutes are spent.
  if (!args.fields.empty()) {
    Reconstruction empty;
    empty.dimension = problem.grid.dimension;
    interpolate_fields(problem, empty, args.fields);
  }

  SeedOptions seed_options;
  seed_options.subdivisions = parameters.subdivisions;
  seed_options.random_seed = parameters.random_seed;
  const Seed labels = seed(problem, seed_options);
  seconds["seed"] = clock.lap();

  int total_sweeps = 0;
  for (const auto& [name, value] : strategy->parameters())
    if (name == "max_sweeps") total_sweeps = int(value);
  const Progress progress(total_sweeps);
  StrategyResult result =
      strategy->evolve(problem, labels, [&](const TracePoint& t) { progress(t); });
  progress.finish();
  seconds["evolve"] = clock.lap();
  for (const auto& [stage, s] : result.stage_seconds) seconds["strategy"][stage] = s;
  result.reconstruction.materials = problem.materials;

  const Score s = score(problem, result.reconstruction);
  const double output_angle = mean_normal_angle(result.reconstruction);
  const double seed_angle = mean_normal_angle(seed_mesh(labels));
  seconds["score"] = clock.lap();

  // The region surfaces first: a region that cannot be split fails before any file is written.
  if (!args.split_directory.empty()) {
    SplitOptions split;
    split.format = region_format_from_name(args.split_format);
    split_regions(result.reconstruction, args.split_directory, split);
  }
  write_mesh(problem, result.reconstruction, s, args);
  if (!args.trace.empty()) write_trace(result.trace, args.trace);
  seconds["write"] = clock.lap();

  nlohmann::json report = score_json(problem, s);
  report["input"] = args.input;
  report["output"] = args.output;
  report["strategy"] = strategy->name();
  report["iterations"] = result.iterations;
  report["mean_normal_angle"] = output_angle;
  report["seed_mean_normal_angle"] = seed_angle;
  report["seed"] = seed_statistics_json(labels);
  for (const auto& [name, value] : strategy->parameters()) report["parameters"][name] = value;
  report["seconds"] = seconds;
  if (!args.report.empty())
    write_atomically(args.report,
                     [&](std::ostream& out) { out << std::setw(2) << report << "\n"; });

  std::cout << args.output << ": " << s.faces << " faces, " << s.vertices << " vertices, "
            << result.iterations << " iterations; E = " << std::setprecision(4) << 100 * s.e_mixed
            << "% (metric), max " << 100 * s.e_max << "%, open edges " << s.open_edges << "\n";
}

}  // namespace

void add_reconstruct_command(CLI::App& app) {
  auto args = std::make_shared<ReconstructArguments>();
  CLI::App* cmd = app.add_subcommand(
      "reconstruct", "Reconstruct smooth, volume-accurate interfaces from a fraction file");
  cmd->add_option("FILE", args->input, "Fraction file (.vtk, .vti, .vtr, .npy, .vdb)")->required();
  add_input_options(cmd, args->input_options);
  cmd->add_option("--strategy", args->strategy,
                  "Evolution strategy (" + comma_list(strategy_registry().names()) + ")")
      ->capture_default_str();
  cmd->add_option("-o,--output", args->output,
                  "Output mesh (.vtk/.vtp with front_material, back_material and cell_error; .ply; "
                  ".obj) or a .png picture")
      ->required();
  cmd->add_option("--report", args->report, "Write a JSON report (every figure from the metric)");
  cmd->add_option("--trace", args->trace,
                  "Write the convergence trace as CSV (sweep, the strategy's own error estimate)");
  cmd->add_option("--fields", args->fields,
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
  cmd->callback([args, cmd] { run_reconstruct(*args, *cmd); });
}

}  // namespace vamir::cli
