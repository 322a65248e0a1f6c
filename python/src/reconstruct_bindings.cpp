// vamir.seed, vamir.reconstruct, vamir.compare, vamir.strategies: the facade's pipeline
// (api/reconstruct.h, strategy/compare.h) with the CLI's options as keywords, the GIL released
// and Ctrl-C stopping the run.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "interrupt.h"
#include "memory_limit.h"
#include "mesh_object.h"
#include "seed_object.h"
#include "vamir/analysis/region_surfaces.h"
#include "vamir/api/memory_estimate.h"
#include "vamir/api/registry.h"
#include "vamir/strategy/compare.h"
#include "vamir/topology/seed_mesh.h"

namespace vamir::python {
namespace {

// The evolution options of `vamir reconstruct` and `vamir compare` (cli/evolution_options.h):
// the seed seeds both the Seed's and the strategy's random choices.
struct RunArguments {
  int D = SeedOptions{}.subdivisions;
  std::uint64_t seed = SeedOptions{}.random_seed;
  std::optional<double> alpha, beta, tau, tolerance;
  std::optional<int> max_sweeps;
  double noise_floor = SeedOptions{}.noise_floor;
  bool bridge_islands = SeedOptions{}.bridge_islands;
  MemoryLimit memory{};  ///< the max_memory keyword

