// Throughput of the metric (triangles scored per second on a 128^3 grid, for tessellated spheres
// of 10k to 1M triangles) and of the clipping module (swept-volume sized tetrahedra per second).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>

#include "vamir/geometry/clip.h"
#include "vamir/metric/score.h"

using namespace vamir;

namespace {

constexpr int grid_cells = 128;

Grid unit_grid() {
  const double h = 1.0 / grid_cells;
  return make_uniform_grid(3, {grid_cells, grid_cells, grid_cells}, {0, 0, 0}, {h, h, h});
}

Face face(std::uint32_t a, std::uint32_t b, std::uint32_t c, MaterialId back, MaterialId front) {
  return {{a, b, c}, front, back};
}

// A UV sphere (material 0, `rings` latitude bands, 2 * rings longitudes: 4 rings (rings - 1)
// triangles) inside the unit cube (material 1), whose faces face the outside.
Reconstruction sphere_in_cube(int rings) {
  Reconstruction r;
  const Vec3 center{0.5003, 0.4991, 0.5007};
  const double radius = 0.4;
  const int slices = 2 * rings;
  r.points.push_back(center + Vec3{0, 0, -radius});
  for (int i = 1; i < rings; ++i) {
    const double theta = std::numbers::pi * i / rings;
    for (int j = 0; j < slices; ++j) {
      const double phi = 2 * std::numbers::pi * j / slices;
      r.points.push_back(center + Vec3{std::sin(theta) * std::cos(phi),
                                       std::sin(theta) * std::sin(phi), -std::cos(theta)} *
                                      radius);
    }
  }
  r.points.push_back(center + Vec3{0, 0, radius});
  const auto top = std::uint32_t(r.points.size() - 1);
  auto ring = [&](int i, int j) { return 1 + std::uint32_t((i - 1) * slices + (j % slices)); };
  for (int j = 0; j < slices; ++j) {
    r.faces.push_back(face(0, ring(1, j + 1), ring(1, j), 0, 1));
    r.faces.push_back(face(top, ring(rings - 1, j), ring(rings - 1, j + 1), 0, 1));
    for (int i = 1; i + 1 < rings; ++i) {
      r.faces.push_back(face(ring(i, j), ring(i, j + 1), ring(i + 1, j + 1), 0, 1));
      r.faces.push_back(face(ring(i, j), ring(i + 1, j + 1), ring(i + 1, j), 0, 1));
    }
  }
  const auto base = std::uint32_t(r.points.size());
  for (int i = 0; i < 8; ++i)
    r.points.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& q : quads) {
    r.faces.push_back(face(base + q[0], base + q[1], base + q[2], 1, outside_material));
    r.faces.push_back(face(base + q[0], base + q[2], base + q[3], 1, outside_material));
  }
  return r;
}

// rings for about 10k, 30k, 100k, 300k and 1M triangles.
void sphere_sizes(benchmark::internal::Benchmark* b) {
  for (int rings : {50, 87, 158, 274, 500}) b->Arg(rings);
}

void BM_RegionVolumes(benchmark::State& state) {
  const Grid grid = unit_grid();
  const Reconstruction r = sphere_in_cube(int(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(region_volumes(grid, r));
  state.SetItemsProcessed(state.iterations() * std::int64_t(r.faces.size()));
  state.counters["triangles"] = double(r.faces.size());
}
BENCHMARK(BM_RegionVolumes)
    ->Apply(sphere_sizes)
    ->Unit(benchmark::kMillisecond)
    ->MinWarmUpTime(1)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// The whole score (volumes, errors, open edges) against the sphere's own exact fractions.
void BM_Score(benchmark::State& state) {
  Problem problem;
  problem.grid = unit_grid();
  problem.materials = {"sphere", "rest"};
  const Reconstruction r = sphere_in_cube(int(state.range(0)));
  {
    const RegionVolumes v = region_volumes(problem.grid, r);
    std::vector<std::vector<MaterialFraction>> cells(problem.grid.cell_count());
    for (CellIndex c = 0; c < problem.grid.cell_count(); ++c)
      for (const auto& e : v.cell(c))
        cells[c].push_back({e.material, e.fraction / problem.grid.cell_volume(c)});
    problem.fractions = Fractions::from_cells(std::move(cells));
  }
  for (auto _ : state) benchmark::DoNotOptimize(score(problem, r));
  state.SetItemsProcessed(state.iterations() * std::int64_t(r.faces.size()));
  state.counters["triangles"] = double(r.faces.size());
}
BENCHMARK(BM_Score)
    ->Apply(sphere_sizes)
    ->Unit(benchmark::kMillisecond)
    ->MinWarmUpTime(1)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// Tetrahedra of the size the active interface sweeps (edges up to `range(0)` / 4 cells), at
// random places: most span 1 to 8 cells.
void BM_ClipTetrahedron(benchmark::State& state) {
  const Grid grid = unit_grid();
  const double h = 1.0 / grid_cells, size = h * double(state.range(0)) / 4;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> place(0.1, 0.9), offset(-size, size);
  std::vector<std::array<Vec3, 4>> tets(4096);
  for (auto& t : tets) {
    const Vec3 o{place(rng), place(rng), place(rng)};
    for (auto& p : t) p = o + Vec3{offset(rng), offset(rng), offset(rng)};
  }
  double sum = 0;
  std::int64_t visits = 0;
  for (auto _ : state) {
    for (const auto& t : tets)
      clip_tetrahedron(grid, t, [&](CellIndex, double v) {
        sum += v;
        ++visits;
      });
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations() * std::int64_t(tets.size()));
  state.counters["cells_per_tet"] = double(visits) / double(state.iterations() * tets.size());
}
BENCHMARK(BM_ClipTetrahedron)->Arg(1)->Arg(2)->Arg(4)->Arg(8);

}  // namespace

BENCHMARK_MAIN();
