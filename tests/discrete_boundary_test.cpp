// The discretized boundary method and its quenched Potts model (paper section 3.3).
#include "vamir/topology/discrete_boundary.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>

#include "topology_shapes.h"
#include "vamir/topology/subcell_placement.h"

using namespace vamir;
using namespace vamir::testing;

namespace {

int total(const std::vector<MaterialCount>& counts) {
  int t = 0;
  for (const MaterialCount& c : counts) t += c.count;
  return t;
}

std::map<MaterialId, int> label_counts(const Seed& seed, CellIndex c) {
  std::map<MaterialId, int> counts;
  const int n = seed.subcells_per_cell();
  for (int s = 0; s < n; ++s) ++counts[seed.subcell_labels[seed.subcell_offset[c] + s]];
  return counts;
}

void expect_counts_kept(const Problem& problem, const Seed& seed) {
  for (CellIndex c = 0; c < seed.grid.cell_count(); ++c) {
    if (seed.stage[c] != SeedStage::discrete) continue;
    std::map<MaterialId, int> expected;
    for (const MaterialCount& m :
         subcell_counts(problem.fractions.cell(c), seed.subcells_per_cell()))
      expected[m.material] = m.count;
    ASSERT_EQ(label_counts(seed, c), expected) << "cell " << c;
  }
}

/// Shuffles each discrete cell's labels (keeping its counts), from a fixed seed.
void scramble(Seed& seed, unsigned random_seed) {
  std::mt19937 rng(random_seed);
  const int n = seed.subcells_per_cell();
  for (CellIndex c = 0; c < seed.grid.cell_count(); ++c)
    if (seed.stage[c] == SeedStage::discrete) {
      auto first = seed.subcell_labels.begin() + seed.subcell_offset[c];
      std::shuffle(first, first + n, rng);
    }
}

MaterialId disc(const Vec3& x) {
  return (x.x - 0.5) * (x.x - 0.5) + (x.y - 0.47) * (x.y - 0.47) < 0.3 * 0.3 ? 1 : 0;
}

MaterialId ball(const Vec3& x) {
  const Vec3 d = x - Vec3{0.5, 0.52, 0.49};
  return dot(d, d) < 0.33 * 0.33 ? 1 : 0;
}

void expect_non_increasing(const std::vector<std::int64_t>& energy) {
  ASSERT_FALSE(energy.empty());
  for (std::size_t i = 1; i < energy.size(); ++i)
    EXPECT_LE(energy[i], energy[i - 1]) << "sweep " << i;
}

}  // namespace

TEST(SubcellCounts, LargestRemainderWithLowerIdOnTies) {
  const std::vector<MaterialFraction> cell = {{0, 0.3}, {1, 0.7}};
  // 37.5 and 87.5: both remainders 0.5, the lower id gets the last subcell.
  EXPECT_EQ(subcell_counts(cell, 125), (std::vector<MaterialCount>{{0, 38}, {1, 87}}));
  const std::vector<MaterialFraction> thirds = {{2, 1.0 / 3}, {5, 1.0 / 3}, {9, 1.0 / 3}};
  EXPECT_EQ(subcell_counts(thirds, 25), (std::vector<MaterialCount>{{2, 9}, {5, 8}, {9, 8}}));
}

TEST(SubcellCounts, EveryPresentMaterialKeepsASubcell) {
  const std::vector<MaterialFraction> thin = {{0, 0.999}, {1, 0.001}};
  EXPECT_EQ(subcell_counts(thin, 125), (std::vector<MaterialCount>{{0, 124}, {1, 1}}));
  // 24.95 + 0.025 + 0.025: the two slivers get one each, taken from the largest.
  const std::vector<MaterialFraction> slivers = {{0, 0.998}, {1, 0.001}, {2, 0.001}};
  EXPECT_EQ(subcell_counts(slivers, 25), (std::vector<MaterialCount>{{0, 23}, {1, 1}, {2, 1}}));
  // At or below mixed_threshold a material is absent.
  const std::vector<MaterialFraction> trace = {{0, 1 - 1e-6}, {1, 1e-6}};
  EXPECT_EQ(subcell_counts(trace, 25), (std::vector<MaterialCount>{{0, 25}}));
}

