// voronoi: the Voronoi regions of K random sites in the unit cube, one material each: the stress
// case for many materials per cell. A cell whose eight corners have the same nearest site lies in
// that site's (convex) region; otherwise each nearby site's part of the cell is the cell clipped by
// the bisector half-spaces against the other nearby sites, a convex polytope with exact volume.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "vamir/cases/common.h"
#include "vamir/cases/models.h"
#include "vamir/cases/polytope.h"

namespace vamir::inline cases {
namespace {

double squared_distance(const Vec3& a, const Vec3& b) { return dot(a - b, a - b); }

// The sites binned on a uniform grid of the unit cube, for nearest-site and radius queries.
class SiteBins {
 public:
  explicit SiteBins(const std::vector<Vec3>& sites)
      : sites_(sites), bins_(std::max(1, int(std::cbrt(double(sites.size()) / 2)))) {
    const std::size_t count = std::size_t(bins_) * bins_ * bins_;
    std::vector<int> fill(count + 1, 0);
    for (const Vec3& s : sites_) ++fill[bin_index(s) + 1];
    for (std::size_t b = 0; b < count; ++b) fill[b + 1] += fill[b];
    start_ = fill;
    members_.resize(sites_.size());
    for (int i = 0; i < int(sites_.size()); ++i) members_[fill[bin_index(sites_[i])]++] = i;
  }

  /// The nearest site to p (the lowest index among equidistant ones); p in the unit cube.
  int nearest(const Vec3& p) const {
    const std::array<int, 3> home = bin_of(p);
    double best = std::numeric_limits<double>::infinity();
    int best_site = -1;
    for (int ring = 0;; ++ring) {
      visit_ring(home, ring, [&](int site) {
        const double d = squared_distance(p, sites_[site]);
        if (d < best || (d == best && site < best_site)) best = d, best_site = site;
      });
      // Sites outside the block of rings searched so far are at least `reach` away.
      double reach = std::numeric_limits<double>::infinity();
      for (int axis = 0; axis < 3; ++axis) {
        if (home[axis] - ring > 0)
          reach = std::min(reach, p[axis] - double(home[axis] - ring) / bins_);
        if (home[axis] + ring + 1 < bins_)
          reach = std::min(reach, double(home[axis] + ring + 1) / bins_ - p[axis]);
      }
      if (best_site >= 0 &&
          (reach == std::numeric_limits<double>::infinity() || best < reach * reach))
        return best_site;
    }
  }

  /// The sites within `radius` of p, in increasing index order.
  void within(const Vec3& p, double radius, std::vector<int>& out) const {
    out.clear();
    std::array<int, 3> lo, hi;
    for (int axis = 0; axis < 3; ++axis) {
      lo[axis] = bin_coordinate(p[axis] - radius);
      hi[axis] = bin_coordinate(p[axis] + radius);
    }
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i)
          for (int m = start_[index(i, j, k)]; m < start_[index(i, j, k) + 1]; ++m)
            if (squared_distance(p, sites_[members_[m]]) <= radius * radius)
              out.push_back(members_[m]);
    std::sort(out.begin(), out.end());
  }

 private:
  int bin_coordinate(double x) const {
    return std::clamp(int(std::floor(x * bins_)), 0, bins_ - 1);
  }
  std::array<int, 3> bin_of(const Vec3& p) const {
    return {bin_coordinate(p.x), bin_coordinate(p.y), bin_coordinate(p.z)};
  }
  std::size_t index(int i, int j, int k) const {
    return i + std::size_t(bins_) * (j + std::size_t(bins_) * k);
  }
  std::size_t bin_index(const Vec3& p) const {
    const auto b = bin_of(p);
    return index(b[0], b[1], b[2]);
  }
  // Calls f for every site in the bins at Chebyshev distance `ring` from `home`.
  template <class F>
  void visit_ring(const std::array<int, 3>& home, int ring, F&& f) const {
    for (int k = std::max(0, home[2] - ring); k <= std::min(bins_ - 1, home[2] + ring); ++k)
      for (int j = std::max(0, home[1] - ring); j <= std::min(bins_ - 1, home[1] + ring); ++j)
        for (int i = std::max(0, home[0] - ring); i <= std::min(bins_ - 1, home[0] + ring); ++i) {
          const int d =
              std::max({std::abs(i - home[0]), std::abs(j - home[1]), std::abs(k - home[2])});
          if (d != ring) continue;
          for (int m = start_[index(i, j, k)]; m < start_[index(i, j, k) + 1]; ++m) f(members_[m]);
        }
  }

