#include "vamir/metric/score.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "vamir/error.h"
#include "vamir/metric/detail/open_boundary.h"
#include "vamir/metric/detail/reconstruction_check.h"

namespace vamir::inline metric {
namespace {

using detail::check_reconstruction;
using detail::open_boundary;
using detail::OpenBoundary;

// max_i |reconstructed fraction - given fraction| and |sum of reconstructed fractions - 1|, merging
// the two sorted sparse lists of the cell.
std::pair<double, double> cell_errors(std::span<const MaterialFraction> given,
                                      std::span<const MaterialFraction> volumes,
                                      double cell_volume) {
  double worst = 0, sum = 0;
  std::size_t i = 0, j = 0;
  while (i < given.size() || j < volumes.size()) {
    const bool take_given =
        j == volumes.size() || (i < given.size() && given[i].material <= volumes[j].material);
    const bool take_volume =
        i == given.size() || (j < volumes.size() && volumes[j].material <= given[i].material);
    const double g = take_given ? given[i++].fraction : 0.0;
    const double v = take_volume ? volumes[j++].fraction / cell_volume : 0.0;
    worst = std::max(worst, std::abs(v - g));
    sum += v;
  }
  return {worst, std::abs(sum - 1)};
}

// Neumaier's compensated sum: totals over millions of cells stay exact to a few ulps.
class Sum {
 public:
  void add(double x) {
    const double t = sum_ + x;
    compensation_ += std::abs(sum_) >= std::abs(x) ? (sum_ - t) + x : (x - t) + sum_;
    sum_ = t;
  }
  void add(const Sum& other) {
    add(other.sum_);
    add(other.compensation_);
  }
  double value() const { return sum_ + compensation_; }

 private:
  double sum_ = 0, compensation_ = 0;
};

struct ErrorSums {
  Sum mixed, all;
  double max = 0, defect = 0;
  CellIndex mixed_cells = 0;
};

}  // namespace

Score score(const Problem& problem, const Reconstruction& reconstruction) {
  check_reconstruction(problem.grid, reconstruction, problem.material_count());
  return score(problem, reconstruction, region_volumes(problem.grid, reconstruction));
}

Score score(const Problem& problem, const Reconstruction& reconstruction,
            const RegionVolumes& volumes) {
  const Grid& grid = problem.grid;
  check_reconstruction(grid, reconstruction, problem.material_count());
  const CellIndex n = grid.cell_count();
  if (volumes.cell_count() != n || problem.fractions.cell_count() != n)
    throw UsageError("the region volumes or fractions do not match the grid's " +
                     std::to_string(n) + " cells");
  Score s;
  s.cell_error.resize(n);
  constexpr CellIndex cells_per_chunk = 65536;
  const CellIndex chunk_count = (n + cells_per_chunk - 1) / cells_per_chunk;
  std::vector<ErrorSums> partial(chunk_count);
  tbb::parallel_for(tbb::blocked_range<CellIndex>(0, chunk_count), [&](const auto& range) {
    for (CellIndex chunk = range.begin(); chunk != range.end(); ++chunk) {
      ErrorSums& e = partial[chunk];
      const CellIndex end = std::min(n, (chunk + 1) * cells_per_chunk);
      for (CellIndex c = chunk * cells_per_chunk; c < end; ++c) {
        const auto given = problem.fractions.cell(c);
        const auto [worst, defect] = cell_errors(given, volumes.cell(c), grid.cell_volume(c));
        s.cell_error[c] = worst;
        e.all.add(worst);
        e.max = std::max(e.max, worst);
        e.defect = std::max(e.defect, defect);
        if (is_mixed(given)) {
          e.mixed.add(worst);
          ++e.mixed_cells;
        }
      }
    }
  });
  ErrorSums total;
  for (const auto& e : partial) {
    total.mixed.add(e.mixed);
    total.all.add(e.all);
    total.max = std::max(total.max, e.max);
    total.defect = std::max(total.defect, e.defect);
    total.mixed_cells += e.mixed_cells;
  }
  s.mixed_cells = total.mixed_cells;
  s.e_mixed = total.mixed_cells > 0 ? total.mixed.value() / double(total.mixed_cells) : 0.0;
  s.e_all = n > 0 ? total.all.value() / double(n) : 0.0;
  s.e_max = total.max;
  s.partition_defect = total.defect;

  std::vector<Sum> given(problem.material_count()), reconstructed(problem.material_count());
  for (CellIndex c = 0; c < n; ++c) {
    const double volume = grid.cell_volume(c);
    for (const auto& e : problem.fractions.cell(c))
      if (e.material >= 0 && e.material < problem.material_count())
        given[e.material].add(e.fraction * volume);
    for (const auto& e : volumes.cell(c))
      if (e.material < problem.material_count()) reconstructed[e.material].add(e.fraction);
  }
  s.materials.resize(problem.material_count());
  for (int m = 0; m < problem.material_count(); ++m)
    s.materials[m] = {reconstructed[m].value(), given[m].value()};

  const OpenBoundary open = open_boundary(reconstruction);
  s.open_edges = open.count;
  s.crack_measure = open.measure;
  s.faces = std::int64_t(reconstruction.faces.size());
  s.vertices = std::int64_t(reconstruction.points.size());
  return s;
}

}  // namespace vamir::metric