  SeedOptions seed_options() const {
    return {.subdivisions = D,
            .random_seed = seed,
            .noise_floor = noise_floor,
            .bridge_islands = bridge_islands};
  }
  EvolutionParameters parameters() const {
    return {.alpha = alpha,
            .beta = beta,
            .tau = tau,
            .tolerance = tolerance,
            .max_sweeps = max_sweeps,
            .random_seed = seed};
  }
  /// Throws, before the Seed, when the run's estimated peak (memory_estimate.h) exceeds memory.
  void check_memory(const Problem& problem) const {
    check_reconstruct_memory(problem,
                             {.seed = seed_options(), .evolution = parameters(), .memory = memory});
  }
};

py::dict seed_statistics(int subdivisions, const SeedStatistics& s) {
  py::dict d;
  d["subdivisions"] = subdivisions;
  d["mixed_cells"] = s.mixed_cells;
  d["marching_cells"] = s.marching_cells;
  d["discrete_cells"] = s.discrete_cells;
  d["potts_sweeps"] = s.potts_sweeps;
  d["bridged_islands"] = s.bridged_islands;
  d["bridge_subcells"] = s.bridge_subcells;
  d["dropped_slivers"] = s.dropped_slivers;
  return d;
}

py::dict parameter_dict(const ParameterList& parameters) {
  py::dict d;
  for (const auto& [name, value] : parameters) d[py::str(name)] = value;
  return d;
}

SeedObject make_seed(const Problem& problem, int D, std::uint64_t seed, int max_sweeps,
                     double noise_floor, bool bridge_islands,
                     std::optional<std::int64_t> max_memory) {
  SeedObject object;
  object.random_seed = seed;
  RunArguments estimate;
  estimate.D = D;
  estimate.memory = memory_limit(max_memory);
  estimate.check_memory(problem);
  py::gil_scoped_release release;
  object.seed = vamir::seed(problem, {.subdivisions = D,
                                      .random_seed = seed,
                                      .max_sweeps = max_sweeps,
                                      .noise_floor = noise_floor,
                                      .bridge_islands = bridge_islands});
  return object;
}

std::shared_ptr<MeshObject> run_reconstruct(std::shared_ptr<Problem> problem,
                                            const std::string& strategy, const RunArguments& a,
                                            const std::string& save_levelsets,
                                            py::object progress) {
  auto registry = std::make_shared<const StrategyRegistry>(
      default_registry({.save_levelsets = save_levelsets}));
  InterruptibleRun run(std::move(progress));
  ReconstructOptions options{.strategy = strategy,
                             .seed = a.seed_options(),
                             .evolution = a.parameters(),
                             .registry = registry.get(),
                             .progress = run.observer(),
                             .cancel = run.flag(),
                             .memory = a.memory};
  check_options(options);
  auto object = std::make_shared<MeshObject>();
  object->result = run.run([problem, registry, options] { return reconstruct(*problem, options); });
  object->problem = std::move(problem);
  return object;
}

py::dict comparison_row(const Problem& problem, ComparisonRow& row) {
  py::dict r = score_dict(problem, row.score);
  r["name"] = row.strategy;
  r["mean_normal_angle"] = row.mean_normal_angle;
  r["interface_mismatch"] = row.interface_mismatch;
  r["seconds"] = row.seconds;
  r["iterations"] = row.iterations;
  // Topology beside the volumes, as `vamir compare --json`: each region's connected pieces.
  py::list materials = r["materials"];
  for (MaterialId m = 0; m < problem.material_count(); ++m)
    materials[m]["components"] =
        analysis::region_components(row.reconstruction, m).solid_components;
  r["parameters"] = parameter_dict(row.parameters);
  r["mesh"] = wrap_mesh(std::move(row.reconstruction));
  return r;
}

py::list run_compare(std::shared_ptr<Problem> problem, const std::vector<std::string>& strategies,
                     const RunArguments& a) {
  auto registry = std::make_shared<const StrategyRegistry>(default_registry());
  InterruptibleRun run;
  ComparisonOptions options;
  options.strategies = strategies;
  options.seed = a.seed_options();
  options.parameters = a.parameters();
  options.keep_meshes = KeepMeshes::yes;  // for the components and the rows' meshes
  options.cancel = run.flag();
  a.check_memory(*problem);
  Comparison comparison = run.run(
      [problem, registry, options] { return compare_strategies(*problem, *registry, options); });
  py::list rows;
  for (ComparisonRow& row : comparison.rows) rows.append(comparison_row(*problem, row));
  return rows;
}

}  // namespace

py::dict reconstruct_report(const Problem& problem, const ReconstructResult& result) {
  py::dict report = score_dict(problem, result.score);
  report["strategy"] = result.strategy;
  report["iterations"] = result.iterations;
  report["mean_normal_angle"] = result.mean_normal_angle;
  report["seed_mean_normal_angle"] = result.seed_mean_normal_angle;
  report["seed"] = seed_statistics(result.subdivisions, result.seed_statistics);
  report["parameters"] = parameter_dict(result.parameters);
  // The noise floor's part of the report, as `vamir reconstruct --report` (cli/report.cpp).
  py::dict cleaned;
  cleaned["e_mixed"] = result.cleaned_score.e_mixed;
  cleaned["e_max"] = result.cleaned_score.e_max;
  cleaned["e_all"] = result.cleaned_score.e_all;
  cleaned["mixed_cells"] = result.cleaned_score.mixed_cells;
  report["cleaned"] = cleaned;
  const NoiseFloorReport& floor = result.noise_floor;
  py::dict haze;
  haze["noise_floor"] = floor.noise_floor;
  haze["cleaned_cells"] = floor.cleaned_cells;
  haze["mixed_made_pure"] = floor.mixed_made_pure;
  haze["largest_set_aside"] = floor.largest_set_aside;
  py::list set_aside;
  for (std::size_t m = 0; m < floor.set_aside.size(); ++m) {
    py::dict entry;
    entry["name"] = m < problem.materials.size() ? problem.materials[m] : std::to_string(m);
    entry["volume"] = floor.set_aside[m];
    set_aside.append(entry);
  }
  haze["set_aside"] = set_aside;
  report["noise_floor"] = haze;
  py::dict seconds;
  seconds["seed"] = result.seconds.seed;
  seconds["evolve"] = result.seconds.evolve;
  seconds["score"] = result.seconds.score;
  py::dict strategy;
  for (const auto& [stage, s] : result.seconds.strategy) strategy[py::str(stage)] = s;
  seconds["strategy"] = strategy;
  report["seconds"] = seconds;
  return report;
}

void bind_reconstruct(py::module_& m) {
  py::class_<SeedObject, std::shared_ptr<SeedObject>>(m, "Seed", R"doc(
The topology pipeline's result (paper sections 3 and 4): a material label for every subcell of
every mixed cell, the start of both evolutions. Made by vamir.seed.)doc")
      .def_property_readonly(
          "subdivisions", [](const SeedObject& s) { return s.seed.subdivisions; },
          "D, subcells per cell axis.")
      .def_property_readonly("random_seed", [](const SeedObject& s) { return s.random_seed; })
      .def_property_readonly(
          "statistics",
          [](const SeedObject& s) {
            return seed_statistics(s.seed.subdivisions, s.seed.statistics);
          },
          "As the report's `seed`: subdivisions, mixed, marching and discrete cells, Potts sweeps.")
      .def(
          "mesh", [](const SeedObject& s) { return wrap_mesh(seed_mesh(s.seed)); },
          "The blocky seed mesh on the subcell faces (topology/seed_mesh.h).");

  m.def("seed", &make_seed, py::arg("problem"), py::kw_only(),
        py::arg("D") = SeedOptions{}.subdivisions, py::arg("seed") = SeedOptions{}.random_seed,
        py::arg("max_sweeps") = SeedOptions{}.max_sweeps,
        py::arg("noise_floor") = SeedOptions{}.noise_floor,
        py::arg("bridge_islands") = SeedOptions{}.bridge_islands,
        py::arg("max_memory") = py::none(), R"doc(
Runs the topology pipeline: D subcells per cell axis (1 to 64; the paper's D = 5), seed the
quenched Potts model's random seed, max_sweeps its cap on sweeps, noise_floor the fraction below
which solver haze gets no subcells (0 keeps every fraction), bridge_islands whether islands of
spray and films thinner than a cell are joined to their material (as the CLI's --noise-floor and
--bridge-islands). max_memory: bytes the run may plan to hold, as the CLI's --max-memory (None:
80% of the available memory); a run whose estimated peak exceeds it raises ValueError before
the Seed.)doc");

  m.def(
      "strategies", [] { return default_registry().names(); },
      "The registered strategy names: explicit, levelset and the baselines.");

  m.def(
      "reconstruct",
      [](std::shared_ptr<Problem> problem, const std::string& strategy, int D, std::uint64_t seed,
         std::optional<double> alpha, std::optional<double> beta, std::optional<double> tau,
         std::optional<int> max_sweeps, std::optional<double> tolerance, double noise_floor,
         bool bridge_islands, const std::string& save_levelsets, py::object progress,
         std::optional<std::int64_t> max_memory) {
        if (!save_levelsets.empty() && strategy != "levelset")
          throw UsageError("save_levelsets needs strategy='levelset'");
        return run_reconstruct(std::move(problem), strategy,
                               {D, seed, alpha, beta, tau, tolerance, max_sweeps, noise_floor,
                                bridge_islands, memory_limit(max_memory)},
                               save_levelsets, std::move(progress));
      },
      py::arg("problem"), py::arg("strategy") = "explicit", py::kw_only(),
      py::arg("D") = SeedOptions{}.subdivisions, py::arg("seed") = SeedOptions{}.random_seed,
      py::arg("alpha") = py::none(), py::arg("beta") = py::none(), py::arg("tau") = py::none(),
      py::arg("max_sweeps") = py::none(), py::arg("tolerance") = py::none(),
      py::arg("noise_floor") = SeedOptions{}.noise_floor,
      py::arg("bridge_islands") = SeedOptions{}.bridge_islands, py::arg("save_levelsets") = "",
      py::arg("progress") = py::none(), py::arg("max_memory") = py::none(), R"doc(
Seeds `problem`, evolves the Seed with the named strategy and scores the result, as
`vamir reconstruct`; returns a vamir.Reconstruction whose `report` is the CLI's report.

strategy: one of vamir.strategies() (explicit, levelset, plic, isosurface, ...).
D: subcells per cell axis (the paper's 5); seed: every random choice's seed (1).
alpha, beta, tau, max_sweeps, tolerance: the strategy's weights, subdivision threshold, cap on
sweeps and stopping error (fraction units); None: the strategy's own defaults.
noise_floor, bridge_islands: as vamir.seed; with a floor, the report's `cleaned` and
`noise_floor` give the score against the cleaned fractions and what was set aside.
save_levelsets: levelset only, write the final level sets there (.vdb).
progress: called as progress(sweep, error) after every sweep with the strategy's own estimate;
an exception it raises stops the run. The GIL is released during the run; Ctrl-C raises
KeyboardInterrupt within a fraction of a second. Deterministic for any thread count.
max_memory: as vamir.seed.
Raises ValueError on an unknown strategy or a rejected parameter, or (vamir.InputError, the
CLI's message naming the estimate and the limit) when the estimated peak exceeds max_memory.)doc");

  m.def(
      "compare",
      [](std::shared_ptr<Problem> problem, std::optional<std::vector<std::string>> strategies,
         int D, std::uint64_t seed, std::optional<double> alpha, std::optional<double> beta,
         std::optional<double> tau, std::optional<int> max_sweeps, std::optional<double> tolerance,
         double noise_floor, bool bridge_islands, std::optional<std::int64_t> max_memory) {
        return run_compare(std::move(problem), strategies.value_or(std::vector<std::string>{}),
                           {D, seed, alpha, beta, tau, tolerance, max_sweeps, noise_floor,
                            bridge_islands, memory_limit(max_memory)});
      },
      py::arg("problem"), py::arg("strategies") = py::none(), py::kw_only(),
      py::arg("D") = SeedOptions{}.subdivisions, py::arg("seed") = SeedOptions{}.random_seed,
      py::arg("alpha") = py::none(), py::arg("beta") = py::none(), py::arg("tau") = py::none(),
      py::arg("max_sweeps") = py::none(), py::arg("tolerance") = py::none(),
      py::arg("noise_floor") = SeedOptions{}.noise_floor,
      py::arg("bridge_islands") = SeedOptions{}.bridge_islands, py::arg("max_memory") = py::none(),
      R"doc(
Runs each strategy (None: all, in registration order) from one Seed and scores each output with
the metric, as `vamir compare --json`: one dict per strategy with the score's keys, name,
mean_normal_angle (radians), interface_mismatch, seconds, iterations, parameters, each
material's `components`, and `mesh` (a vamir.Reconstruction). Options as vamir.reconstruct.)doc");
}

}  // namespace vamir::python
