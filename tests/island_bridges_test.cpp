// Bridges from the islands of the discretized boundary method to their material.
#include "vamir/topology/island_bridges.h"

#include <gtest/gtest.h>

#include "topology_shapes.h"

using namespace vamir;
using namespace vamir::testing;

namespace {

/// 3 x 3 cells of material 0 with a pure cell of material 1 at (0, 1) and two mixed cells to its
/// right, (1, 1) and (2, 1), every subcell of them 0 to start with.
Problem row_of_mixed_cells() {
  std::vector<std::vector<MaterialFraction>> cells(9, {{0, 1.0}});
  cells[3] = {{1, 1.0}};
  cells[4] = {{0, 0.8}, {1, 0.2}};
  cells[5] = {{0, 0.88}, {1, 0.12}};
  return three_by_three(cells);
}

Seed labelled(const Problem& p) {
  Seed seed = all_discrete_seed(p, 5);
  std::fill(seed.subcell_labels.begin(), seed.subcell_labels.end(), 0);
  return seed;
}

void set(Seed& seed, CellIndex c, int sx, int sy, MaterialId m) {
  seed.subcell_labels[seed.subcell_offset[c] + sx + 5 * sy] = m;
}

}  // namespace

TEST(IslandBridges, AnIslandIsJoinedToItsMaterialByTheShortestPath) {
  const Problem p = row_of_mixed_cells();
  Seed seed = labelled(p);
  set(seed, 4, 0, 2, 1);  // against the pure cell of 1: anchored
  set(seed, 5, 2, 2, 1);  // in the middle of cell (2, 1): an island
  const IslandBridges b = bridge_islands(p, seed);
  EXPECT_EQ(b.bridges, 1);
  // From subcell x = 12 of the global row y = 7 to x = 5: the six subcells between.
  EXPECT_EQ(b.subcells, 6);
  for (int sx = 0; sx < 5; ++sx) EXPECT_EQ(seed.label(4, sx, 2, 0), 1) << sx;
  for (int sx = 0; sx < 3; ++sx) EXPECT_EQ(seed.label(5, sx, 2, 0), 1) << sx;
  EXPECT_EQ(seed.label(5, 3, 2, 0), 0);
  EXPECT_EQ(seed.label(4, 2, 1, 0), 0);
}

TEST(IslandBridges, AnchoredPiecesAndFarIslandsAreLeft) {
  const Problem p = row_of_mixed_cells();
  Seed seed = labelled(p);
  set(seed, 4, 0, 2, 1);
  const std::vector<MaterialId> anchored = seed.subcell_labels;
  EXPECT_EQ(bridge_islands(p, seed).bridges, 0);
  EXPECT_EQ(seed.subcell_labels, anchored);
  set(seed, 5, 2, 2, 1);
  const std::vector<MaterialId> before = seed.subcell_labels;
  // A bridge of cost 6 is longer than one subdivision allows.
  EXPECT_EQ(bridge_islands(p, seed, {.max_cost_per_subdivision = 1}).bridges, 0);
  EXPECT_EQ(seed.subcell_labels, before);
}

TEST(IslandBridges, TwoIslandsJoinEachOtherAndThenTheAnchor) {
  const Problem p = row_of_mixed_cells();
  Seed seed = labelled(p);
  set(seed, 4, 3, 0, 1);  // island at global (8, 5)
  set(seed, 5, 1, 0, 1);  // island at global (11, 5)
  const IslandBridges b = bridge_islands(p, seed);
  EXPECT_EQ(b.bridges, 2);
  // Every subcell of 1 in the mixed cells now reaches the pure cell through faces.
  std::vector<int> reach(seed.subcell_labels.size(), 0);
  bool grew = true;
  for (int sy = 0; sy < 5; ++sy)
    if (seed.label(4, 0, sy, 0) == 1) reach[seed.subcell_offset[4] + 5 * sy] = 1;
  while (grew) {
    grew = false;
    for (CellIndex c : {4, 5})
      for (int sy = 0; sy < 5; ++sy)
        for (int sx = 0; sx < 5; ++sx) {
          const std::int64_t i = seed.subcell_offset[c] + sx + 5 * sy;
          if (reach[i] || seed.subcell_labels[i] != 1) continue;
          const int gx = 5 * int(c - 3) + sx;
          for (const auto [dx, dy] : {std::pair{-1, 0}, {1, 0}, {0, -1}, {0, 1}}) {
            const int x = gx + dx, y = sy + dy;
            if (x < 5 || x >= 15 || y < 0 || y >= 5) continue;
            const std::int64_t j = seed.subcell_offset[3 + x / 5] + x % 5 + 5 * y;
            if (reach[j]) reach[i] = 1, grew = true;
          }
        }
  }
  for (std::size_t i = 0; i < reach.size(); ++i)
    if (seed.subcell_labels[i] == 1) EXPECT_TRUE(reach[i]) << "subcell " << i;
}