  const std::vector<Vec3>& sites_;
  int bins_;
  std::vector<int> start_, members_;
};

// The part of `cell` in site j's region, given every site that may own part of the cell.
double region_volume(const Box& cell, const std::vector<Vec3>& sites, int j,
                     std::vector<int>& others) {
  const Vec3& s = sites[j];
  // Nearest competitors first: they cut the most, so the polytope shrinks (or empties) early.
  std::sort(others.begin(), others.end(), [&](int a, int b) {
    const double da = squared_distance(s, sites[a]), db = squared_distance(s, sites[b]);
    return da < db || (da == db && a < b);
  });
  ConvexPolytope part(cell);
  for (const int k : others) {
    if (k == j) continue;
    const Vec3 normal = sites[k] - s;
    part.clip({normal, dot(normal, (s + sites[k]) * 0.5)});
    if (part.empty()) return 0;
  }
  return part.volume();
}

}  // namespace

std::vector<Vec3> models::voronoi_sites(int count, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  const auto unit = [&] { return double(engine() >> 11) * 0x1p-53; };
  std::vector<Vec3> sites(count);
  for (Vec3& s : sites) {
    s.x = unit();
    s.y = unit();
    s.z = unit();
  }
  return sites;
}

Problem generators::voronoi_case(int resolution, int site_count, std::uint64_t seed) {
  const std::vector<Vec3> sites = models::voronoi_sites(site_count, seed);
  const SiteBins bins(sites);
  Problem p;
  p.grid = unit_grid(3, resolution, "case voronoi");
  p.materials.resize(site_count);
  for (int i = 0; i < site_count; ++i) p.materials[i] = "region" + std::to_string(i);

  const std::vector<double>& nodes = p.grid.nodes[0];
  const int n = resolution + 1;
  std::vector<int> owner(std::size_t(n) * n * n);
  tbb::parallel_for(tbb::blocked_range<int>(0, n * n), [&](const tbb::blocked_range<int>& rows) {
    for (int row = rows.begin(); row != rows.end(); ++row)
      for (int i = 0; i < n; ++i)
        owner[std::size_t(row) * n + i] = bins.nearest({nodes[i], nodes[row % n], nodes[row / n]});
  });

  p.fractions = collect_fractions(
      p.grid, p.material_count(), [&](const CellCoord& c, std::vector<MaterialFraction>& out) {
        const auto corner = [&](int di, int dj, int dk) {
          return owner[(std::size_t(c[2] + dk) * n + c[1] + dj) * n + c[0] + di];
        };
        const int first = corner(0, 0, 0);
        bool pure = true;
        for (int b = 1; b < 8; ++b) pure = pure && corner(b & 1, (b >> 1) & 1, b >> 2) == first;
        if (pure) {
          out.push_back({first, 1});
          return;
        }
        // Only sites within d0 + 2 h of the centre can own part of the cell (d0: distance from the
        // centre to its nearest site, h: the cell's half-diagonal), by the triangle inequality.
        const Box cell = p.grid.cell_box(c);
        const Vec3 centre = (cell.lo + cell.hi) * 0.5;
        const double half_diagonal = 0.5 * norm(cell.hi - cell.lo);
        const double d0 = std::sqrt(squared_distance(centre, sites[bins.nearest(centre)]));
        std::vector<int> candidates;
        bins.within(centre, (d0 + 2 * half_diagonal) * (1 + 1e-12), candidates);
        const double volume = p.grid.cell_volume(c);
        std::vector<int> others;
        for (const int j : candidates) {
          others = candidates;
          const double v = region_volume(cell, sites, j, others);
          if (v > 0) out.push_back({j, v / volume});
        }
      });
  return p;
}

}  // namespace vamir::cases