TEST(SubcellCounts, MoreMaterialsThanSubcellsKeepsTheLargest) {
  const std::vector<MaterialFraction> cell = {{0, 0.2}, {1, 0.5}, {2, 0.3}};
  EXPECT_EQ(subcell_counts(cell, 1), (std::vector<MaterialCount>{{1, 1}}));
  EXPECT_EQ(subcell_counts(cell, 2), (std::vector<MaterialCount>{{1, 1}, {2, 1}}));
}

TEST(SubcellCounts, AlwaysSumToTheSubcellCount) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 2000; ++trial) {
    const int k = 1 + int(rng() % 6);
    std::vector<double> w(k);
    for (double& x : w) x = std::pow(std::uniform_real_distribution<double>(0, 1)(rng), 4);
    const double sum = std::accumulate(w.begin(), w.end(), 0.0);
    std::vector<MaterialFraction> cell;
    for (int m = 0; m < k; ++m) cell.push_back({m, w[m] / sum});
    for (int n : {1, 4, 8, 25, 27, 125}) {
      const auto counts = subcell_counts(cell, n);
      ASSERT_EQ(total(counts), n);
      for (const MaterialCount& c : counts)
        EXPECT_LE(std::abs(c.count - cell[c.material].fraction * n), k);
    }
  }
}

TEST(Quench, CellBetweenPureNeighboursFindsTheStraightInterface) {
  // Pure A | mixed 1/2 | pure B, D = 5: 13 A and 12 B subcells. The least energy is the
  // interface between columns 1 and 2 with a one-subcell step: 2 + 3 + 1 = 6 unlike pairs.
  Problem p;
  p.grid = make_uniform_grid(2, {3, 1, 1}, {0, 0, 0}, {1, 1, 1});
  p.materials = {"a", "b"};
  p.fractions = Fractions::from_cells({{{0, 1.0}}, {{0, 0.5}, {1, 0.5}}, {{1, 1.0}}});
  Seed seed = all_discrete_seed(p, 5);
  const DiscreteBoundaryResult placed = discretized_boundary(p, seed);
  EXPECT_LE(placed.energy.front(), 8);  // the smooth placement is nearly there
  EXPECT_EQ(placed.energy.back(), 6);
  EXPECT_EQ(potts_energy(seed), 6);
  for (unsigned trial = 0; trial < 20; ++trial) {
    scramble(seed, trial);
    const std::int64_t scrambled = potts_energy(seed);
    const DiscreteBoundaryResult r = quench(seed, {.random_seed = trial});
    expect_non_increasing(r.energy);
    EXPECT_EQ(r.energy.back(), potts_energy(seed));
    EXPECT_GE(r.energy.back(), 6);
    EXPECT_LT(r.energy.back(), scrambled) << "trial " << trial;
    EXPECT_EQ(label_counts(seed, 1), (std::map<MaterialId, int>{{0, 13}, {1, 12}}));
  }
}

TEST(Quench, EnergyNeverRisesAndCountsAreKept2D) {
  const Problem p = sampled_problem(2, 24, 2, disc);
  Seed seed = all_discrete_seed(p, 5);
  place_discrete_subcells(p, seed);
  scramble(seed, 3);
  const std::int64_t scrambled = potts_energy(seed);
  const DiscreteBoundaryResult r = quench(seed, {.random_seed = 11, .max_sweeps = 64});
  EXPECT_EQ(r.energy.front(), scrambled);
  expect_non_increasing(r.energy);
  EXPECT_EQ(int(r.energy.size()), r.sweeps + 1);
  EXPECT_EQ(r.energy.back(), potts_energy(seed));
  EXPECT_LT(r.energy.back(), scrambled / 2);
  expect_counts_kept(p, seed);
}

