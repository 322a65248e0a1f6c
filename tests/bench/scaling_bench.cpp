// The explicit strategy's cost by stage and resolution: `spheres` at each resolution given (default
// 32 64 128) with 1 and 2 threads, printing a table of wall seconds and peak memory (MiB) per
// stage: the Seed, the seed mesh, the evolution, the wall coarsening, the metric and writing the
// .vtp. Each stage's peak is the process's resident high-water mark during that stage (reset
// before it through /proc/self/clear_refs), so a stage's figure includes what earlier stages still
// hold. Also: E from the metric, the output's faces and bytes of peak per output face, and whether
// the 2-thread mesh equals the 1-thread one.
//
// Usage: scaling_bench [RESOLUTION...]
#include <tbb/global_control.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <string>
#include <unistd.h>
#include <vector>

#include "vamir/cases/cases.h"
#include "vamir/mesh/active_interface.h"
#include "vamir/mesh/explicit_strategy.h"
#include "vamir/mesh/flat_patch_coarsening.h"
#include "vamir/meshio/reconstruction_io.h"
#include "vamir/metric/score.h"
#include "vamir/topology/seed.h"
#include "vamir/topology/seed_mesh.h"

using namespace vamir;

namespace {

void reset_peak() { std::ofstream("/proc/self/clear_refs") << "5"; }

double peak_mib() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.0;
  return 0;
}

struct Stage {
  const char* name;
  double seconds = 0, mib = 0;
};

// Runs `work` as one stage: its wall time and the peak it reached.
Stage measure(const char* name, const std::function<void()>& work) {
  reset_peak();
  const auto start = std::chrono::steady_clock::now();
  work();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {name, seconds, peak_mib()};
}

struct Run {
  std::vector<Stage> stages;
  Reconstruction mesh;
  Score score;
  int sweeps = 0;
};

Run run(const Problem& problem, int threads, const std::string& path) {
  const tbb::global_control control(tbb::global_control::max_allowed_parallelism,
                                    std::size_t(threads));
  const mesh::ActiveInterfaceOptions options = mesh::explicit_options(EvolutionParameters{});
  Run r;
  Seed labels;
  Reconstruction initial;
  r.stages.push_back(measure("seed", [&] { labels = seed(problem); }));
  r.stages.push_back(measure("seed mesh", [&] { initial = seed_mesh(labels); }));
  labels = Seed{};
  r.stages.push_back(measure("evolution", [&] {
    mesh::ActiveInterfaceResult evolved =
        mesh::evolve_active_interface(problem, std::move(initial), options);
    r.mesh = std::move(evolved.mesh);
    r.sweeps = evolved.sweeps;
  }));
  r.stages.push_back(measure("walls", [&] { mesh::coarsen_walls(r.mesh, problem.grid); }));
  r.stages.push_back(measure("metric", [&] { r.score = score(problem, r.mesh); }));
  r.stages.push_back(measure("writing", [&] { write_reconstruction(r.mesh, path); }));
  return r;
}

bool same_mesh(const Reconstruction& a, const Reconstruction& b) {
  if (a.points.size() != b.points.size() || a.faces.size() != b.faces.size()) return false;
  for (std::size_t i = 0; i < a.points.size(); ++i)
    if (a.points[i].x != b.points[i].x || a.points[i].y != b.points[i].y ||
        a.points[i].z != b.points[i].z)
      return false;
  for (std::size_t f = 0; f < a.faces.size(); ++f)
    if (a.faces[f].vertex != b.faces[f].vertex || a.faces[f].front != b.faces[f].front ||
        a.faces[f].back != b.faces[f].back)
      return false;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> resolutions;
  for (int i = 1; i < argc; ++i) resolutions.push_back(std::atoi(argv[i]));
  if (resolutions.empty()) resolutions = {32, 64, 128};
  const std::string path = "/tmp/vamir_scaling_bench_" + std::to_string(getpid()) + ".vtp";
  std::printf("| spheres | threads | seed | seed mesh | evolution | walls | metric | writing |"
              " total | sweeps | E | faces | peak | bytes/face | same as 1 thread |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
              " --- | --- |\n");
  for (const int n : resolutions) {
    const Problem problem = generate_case("spheres", {.resolution = n});
    Reconstruction one_thread;
    for (const int threads : {1, 2}) {
      Run r = run(problem, threads, path);
      double total = 0, peak = 0;
      std::printf("| %d^3 | %d |", n, threads);
      for (const Stage& s : r.stages) {
        std::printf(" %.2f s, %.0f MiB |", s.seconds, s.mib);
        total += s.seconds;
        peak = std::max(peak, s.mib);
      }
      const double per_face = peak * 1024 * 1024 / double(r.score.faces);
      std::printf(" %.1f s | %d | %.5f%% | %lld | %.0f MiB | %.0f | %s |\n", total, r.sweeps,
                  100 * r.score.e_mixed, static_cast<long long>(r.score.faces), peak, per_face,
                  threads == 1 ? "-" : (same_mesh(one_thread, r.mesh) ? "yes" : "NO"));
      std::fflush(stdout);
      if (threads == 1) one_thread = std::move(r.mesh);
    }
  }
  std::remove(path.c_str());
  return 0;
}
