// Time of the topology pipeline (the Seed, D = 5) on the paper's cases, with 1 and 2 threads,
// and how its mixed cells split between rule-based marching and the discretized boundary method.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <map>
#include <string>

#include "vamir/cases/cases.h"
#include "vamir/topology/seed.h"

using namespace vamir;

namespace {

const Problem& cached_case(const std::string& name, int resolution) {
  static std::map<std::pair<std::string, int>, Problem> problems;
  auto it = problems.find({name, resolution});
  if (it == problems.end())
    it = problems
             .emplace(std::pair{name, resolution}, generate_case(name, {.resolution = resolution}))
             .first;
  return it->second;
}

void seed_case(benchmark::State& state, const std::string& name) {
  const Problem& problem = cached_case(name, int(state.range(0)));
  const tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                                    std::size_t(state.range(1)));
  SeedStatistics st;
  for (auto _ : state) {
    const Seed s = seed(problem);
    st = s.statistics;
    benchmark::DoNotOptimize(s.subcell_labels.data());
  }
  const double mixed = double(st.mixed_cells);
  state.counters["mixed"] = mixed;
  state.counters["marching_share"] = st.marching_cells / mixed;
  state.counters["discrete_share"] = st.discrete_cells / mixed;
  state.counters["sweeps"] = st.potts_sweeps;
}

}  // namespace

BENCHMARK_CAPTURE(seed_case, spheres, std::string("spheres"))
    ->ArgsProduct({{64, 128}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(seed_case, sphere_box, std::string("sphere-box"))
    ->ArgsProduct({{64}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(seed_case, swirler, std::string("swirler"))
    ->ArgsProduct({{64, 128}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_MAIN();