TEST(Quench, EnergyNeverRisesAndCountsAreKept3D) {
  const Problem p = sampled_problem(3, 10, 2, ball, 6);
  Seed seed = all_discrete_seed(p, 5);
  place_discrete_subcells(p, seed);
  const std::int64_t placed = potts_energy(seed);
  scramble(seed, 5);
  const DiscreteBoundaryResult r = quench(seed, {.random_seed = 2});
  expect_non_increasing(r.energy);
  EXPECT_EQ(r.energy.back(), potts_energy(seed));
  EXPECT_LT(r.energy.back(), r.energy.front() / 2);
  expect_counts_kept(p, seed);
  // The smooth placement starts far lower than the scrambled labels end, and the quench
  // improves it further.
  Seed fresh = all_discrete_seed(p, 5);
  place_discrete_subcells(p, fresh);
  EXPECT_EQ(potts_energy(fresh), placed);
  EXPECT_LT(placed, r.energy.back());
  const DiscreteBoundaryResult q = quench(fresh, {.random_seed = 2});
  expect_non_increasing(q.energy);
  expect_counts_kept(p, fresh);
}

TEST(Quench, StopsAtTheSweepCap) {
  const Problem p = sampled_problem(2, 16, 2, disc);
  Seed seed = all_discrete_seed(p, 5);
  place_discrete_subcells(p, seed);
  scramble(seed, 1);
  const DiscreteBoundaryResult r = quench(seed, {.max_sweeps = 2});
  EXPECT_EQ(r.sweeps, 2);
  EXPECT_EQ(r.energy.size(), 3u);
  const DiscreteBoundaryResult none = quench(seed, {.max_sweeps = 0});
  EXPECT_EQ(none.sweeps, 0);
  EXPECT_EQ(none.energy, std::vector<std::int64_t>{potts_energy(seed)});
}

TEST(Quench, SameResultForAnyThreadCount) {
  const Problem p = sampled_problem(3, 12, 2, ball, 4);
  std::vector<MaterialId> labels[2];
  std::vector<std::int64_t> energy[2];
  for (int threads : {1, 2}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    Seed seed = all_discrete_seed(p, 5);
    const DiscreteBoundaryResult r = discretized_boundary(p, seed, {.random_seed = 42});
    labels[threads - 1] = seed.subcell_labels;
    energy[threads - 1] = r.energy;
  }
  EXPECT_EQ(labels[0], labels[1]);
  EXPECT_EQ(energy[0], energy[1]);
}

TEST(Quench, DifferentRandomSeedsBothConverge) {
  const Problem p = sampled_problem(2, 16, 2, disc);
  for (std::uint64_t s : {1u, 2u}) {
    Seed seed = all_discrete_seed(p, 5);
    place_discrete_subcells(p, seed);
    scramble(seed, 9);
    const DiscreteBoundaryResult r = quench(seed, {.random_seed = s, .max_sweeps = 200});
    EXPECT_LT(r.sweeps, 200);
    // Converged: more sweeps never raise the energy.
    const DiscreteBoundaryResult again = quench(seed, {.random_seed = s + 100});
    expect_non_increasing(again.energy);
    EXPECT_EQ(again.energy.front(), r.energy.back());
  }
}

namespace {

// 3x3 cells of material 0 with material 1 filling the upper-left cell (0, 2), only a corner
// neighbour of the centre cell, and clipping the centre's corner by `fraction`.
Problem corner_sliver(double fraction) {
  std::vector<std::vector<MaterialFraction>> cells(9, {{0, 1.0}});
  cells[6] = {{1, 1.0}};
  cells[4] = {{0, 1.0 - fraction}, {1, fraction}};
  return three_by_three(cells);
}

// The 3D sliver limit applied to these 2D grids, which otherwise keep every sliver above 1e-4.
DiscreteBoundaryOptions three_dimensional_sliver_rule() {
  DiscreteBoundaryOptions options;
  options.sliver_drop_limit_2d = options.sliver_drop_limit;
  return options;
}

}  // namespace

