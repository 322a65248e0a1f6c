// The level-set strategy: seconds per evolution step on the spheres case (64^3 cells, D = R = 5),
// and whole runs of the paper's cases through seed + strategy + metric, reporting the metric's E,
// closure, components per material, stage times and the process's peak memory.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <chrono>
#include <string>

#include "vamir/cases/cases.h"
#include "vamir/levelset/levelset_strategy.h"
#include "vamir/analysis/region_surfaces.h"
#include "vamir/metric/score.h"
#include "vamir/topology/seed.h"

using namespace vamir;
using namespace vamir::analysis;
using namespace vamir::levelset;

namespace {

double peak_memory_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.0;  // Linux reports KiB
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// One evolution step per iteration on a case's seed.
void BM_LevelSetStep(benchmark::State& state, const std::string& name) {
  const Problem problem = generate_case(name);
  const Seed s = seed(problem);
  const auto start = std::chrono::steady_clock::now();
  LevelSetEvolution evolution(problem, s);
  const double setup = seconds_since(start);
  const LevelSetOptions options;
  for (auto _ : state) evolution.step(options.alpha, options.beta);
  const PartitionDiagnostics d = evolution.diagnostics();
  std::int64_t active = 0;
  for (std::int64_t a : d.active_voxels) active += a;
  state.counters["E"] = evolution.error();
  state.counters["setup_s"] = setup;
  state.counters["band_voxels"] = double(d.band_voxels);
  state.counters["active_voxels"] = double(active);
  state.counters["peak_MiB"] = peak_memory_mib();
}

// A whole run: seed, level-set strategy with its defaults, metric.
void BM_LevelSetCase(benchmark::State& state, const std::string& name) {
  const Problem problem = generate_case(name);
  for (auto _ : state) {
    auto start = std::chrono::steady_clock::now();
    const Seed s = seed(problem);
    const double seed_seconds = seconds_since(start);
    const LevelSetStrategy strategy{EvolutionParameters{}};
    const StrategyResult result = strategy.evolve(problem, s);
    start = std::chrono::steady_clock::now();
    const Score sc = score(problem, result.reconstruction);
    state.counters["score_s"] = seconds_since(start);
    state.counters["seed_s"] = seed_seconds;
    for (const auto& [stage, seconds] : result.stage_seconds) state.counters[stage + "_s"] = seconds;
    state.counters["steps"] = result.iterations;
    state.counters["E"] = sc.e_mixed;
    state.counters["E_max"] = sc.e_max;
    state.counters["open_edges"] = double(sc.open_edges);
    state.counters["defect"] = sc.partition_defect;
    state.counters["faces"] = double(sc.faces);
    for (MaterialId m = 0; m < problem.material_count(); ++m)
      state.counters["parts_" + problem.materials[m]] =
          region_components(result.reconstruction, m).solid_components;
  }
  state.counters["peak_MiB"] = peak_memory_mib();
}

BENCHMARK_CAPTURE(BM_LevelSetStep, spheres, std::string("spheres"))
    ->Unit(benchmark::kSecond)->Iterations(10)->UseRealTime();
BENCHMARK_CAPTURE(BM_LevelSetCase, junction, std::string("junction"))
    ->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK_CAPTURE(BM_LevelSetCase, letter_a, std::string("letter-a"))
    ->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK_CAPTURE(BM_LevelSetCase, sphere_box, std::string("sphere-box"))
    ->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK_CAPTURE(BM_LevelSetCase, spheres, std::string("spheres"))
    ->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
