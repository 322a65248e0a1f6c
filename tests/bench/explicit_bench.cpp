// The explicit strategy's speed: vertex updates per second of the active interface, and the
// whole reconstruction (seed, seed mesh, evolution) of the spheres case at 64^3 and 128^3 with
// 1 and 2 threads, with the metric's E and the peak memory (getrusage) as counters.
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <tbb/global_control.h>

#include <map>
#include <string>

#include "vamir/cases/cases.h"
#include "vamir/mesh/active_interface.h"
#include "vamir/mesh/explicit_strategy.h"
#include "vamir/topology/seed_mesh.h"
#include "vamir/metric/score.h"
#include "vamir/topology/seed.h"

using namespace vamir;

namespace {

const Problem& cached_case(const std::string& name, int resolution) {
  static std::map<std::pair<std::string, int>, Problem> problems;
  auto it = problems.find({name, resolution});
  if (it == problems.end())
    it = problems.emplace(std::pair{name, resolution}, generate_case(name, {.resolution = resolution})).first;
  return it->second;
}

double peak_memory_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

// Sweeps of the active interface after the first coarsening: updates (attempted moves) per second.
void vertex_updates(benchmark::State& state) {
  const Problem& problem = cached_case("spheres", int(state.range(0)));
  const tbb::global_control threads(tbb::global_control::max_allowed_parallelism, std::size_t(state.range(1)));
  const Seed labels = seed(problem);
  mesh::ActiveInterface interface(problem, seed_mesh(labels));
  for (int i = 0; i < 5; ++i) interface.sweep(0.5, 0.75);
  while (interface.coarsen() > 0) {
  }
  std::int64_t updates = 0;
  for (auto _ : state) updates += interface.sweep(0.5, 0.75).attempted;
  state.counters["updates_per_second"] = benchmark::Counter(double(updates), benchmark::Counter::kIsRate);
  state.counters["vertices"] = double(interface.mesh().points.size());
}

void reconstruct_spheres(benchmark::State& state) {
  const Problem& problem = cached_case("spheres", int(state.range(0)));
  const tbb::global_control threads(tbb::global_control::max_allowed_parallelism, std::size_t(state.range(1)));
  const mesh::ExplicitStrategy strategy(EvolutionParameters{});
  StrategyResult result;
  for (auto _ : state) {
    const Seed labels = seed(problem);
    result = strategy.evolve(problem, labels);
  }
  const Score s = score(problem, result.reconstruction);
  state.counters["E_percent"] = 100 * s.e_mixed;
  state.counters["sweeps"] = result.iterations;
  state.counters["faces"] = double(s.faces);
  state.counters["open_edges"] = double(s.open_edges);
  state.counters["peak_MiB"] = peak_memory_mib();
}

}  // namespace

BENCHMARK(vertex_updates)->ArgsProduct({{32, 64}, {1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(reconstruct_spheres)
    ->ArgsProduct({{64, 128}, {1, 2}})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

BENCHMARK_MAIN();