TEST(Slivers, IsolatedCornerSliverIsDropped) {
  // 3x3 cells: material 1 fills the upper-left cell, only a corner neighbour of the centre
  // cell, and clips the centre's corner. The centre's one subcell of 1 cannot touch it across a
  // face, so it would be an island: it is dropped.
  const Problem p = corner_sliver(0.002);
  Seed seed = all_discrete_seed(p, 5);
  const DiscreteBoundaryResult r = discretized_boundary(p, seed, three_dimensional_sliver_rule());
  EXPECT_EQ(r.dropped_slivers, 1);
  EXPECT_EQ(label_counts(seed, 4), (std::map<MaterialId, int>{{0, 25}}));
  EXPECT_EQ(r.energy.size(), std::size_t(r.sweeps) + 2);
  EXPECT_EQ(r.energy.back(), potts_energy(seed));
  EXPECT_EQ(potts_energy(seed), 0);
}

TEST(Slivers, ASliverAboveTheDropLimitIsKept) {
  // The corner sliver again, now 3% of the cell: dropped, that would be the cell's error, with no
  // interface left in the cell for an evolution to give it back.
  const Problem p = corner_sliver(0.03);
  Seed seed = all_discrete_seed(p, 5);
  const DiscreteBoundaryResult r = discretized_boundary(p, seed, three_dimensional_sliver_rule());
  EXPECT_GT(0.03, DiscreteBoundaryOptions{}.sliver_drop_limit);
  EXPECT_EQ(r.dropped_slivers, 0);
  EXPECT_EQ(label_counts(seed, 4), (std::map<MaterialId, int>{{0, 24}, {1, 1}}));
}

TEST(Slivers, TwoDimensionalSliversAreKept) {
  // In 2D a subcell is 4% of a cell and the evolution holds and regrows what the Seed gives
  // (active_interface.h): the corner sliver of 0.2% stays, to be shrunk to its volume.
  const Problem p = corner_sliver(0.002);
  Seed seed = all_discrete_seed(p, 5);
  const DiscreteBoundaryResult r = discretized_boundary(p, seed);
  EXPECT_EQ(r.dropped_slivers, 0);
  EXPECT_EQ(label_counts(seed, 4), (std::map<MaterialId, int>{{0, 24}, {1, 1}}));
}

TEST(Slivers, SliverTouchingItsMaterialIsKept) {
  // The same sliver beside a face neighbour of its material is placed against it and stays.
  std::vector<std::vector<MaterialFraction>> cells(9, {{0, 1.0}});
  cells[3] = {{1, 1.0}};  // (0, 1): pure 1 across the centre cell's left face
  cells[4] = {{0, 0.998}, {1, 0.002}};
  const Problem p = three_by_three(cells);
  Seed seed = all_discrete_seed(p, 5);
  const DiscreteBoundaryResult r = discretized_boundary(p, seed);
  EXPECT_EQ(r.dropped_slivers, 0);
  EXPECT_EQ(label_counts(seed, 4), (std::map<MaterialId, int>{{0, 24}, {1, 1}}));
  int on_left_face = 0;
  for (int sy = 0; sy < 5; ++sy) on_left_face += seed.label(4, 0, sy, 0) == 1;
  EXPECT_EQ(on_left_face, 1);
}

TEST(Slivers, AFeatureOfItsOwnIsKept) {
  // A tiny bubble found in no cell around keeps its one subcell.
  std::vector<std::vector<MaterialFraction>> cells(9, {{0, 1.0}});
  cells[4] = {{0, 0.999}, {1, 0.001}};
  const Problem p = three_by_three(cells);
  Seed seed = all_discrete_seed(p, 5);
  const DiscreteBoundaryResult r = discretized_boundary(p, seed);
  EXPECT_EQ(r.dropped_slivers, 0);
  EXPECT_EQ(label_counts(seed, 4), (std::map<MaterialId, int>{{0, 24}, {1, 1}}));
}
