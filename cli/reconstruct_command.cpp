// `vamir reconstruct FILE [--strategy explicit] -o MESH [--report R.json] [--trace T.csv]
//  [--seed S] [--D 5] [--alpha A] [--beta B] [--tau T] [--max-sweeps N] [--tolerance E]`
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.h"
#include "report.h"
#include "strategies.h"
#include "vamir/atomic_file.h"
#include "vamir/error.h"
#include "vamir/fraction_io.h"
#include "vamir/mesh/seed_mesh.h"
#include "vamir/reconstruction_io.h"
#include "vamir/score.h"
#include "vamir/seed.h"

namespace vamir::cli {
namespace {

struct ReconstructArguments {
  std::string input;
  std::string strategy = "explicit";
  std::string output;
  std::string report;
  std::string trace;
  EvolutionParameters parameters;
  // CLI11 binds plain values; the optionals are set from the ones given.
  double alpha = 0, beta = 0, tau = 0, tolerance = 0;
  int max_sweeps = 0;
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

std::string lower_extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// Fails before any work when the mesh path's format cannot be written.
void check_output_format(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == "png")
    throw UsageError("-o " + path + ": PNG pictures are not supported yet; write .vtk, .vtp, .ply or .obj.");
  if (ext != "vtk" && ext != "vtp" && ext != "ply" && ext != "obj")
    throw UsageError("-o " + path + ": unknown mesh format '." + ext +
                     "' (known: .vtk, .vtp, .ply, .obj).");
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

// Per face: the metric's cell error of the cell holding the face's centroid (for pseudocolor).
std::vector<double> face_cell_errors(const Grid& grid, const Reconstruction& r, const Score& s) {
  std::vector<double> values(r.faces.size());
  const int n = r.dimension == 3 ? 3 : 2;
  for (std::size_t f = 0; f < r.faces.size(); ++f) {
    Vec3 c;
    for (int k = 0; k < n; ++k) c += r.points[r.faces[f].vertex[k]];
    c *= 1.0 / n;
    const CellCoord cell{grid.locate(0, c.x), grid.locate(1, c.y),
                         grid.dimension == 3 ? grid.locate(2, c.z) : 0};
    values[f] = s.cell_error[grid.index(cell)];
  }
  return values;
}

void write_mesh(const Problem& problem, const Reconstruction& r, const Score& s, const std::string& path) {
  MeshWriteOptions options;
  if (lower_extension(path) != "obj")
    options.face_arrays.push_back({"cell_error", face_cell_errors(problem.grid, r, s)});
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
  if (cmd.count("--alpha")) args.parameters.alpha = args.alpha;
  if (cmd.count("--beta")) args.parameters.beta = args.beta;
  if (cmd.count("--tau")) args.parameters.tau = args.tau;
  if (cmd.count("--tolerance")) args.parameters.tolerance = args.tolerance;
  if (cmd.count("--max-sweeps")) args.parameters.max_sweeps = args.max_sweeps;
  check_output_format(args.output);
  const StrategyRegistry registry = strategy_registry();
  const std::unique_ptr<Strategy> strategy = registry.create(args.strategy, args.parameters);

  Stopwatch clock;
  nlohmann::json seconds;
  const Problem problem = read_fractions(args.input);
  seconds["read"] = clock.lap();

  SeedOptions seed_options;
  seed_options.subdivisions = args.parameters.subdivisions;
  seed_options.random_seed = args.parameters.random_seed;
  const Seed labels = seed(problem, seed_options);
  seconds["seed"] = clock.lap();

  int total_sweeps = 0;
  for (const auto& [name, value] : strategy->parameters())
    if (name == "max_sweeps") total_sweeps = int(value);
  const Progress progress(total_sweeps);
  StrategyResult result = strategy->evolve(problem, labels, [&](const TracePoint& t) { progress(t); });
  progress.finish();
  seconds["evolve"] = clock.lap();
  for (const auto& [stage, s] : result.stage_seconds) seconds["strategy"][stage] = s;
  result.reconstruction.materials = problem.materials;

  const Score s = score(problem, result.reconstruction);
  const double output_angle = mean_normal_angle(result.reconstruction);
  const double seed_angle = mean_normal_angle(seed_mesh(labels));
  seconds["score"] = clock.lap();

  write_mesh(problem, result.reconstruction, s, args.output);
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
    write_atomically(args.report, [&](std::ostream& out) { out << std::setw(2) << report << "\n"; });

  std::cout << args.output << ": " << s.faces << " faces, " << s.vertices << " vertices, "
            << result.iterations << " iterations; E = " << std::setprecision(4) << 100 * s.e_mixed
            << "% (metric), max " << 100 * s.e_max << "%, open edges " << s.open_edges << "\n";
}

}  // namespace

void add_reconstruct_command(CLI::App& app) {
  auto args = std::make_shared<ReconstructArguments>();
  CLI::App* cmd = app.add_subcommand(
      "reconstruct", "Reconstruct smooth, volume-accurate interfaces from a fraction file");
  cmd->add_option("FILE", args->input, "Fraction file (.vtk, .vti, .vtr)")->required();
  std::string known;
  for (const auto& name : strategy_registry().names()) known += (known.empty() ? "" : ", ") + name;
  cmd->add_option("--strategy", args->strategy, "Evolution strategy (" + known + ")")
      ->capture_default_str();
  cmd->add_option("-o,--output", args->output,
                  "Output mesh (.vtk/.vtp with front_material, back_material and cell_error; .ply; .obj)")
      ->required();
  cmd->add_option("--report", args->report, "Write a JSON report (every figure from the metric)");
  cmd->add_option("--trace", args->trace,
                  "Write the convergence trace as CSV (sweep, the strategy's own error estimate)");
  cmd->add_option("--seed", args->parameters.random_seed, "Seed of every random choice")
      ->capture_default_str();
  cmd->add_option("--D", args->parameters.subdivisions, "Subcells per cell axis (paper: D = 5)")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->add_option("--alpha", args->alpha, "Weight of the smoothing force (strategy default if unset)");
  cmd->add_option("--beta", args->beta, "Weight of the volume force (strategy default if unset)");
  cmd->add_option("--tau", args->tau, "Subdivision threshold (strategy default if unset)");
  cmd->add_option("--max-sweeps", args->max_sweeps, "Cap on sweeps (strategy default if unset)");
  cmd->add_option("--tolerance", args->tolerance,
                  "Stop when the error estimate reaches this, in fraction units (strategy default if unset)");
  cmd->callback([args, cmd] { run_reconstruct(*args, *cmd); });
}

}  // namespace vamir::cli
