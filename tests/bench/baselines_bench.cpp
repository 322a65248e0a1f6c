// Seconds per baseline on the paper's concentric spheres at 64^3 and 128^3: PLIC, the isosurface
// plain and iterated, and the discrete method (with the Seed's topology pipeline for scale).
// Each run also reports E (the metric's, percent) and the face count as counters.
#include <benchmark/benchmark.h>

#include <map>

#include "vamir/baselines/isosurface.h"
#include "vamir/baselines/plic.h"
#include "vamir/cases/cases.h"
#include "vamir/baselines/discrete.h"
#include "vamir/metric/score.h"
#include "vamir/topology/seed.h"

using namespace vamir;

namespace {

const Problem& spheres(int resolution) {
  static std::map<int, Problem> cache;
  auto it = cache.find(resolution);
  if (it == cache.end())
    it = cache.emplace(resolution, generate_case("spheres", {.resolution = resolution})).first;
  return it->second;
}

void report(benchmark::State& state, const Problem& p, const Reconstruction& r) {
  const Score s = score(p, r);
  state.counters["E_percent"] = 100 * s.e_mixed;
  state.counters["faces"] = double(s.faces);
  state.counters["open_edges"] = double(s.open_edges);
}

void BM_Plic(benchmark::State& state) {
  const Problem& p = spheres(int(state.range(0)));
  Reconstruction r;
  for (auto _ : state) r = plic(p);
  report(state, p, r);
}

void BM_Isosurface(benchmark::State& state) {
  const Problem& p = spheres(int(state.range(0)));
  Reconstruction r;
  for (auto _ : state) r = isosurface(p).reconstruction;
  report(state, p, r);
}

void BM_IsosurfaceIterated(benchmark::State& state) {
  const Problem& p = spheres(int(state.range(0)));
  Reconstruction r;
  for (auto _ : state) r = isosurface(p, {.iterations = 5, .damping = 0.4}).reconstruction;
  report(state, p, r);
}

void BM_Discrete(benchmark::State& state) {
  const Problem& p = spheres(int(state.range(0)));
  Reconstruction r;
  for (auto _ : state) r = discrete_reconstruction(p);
  report(state, p, r);
}

void BM_Seed(benchmark::State& state) {
  const Problem& p = spheres(int(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(seed(p));
}

}  // namespace

BENCHMARK(BM_Plic)->Arg(64)->Arg(128)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_Isosurface)->Arg(64)->Arg(128)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_IsosurfaceIterated)
    ->Arg(64)
    ->Arg(128)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK(BM_Discrete)->Arg(64)->Arg(128)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_Seed)->Arg(64)->Arg(128)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

BENCHMARK_MAIN();
