// `vamir stats MESH [--json] [--bins N] [--max-memory SIZE]`
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "limit_options.h"
#include "vamir/analysis/interface_stats.h"
#include "vamir/meshio/reconstruction_io.h"

namespace vamir::cli {
namespace {

struct StatsArguments {
  std::string mesh;
  analysis::InterfaceStatsOptions options;
  bool json = false;
  MemoryLimit memory;
};

std::string material_name(const analysis::InterfaceStats& s, MaterialId m) {
  if (m == outside_material) return "outside";
  return std::size_t(m) < s.materials.size() && !s.materials[m].empty()
             ? s.materials[m]
             : "material_" + std::to_string(m);
}

std::string quantile_key(double level) {
  return "p" + std::to_string(int(std::lround(100 * level)));
}

nlohmann::json distribution_json(const analysis::Distribution& d) {
  nlohmann::json j{{"count", d.count}, {"mean", d.mean}, {"min", d.min}, {"max", d.max}};
  for (std::size_t k = 0; k < analysis::distribution_levels.size(); ++k)
    j["quantiles"][quantile_key(analysis::distribution_levels[k])] = d.quantiles[k];
  j["histogram"] = {{"lo", d.histogram.lo}, {"hi", d.histogram.hi}, {"counts", d.histogram.counts}};
  return j;
}

nlohmann::json stats_json(const analysis::InterfaceStats& s) {
  nlohmann::json j;
  j["dimension"] = s.dimension;
  j["materials"] = nlohmann::json::array();
  for (const analysis::MaterialStats& m : s.material_stats)
    j["materials"].push_back({{"id", m.material},
                              {"name", material_name(s, m.material)},
                              {"volume", m.volume},
                              {"surface_area", m.surface_area},
                              {"boundary_area", m.boundary_area},
                              {"surface_components", m.surface_components},
                              {"solid_components", m.solid_components},
                              {"open_sides", m.open_sides}});
  j["interfaces"] = nlohmann::json::array();
  for (const analysis::InterfacePairStats& p : s.interfaces) {
    nlohmann::json e{
        {"a", p.a},
        {"b", p.b},
        {"names", {material_name(s, p.a), material_name(s, p.b)}},
        {"faces", p.faces},
        {s.dimension == 3 ? "area" : "length", p.area},
        {"components", p.components},
        {s.dimension == 3 ? "mean_curvature" : "curvature", distribution_json(p.mean_curvature)}};
    if (s.dimension == 3) e["gaussian_curvature"] = distribution_json(p.gaussian_curvature);
    j["interfaces"].push_back(e);
  }
  const analysis::MeshQuality& q = s.quality;
  j["quality"] = {{"faces", q.faces},
                  {"vertices", q.vertices},
                  {"degenerate_faces", q.degenerate_faces},
                  {"edge_length", distribution_json(q.edge_length)},
                  {"valence", distribution_json(q.valence)}};
  if (s.dimension == 3) {
    j["quality"]["min_angle_degrees"] = distribution_json(q.min_angle);
    j["quality"]["aspect_ratio"] = distribution_json(q.aspect_ratio);
  }
  return j;
}

void print_distribution(const char* what, const analysis::Distribution& d) {
  std::cout << "    " << what << ": ";
  if (d.count == 0) {
    std::cout << "no samples\n";
    return;
  }
  std::cout << "mean " << d.mean << ", median " << d.median() << ", 5%-95% [" << d.quantiles.front()
            << ", " << d.quantiles.back() << "], min " << d.min << ", max " << d.max << " ("
            << d.count << " samples)\n";
}

void print_text(const std::string& path, const analysis::InterfaceStats& s) {
  const bool solid = s.dimension == 3;
  std::cout << path << ": " << s.dimension << "D interface mesh, " << s.quality.faces << " faces, "
            << s.quality.vertices << " vertices\n"
            << std::setprecision(6) << "  materials:\n";
  for (const analysis::MaterialStats& m : s.material_stats)
    std::cout << "    " << std::left << std::setw(16) << material_name(s, m.material) << std::right
              << (solid ? " volume " : " area ") << std::setprecision(10) << m.volume
              << std::setprecision(6) << (solid ? ", surface " : ", perimeter ") << m.surface_area
              << " (" << m.boundary_area << " on the domain boundary), " << m.solid_components
              << " piece(s), " << m.surface_components << " boundary component(s)"
              << (m.open_sides ? ", NOT CLOSED: " + std::to_string(m.open_sides) + " open sides"
                               : "")
              << "\n";
  std::cout << "  interfaces:\n";
  for (const analysis::InterfacePairStats& p : s.interfaces) {
    std::cout << "  " << material_name(s, p.a) << " | " << material_name(s, p.b) << ": "
              << (solid ? "area " : "length ") << std::setprecision(10) << p.area
              << std::setprecision(6) << ", " << p.components << " component(s), " << p.faces
              << " faces\n";
    print_distribution(solid ? "mean curvature" : "curvature", p.mean_curvature);
    if (solid) print_distribution("Gaussian curvature", p.gaussian_curvature);
  }
  const analysis::MeshQuality& q = s.quality;
  std::cout << "  quality (" << q.degenerate_faces << " degenerate faces left out):\n";
  if (solid) {
    print_distribution("min angle (degrees)", q.min_angle);
    print_distribution("aspect ratio (circumradius / 2 inradius)", q.aspect_ratio);
  }
  print_distribution("edge length", q.edge_length);
  print_distribution("valence", q.valence);
}

void run_stats(const StatsArguments& args) {
  const Reconstruction r = read_reconstruction(args.mesh, args.memory);
  const analysis::InterfaceStats s = analysis::interface_stats(r, args.options);
  if (args.json)
    std::cout << std::setw(2) << stats_json(s) << "\n";
  else
    print_text(args.mesh, s);
}

}  // namespace

void add_stats_command(CLI::App& app) {
  auto args = std::make_shared<StatsArguments>();
  CLI::App* cmd = app.add_subcommand(
      "stats",
      "Interface statistics: area, components and curvature per material pair, volumes, quality");
  cmd->footer(
      "Curvature is sampled at the vertices inside each material pair's interface (not on junction "
      "curves or the domain boundary): mean curvature from the cotangent Laplacian, Gaussian "
      "curvature from the angle deficit, both over the mixed Voronoi area; positive where the "
      "interface bulges towards the higher material id. Means are area-weighted; quantiles count "
      "vertices.");
  cmd->add_option("MESH", args->mesh, "Reconstruction file (.vtk, .vtp, .ply, .obj)")->required();
  cmd->add_option("--bins", args->options.histogram_bins, "Histogram bins (JSON output)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd->add_flag("--json", args->json, "Print JSON (with histograms)");
  add_memory_option(cmd, args->memory);
  cmd->callback([args] { run_stats(*args); });
}

}  // namespace vamir::cli
