#include "report.h"

#include <algorithm>
#include <iomanip>

namespace vamir::cli {

nlohmann::json score_json(const Problem& problem, const Score& score) {
  nlohmann::json j;
  j["e_mixed"] = score.e_mixed;
  j["e_max"] = score.e_max;
  j["e_all"] = score.e_all;
  j["partition_defect"] = score.partition_defect;
  j["open_edges"] = score.open_edges;
  j["crack_measure"] = score.crack_measure;
  j["mixed_cells"] = score.mixed_cells;
  j["faces"] = score.faces;
  j["vertices"] = score.vertices;
  j["materials"] = nlohmann::json::array();
  for (std::size_t m = 0; m < score.materials.size(); ++m)
    j["materials"].push_back(
        {{"name", m < problem.materials.size() ? problem.materials[m] : std::to_string(m)},
         {"reconstructed_volume", score.materials[m].reconstructed},
         {"given_volume", score.materials[m].given}});
  return j;
}

void print_score(std::ostream& out, const Problem& problem, const Score& score) {
  out << std::setprecision(6) << "  E (mean over " << score.mixed_cells
      << " mixed cells of the max error): " << 100 * score.e_mixed << " %\n"
      << "  max error: " << 100 * score.e_max << " %, mean over all cells: " << 100 * score.e_all
      << " %\n"
      << "  partition defect: " << score.partition_defect << "\n"
      << "  open edges: " << score.open_edges << " (crack measure " << score.crack_measure << ")\n"
      << "  faces: " << score.faces << ", vertices: " << score.vertices << "\n";
  const std::size_t shown = std::min<std::size_t>(score.materials.size(), 32);
  for (std::size_t m = 0; m < shown; ++m)
    out << "    " << std::left << std::setw(16)
        << (m < problem.materials.size() ? problem.materials[m] : std::to_string(m)) << std::right
        << " volume " << std::setprecision(12) << score.materials[m].reconstructed << " (given "
        << score.materials[m].given << ")\n";
  if (shown < score.materials.size())
    out << "    ... " << score.materials.size() - shown << " more (see --json)\n";
}

nlohmann::json seed_statistics_json(int subdivisions, const SeedStatistics& s) {
  return {{"subdivisions", subdivisions},         {"mixed_cells", s.mixed_cells},
          {"marching_cells", s.marching_cells},   {"discrete_cells", s.discrete_cells},
          {"potts_sweeps", s.potts_sweeps},       {"bridged_islands", s.bridged_islands},
          {"bridge_subcells", s.bridge_subcells}, {"dropped_slivers", s.dropped_slivers}};
}

nlohmann::json cleaned_score_json(const Score& score) {
  return {{"e_mixed", score.e_mixed},
          {"e_max", score.e_max},
          {"e_all", score.e_all},
          {"mixed_cells", score.mixed_cells}};
}

nlohmann::json noise_floor_json(const Problem& problem, const NoiseFloorReport& report) {
  nlohmann::json j{{"noise_floor", report.noise_floor},
                   {"cleaned_cells", report.cleaned_cells},
                   {"mixed_made_pure", report.mixed_made_pure},
                   {"largest_set_aside", report.largest_set_aside},
                   {"set_aside", nlohmann::json::array()}};
  for (std::size_t m = 0; m < report.set_aside.size(); ++m)
    j["set_aside"].push_back(
        {{"name", m < problem.materials.size() ? problem.materials[m] : std::to_string(m)},
         {"volume", report.set_aside[m]}});
  return j;
}

nlohmann::json reconstruct_json(const Problem& problem, const ReconstructResult& result) {
  nlohmann::json report = score_json(problem, result.score);
  report["strategy"] = result.strategy;
  report["iterations"] = result.iterations;
  report["mean_normal_angle"] = result.mean_normal_angle;
  report["seed_mean_normal_angle"] = result.seed_mean_normal_angle;
  report["seed"] = seed_statistics_json(result.subdivisions, result.seed_statistics);
  report["cleaned"] = cleaned_score_json(result.cleaned_score);
  report["noise_floor"] = noise_floor_json(problem, result.noise_floor);
  for (const auto& [name, value] : result.parameters) report["parameters"][name] = value;
  const StageSeconds& seconds = result.seconds;
  report["seconds"] = {
      {"seed", seconds.seed}, {"evolve", seconds.evolve}, {"score", seconds.score}};
  for (const auto& [stage, s] : seconds.strategy) report["seconds"]["strategy"][stage] = s;
  return report;
}

}  // namespace vamir::cli

