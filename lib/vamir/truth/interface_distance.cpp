#include "vamir/truth/interface_distance.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "vamir/error.h"
#include "vamir/truth/detail/face_tree.h"
#include "vamir/truth/detail/surface_samples.h"

namespace vamir::inline truth {
namespace {

using detail::FaceTree;
using detail::Samples;
using detail::TreeFace;

// One pair's pieces on one side.
struct Side {
  std::vector<TreeFace> faces;
  std::vector<TruthSphere> spheres;
};

struct PairSides {
  Side reconstructed, truth;
};

// Distances and weights of one sample set.
struct Measured {
  std::vector<double> distance, weight;
};

void add_faces(const Reconstruction& mesh, const std::string& what,
               std::map<MaterialPair, PairSides>& pairs, Side PairSides::*side) {
  const auto n = std::uint32_t(mesh.points.size());
  for (const Face& f : mesh.faces) {
    const MaterialPair pair = face_pair(f.front, f.back);
    if (pair.first == outside_material) continue;
    for (const std::uint32_t v : f.vertex)
      if (v >= n)
        throw UsageError(what + ": a face names vertex " + std::to_string(v) + " of " +
                         std::to_string(n));
    const Vec3& a = mesh.points[f.vertex[0]];
    const Vec3& b = mesh.points[f.vertex[1]];
    (pairs[pair].*side).faces.push_back({a, b, mesh.dimension == 2 ? b : mesh.points[f.vertex[2]]});
  }
}

std::map<MaterialPair, PairSides> pair_sides(const Reconstruction& reconstruction,
                                             const TruthSurface& truth) {
  std::map<MaterialPair, PairSides> pairs;
  add_faces(reconstruction, "the reconstruction", pairs, &PairSides::reconstructed);
  add_faces(truth.mesh, "the truth", pairs, &PairSides::truth);
  for (const TruthSphere& s : truth.spheres) {
    const MaterialPair pair = face_pair(s.inside, s.outside);
    if (pair.first != outside_material) pairs[pair].truth.spheres.push_back(s);
  }
  return pairs;
}

Samples side_samples(const Side& side, int dimension, double spacing) {
  Samples samples;
  detail::sample_faces(side.faces, spacing, samples);
  for (const TruthSphere& s : side.spheres) detail::sample_sphere(s, dimension, spacing, samples);
  return samples;
}

// The distance from each sample to the nearest piece of `target`, in parallel into fixed slots.
Measured measure(Samples samples, const Side& target) {
  const FaceTree tree(target.faces);
  Measured m{std::vector<double>(samples.points.size()), std::move(samples.weights)};
  tbb::parallel_for(std::size_t(0), samples.points.size(), [&](std::size_t i) {
    const Vec3& p = samples.points[i];
    double d = tree.distance(p);
    for (const TruthSphere& s : target.spheres) d = std::min(d, sphere_distance(s, p));
    m.distance[i] = d;
  });
  return m;
}

// The least distance with at least `target` of the weight at or below it, `max` when rounding
// leaves the weights short of it: a weighted quickselect, expected linear time. Sorting instead
// (each sample four times, in its pair's sets and in the pooled ones) took four fifths of
// `score --truth` on a 2M-face PLIC mesh. Sequential, so the same for any thread count.
double weighted_quantile(std::vector<std::pair<double, double>> v, long double target, double max) {
  auto lo = v.begin(), hi = v.end();
  long double below = 0;  // the weight before lo, whose distances are all <= those in [lo, hi)
  while (hi - lo > 1) {
    const auto mid = lo + (hi - lo) / 2;
    std::nth_element(lo, mid, hi);
    long double left = 0;
    for (auto it = lo; it != mid; ++it) left += it->second;
    if (below + left >= target) {
      hi = mid;
    } else if (below + left + mid->second >= target) {
      return mid->first;
    } else {
      below += left + mid->second;
      lo = mid + 1;
    }
  }
  return lo != hi && below + lo->second >= target ? lo->first : max;
}

// Weighted mean, 95th percentile (the least distance with 95% of the weight at or below it) and
// maximum; sums in sample order, so the figures do not depend on the thread count.
DistanceFigures figures(const std::vector<const Measured*>& sets) {
  std::size_t count = 0;
  for (const Measured* m : sets) count += m->distance.size();
  if (count == 0) return {};
  std::vector<std::pair<double, double>> all;
  all.reserve(count);
  long double sum = 0, total = 0;
  double max = 0;
  for (const Measured* m : sets)
    for (std::size_t i = 0; i < m->distance.size(); ++i) {
      const double d = m->distance[i], w = m->weight[i];
      all.emplace_back(d, w);
      sum += (long double)d * w;
      total += w;
      max = std::max(max, d);
    }
  const double p95 = weighted_quantile(std::move(all), 0.95L * total, max);
  return {total > 0 ? double(sum / total) : 0.0, p95, max};
}

// The three figures of `d` side by side (each one sequential: the same for any thread count).
void set_figures(PairDistance& d, const std::vector<const Measured*>& to,
                 const std::vector<const Measured*>& from) {
  std::vector<const Measured*> both = to;
  both.insert(both.end(), from.begin(), from.end());
  tbb::parallel_invoke([&] { d.to_truth = figures(to); }, [&] { d.from_truth = figures(from); },
                       [&] { d.two_sided = figures(both); });
}

double measure_sum(const Samples& s) {
  long double sum = 0;
  for (const double w : s.weights) sum += w;
  return double(sum);
}

}  // namespace

double mean_cell_width(const Grid& grid) {
  const CellCoord n = grid.cells();
  double sum = 0;
  for (int a = 0; a < grid.dimension; ++a)
    sum += (grid.nodes[a].back() - grid.nodes[a].front()) / n[a];
  return sum / grid.dimension;
}

InterfaceDistance interface_distance(const Grid& grid, const Reconstruction& reconstruction,
                                     const TruthSurface& truth, const DistanceOptions& options) {
  if (reconstruction.dimension != grid.dimension || truth.dimension != grid.dimension ||
      (!truth.mesh.faces.empty() && truth.mesh.dimension != grid.dimension))
    throw UsageError("the distance needs a reconstruction, a truth and a grid of one dimension (" +
                     std::to_string(reconstruction.dimension) + "D, " +
                     std::to_string(truth.dimension) + "D and " + std::to_string(grid.dimension) +
                     "D given)");
  if (!(options.samples_per_cell > 0))
    throw UsageError("samples_per_cell must be positive, not " +
                     std::to_string(options.samples_per_cell));
  InterfaceDistance result;
  result.cell_width = mean_cell_width(grid);
  result.spacing = result.cell_width / options.samples_per_cell;
  result.all.pair = {outside_material, outside_material};
  std::vector<Measured> kept_to, kept_from;
  const auto pairs = pair_sides(reconstruction, truth);
  kept_to.reserve(pairs.size());
  kept_from.reserve(pairs.size());
  for (const auto& [pair, sides] : pairs) {
    PairDistance d;
    d.pair = pair;
    Samples on_reconstruction = side_samples(sides.reconstructed, grid.dimension, result.spacing);
    Samples on_truth = side_samples(sides.truth, grid.dimension, result.spacing);
    d.reconstructed_area = measure_sum(on_reconstruction);
    d.true_area = measure_sum(on_truth);
    d.matched = !on_reconstruction.points.empty() && !on_truth.points.empty();
    if (!d.matched) {
      result.unmatched_reconstructed_area += d.reconstructed_area;
      result.unmatched_true_area += d.true_area;
      result.pairs.push_back(d);
      continue;
    }
    const Measured& to = kept_to.emplace_back(measure(std::move(on_reconstruction), sides.truth));
    const Measured& from =
        kept_from.emplace_back(measure(std::move(on_truth), sides.reconstructed));
    set_figures(d, {&to}, {&from});
    d.samples = std::int64_t(to.distance.size() + from.distance.size());
    result.all.reconstructed_area += d.reconstructed_area;
    result.all.true_area += d.true_area;
    result.all.samples += d.samples;
    result.pairs.push_back(d);
  }
  std::vector<const Measured*> to_sets, from_sets;
  for (const Measured& m : kept_to) to_sets.push_back(&m);
  for (const Measured& m : kept_from) from_sets.push_back(&m);
  result.all.matched = !to_sets.empty();
  set_figures(result.all, to_sets, from_sets);
  return result;
}

}  // namespace vamir::inline truth