namespace vamir::cli {
namespace {

nlohmann::json figures_json(const DistanceFigures& f, double cell_width) {
  return {{"mean", f.mean},
          {"p95", f.p95},
          {"max", f.max},
          {"mean_cells", f.mean / cell_width},
          {"p95_cells", f.p95 / cell_width},
          {"max_cells", f.max / cell_width}};
}

std::string material_name(const Problem& problem, MaterialId m) {
  return m >= 0 && m < problem.material_count() ? problem.materials[m] : std::to_string(m);
}

nlohmann::json pair_json(const Problem& problem, const PairDistance& d, double cell_width) {
  nlohmann::json j{{"reconstructed_area", d.reconstructed_area},
                   {"true_area", d.true_area},
                   {"matched", d.matched},
                   {"samples", d.samples},
                   {"to_truth", figures_json(d.to_truth, cell_width)},
                   {"from_truth", figures_json(d.from_truth, cell_width)},
                   {"two_sided", figures_json(d.two_sided, cell_width)}};
  if (d.pair.first != outside_material)
    j["materials"] = {material_name(problem, d.pair.first), material_name(problem, d.pair.second)};
  return j;
}

void print_figures(std::ostream& out, const char* label, const DistanceFigures& f, double h) {
  out << "    " << std::left << std::setw(11) << label << std::right << std::setprecision(4)
      << " mean " << f.mean / h << ", p95 " << f.p95 / h << ", max " << f.max / h
      << " cell widths (" << std::setprecision(6) << f.mean << ", " << f.p95 << ", " << f.max
      << ")\n";
}

}  // namespace

nlohmann::json distance_json(const Problem& problem, const InterfaceDistance& distance,
                             const DistanceOptions& options) {
  nlohmann::json j{{"cell_width", distance.cell_width},
                   {"spacing", distance.spacing},
                   {"samples_per_cell", options.samples_per_cell},
                   {"unmatched_reconstructed_area", distance.unmatched_reconstructed_area},
                   {"unmatched_true_area", distance.unmatched_true_area},
                   {"all", pair_json(problem, distance.all, distance.cell_width)},
                   {"pairs", nlohmann::json::array()}};
  for (const PairDistance& d : distance.pairs)
    j["pairs"].push_back(pair_json(problem, d, distance.cell_width));
  return j;
}

void print_distance(std::ostream& out, const Problem& problem, const InterfaceDistance& distance) {
  const double h = distance.cell_width;
  out << std::setprecision(6) << "  distance to the truth (cell width " << h << ", "
      << distance.all.samples << " samples):\n";
  for (const PairDistance& d : distance.pairs) {
    out << "   " << material_name(problem, d.pair.first) << " | "
        << material_name(problem, d.pair.second);
    if (!d.matched) {
      out << ": only in the " << (d.reconstructed_area > 0 ? "reconstruction" : "truth")
          << " (area " << std::max(d.reconstructed_area, d.true_area) << ")\n";
      continue;
    }
    out << "\n";
    print_figures(out, "to truth", d.to_truth, h);
    print_figures(out, "from truth", d.from_truth, h);
    print_figures(out, "two-sided", d.two_sided, h);
  }
  if (distance.pairs.size() > 1 && distance.all.matched) {
    out << "   all pairs\n";
    print_figures(out, "two-sided", distance.all.two_sided, h);
  }
}

}  // namespace vamir::cli
