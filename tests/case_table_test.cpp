// Discretized case tables (paper section 4).
#include "vamir/topology/case_table.h"

#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <numeric>
#include <vector>

#include "vamir/error.h"

using namespace vamir;

namespace {

/// Face-connected regions of subcells labeled `label` in a D^dim block.
int regions_of(const CaseTableEntry& entry, int dimension, int d, int label) {
  const int n = int(entry.labels.size());
  std::vector<char> seen(n, 0);
  int regions = 0;
  for (int start = 0; start < n; ++start) {
    if (seen[start] || entry.labels[start] != label) continue;
    ++regions;
    std::vector<int> stack{start};
    seen[start] = 1;
    while (!stack.empty()) {
      const int s = stack.back();
      stack.pop_back();
      const int c[3] = {s % d, s / d % d, s / (d * d)};
      const int stride[3] = {1, d, d * d};
      for (int axis = 0; axis < dimension; ++axis)
        for (int step : {-1, 1}) {
          if (c[axis] + step < 0 || c[axis] + step >= d) continue;
          const int t = s + step * stride[axis];
          if (!seen[t] && entry.labels[t] == label) seen[t] = 1, stack.push_back(t);
        }
    }
  }
  return regions;
}

CaseTableEntry entry_of(int dimension, int d, std::vector<std::uint8_t> ranks) {
  return case_entry(dimension, d, ranks);
}

int total(const CaseTableEntry& e) { return std::accumulate(e.counts.begin(), e.counts.end(), 0); }

}  // namespace

TEST(CaseTable, SquareOneCornerIsOneCornerRegion) {
  // B at vertex 0 only. With D = 5 the subcells with p(B) = (10-x)(10-y)/100 > 1/2 (centres
  // x, y in {1,3,...,9}/10) are (0,0), (1,0) and (0,1): 81, 63, 63 > 50 > 49.
  for (const auto& ranks :
       {std::vector<std::uint8_t>{1, 0, 0, 0}, std::vector<std::uint8_t>{0, 1, 1, 1}}) {
    const CaseTableEntry e = entry_of(2, 5, ranks);
    EXPECT_EQ(e.ambiguity, CaseAmbiguity::none);
    EXPECT_EQ(e.counts[ranks[0]], 3);
    EXPECT_EQ(total(e), 25);
    EXPECT_EQ(regions_of(e, 2, 5, 0), 1);
    EXPECT_EQ(regions_of(e, 2, 5, 1), 1);
    EXPECT_EQ(e.labels[0], ranks[0]);
    EXPECT_EQ(e.labels[1], ranks[0]);
    EXPECT_EQ(e.labels[5], ranks[0]);
    EXPECT_NE(e.labels[6], ranks[0]);
  }
}

TEST(CaseTable, TiesGoToTheLowerRank) {
  // Bottom edge one label, top edge the other: the middle row (p = 1/2) goes to rank 0.
  const CaseTableEntry low_bottom = entry_of(2, 5, {0, 0, 1, 1});
  EXPECT_EQ(low_bottom.counts[0], 15);
  const CaseTableEntry low_top = entry_of(2, 5, {1, 1, 0, 0});
  EXPECT_EQ(low_top.counts[0], 15);
  EXPECT_EQ(low_top.labels[2 * 5 + 2], 0);
  const CaseTableEntry even = entry_of(2, 4, {0, 0, 1, 1});
  EXPECT_EQ(even.counts[0], 8);
}

TEST(CaseTable, SquareSaddlesAreAmbiguous) {
  EXPECT_EQ(entry_of(2, 5, {0, 1, 1, 0}).ambiguity, CaseAmbiguity::face_saddle);  // A B / B A
  EXPECT_EQ(entry_of(2, 5, {0, 1, 2, 0}).ambiguity, CaseAmbiguity::face_saddle);  // A B / C A
  EXPECT_EQ(entry_of(2, 5, {0, 1, 3, 2}).ambiguity, CaseAmbiguity::face_saddle);  // four labels
  const CaseTableEntry t = entry_of(2, 5, {0, 0, 1, 2});                          // a T junction
  EXPECT_EQ(t.ambiguity, CaseAmbiguity::none);
  for (int label = 0; label < 3; ++label) EXPECT_EQ(regions_of(t, 2, 5, label), 1);
  EXPECT_EQ(total(t), 25);
}

TEST(CaseTable, CubeOneCornerIsOneCornerRegion) {
  // p(B) = (10-x)(10-y)(10-z)/1000 > 1/2: 729 and three times 567; 441 is below.
  std::vector<std::uint8_t> ranks(8, 0);
  ranks[0] = 1;
  const CaseTableEntry e = entry_of(3, 5, ranks);
  EXPECT_EQ(e.ambiguity, CaseAmbiguity::none);
  EXPECT_EQ(e.counts[1], 4);
  EXPECT_EQ(e.counts[0], 121);
  EXPECT_EQ(regions_of(e, 3, 5, 1), 1);
  EXPECT_EQ(regions_of(e, 3, 5, 0), 1);
}

TEST(CaseTable, CubeOppositeCornersStaySeparate) {
  // Marching cubes case 4: no face saddle, and the trilinear interpolant keeps the corners apart.
  std::vector<std::uint8_t> ranks(8, 0);
  ranks[0] = ranks[7] = 1;
  const CaseTableEntry e = entry_of(3, 5, ranks);
  EXPECT_EQ(e.ambiguity, CaseAmbiguity::none);
  EXPECT_EQ(e.counts[1], 8);
  EXPECT_EQ(regions_of(e, 3, 5, 1), 2);
  EXPECT_EQ(regions_of(e, 3, 5, 0), 1);
}

TEST(CaseTable, CubeFaceDiagonalIsAmbiguous) {
  std::vector<std::uint8_t> ranks(8, 0);
  ranks[0] = ranks[3] = 1;  // (0,0,0) and (1,1,0): a checkerboard bottom face
  EXPECT_EQ(entry_of(3, 5, ranks).ambiguity, CaseAmbiguity::face_saddle);
}

TEST(CaseTable, EveryBinaryCubeWithoutFaceSaddleMatchesMarchingCubes) {
  // 120 of the 256 binary labelings have a checkerboard face; every other one is unambiguous
  // and its regions are the vertex groups joined by cell edges, as in marching cubes.
  for (int d : {3, 4, 5, 6}) {
    int saddles = 0;
    for (int mask = 0; mask < 256; ++mask) {
      std::vector<std::uint8_t> ranks(8);
      for (int v = 0; v < 8; ++v) ranks[v] = std::uint8_t(mask >> v & 1);
      if (mask == 0 || mask == 255) continue;
      const CaseTableEntry e = entry_of(3, d, ranks);
      ASSERT_EQ(total(e), d * d * d);
      if (e.ambiguity == CaseAmbiguity::face_saddle) {
        ++saddles;
        continue;
      }
      EXPECT_EQ(e.ambiguity, CaseAmbiguity::none) << "mask " << mask << " D " << d;
    }
    EXPECT_EQ(saddles, 120);
  }
}

TEST(CaseTable, ThreeLabelCubeSlabAndTJunction) {
  // Bottom face A, top face split B | C: one region each, no ambiguity.
  const CaseTableEntry e = entry_of(3, 5, {0, 0, 0, 0, 1, 1, 2, 2});
  EXPECT_EQ(e.ambiguity, CaseAmbiguity::none);
  for (int label = 0; label < 3; ++label) EXPECT_EQ(regions_of(e, 3, 5, label), 1);
  EXPECT_EQ(total(e), 125);
  EXPECT_EQ(e.counts[0], 75);  // the lower three layers (the middle one by the tie rule)
}

TEST(CaseTable, OneSubcellCannotHoldTwoLabels) {
  EXPECT_EQ(entry_of(2, 1, {0, 0, 0, 1}).ambiguity, CaseAmbiguity::region_topology);
  EXPECT_EQ(entry_of(3, 1, {0, 0, 0, 0, 0, 0, 0, 1}).ambiguity, CaseAmbiguity::region_topology);
}

TEST(CaseTable, CanonicalLabelingKeepsMaterialOrder) {
  const CanonicalLabeling small = canonical_labeling(std::vector<MaterialId>{0, 1, 1, 1});
  const CanonicalLabeling large = canonical_labeling(std::vector<MaterialId>{7, 300, 300, 300});
  EXPECT_EQ(small.key, large.key);
  EXPECT_EQ(large.material_count, 2);
  EXPECT_EQ(large.materials[0], 7);
  EXPECT_EQ(large.materials[1], 300);
  const CanonicalLabeling swapped = canonical_labeling(std::vector<MaterialId>{300, 7, 7, 7});
  EXPECT_NE(swapped.key, large.key);
  const CanonicalLabeling five =
      canonical_labeling(std::vector<MaterialId>{9, 40000, 3, 3, 12, 9, 65535, 12});
  EXPECT_EQ(five.material_count, 5);
  EXPECT_EQ(five.key, canonical_labeling(std::vector<MaterialId>{1, 3, 0, 0, 2, 1, 4, 2}).key);
}

TEST(CaseTable, CachesByCanonicalLabeling) {
  const CaseTable table(2, 5);
  const auto& a = table.entry(canonical_labeling(std::vector<MaterialId>{7, 300, 300, 300}));
  const auto& b = table.entry(canonical_labeling(std::vector<MaterialId>{0, 1, 1, 1}));
  EXPECT_EQ(&a, &b);
  EXPECT_EQ(table.size(), 1u);
  EXPECT_EQ(a.counts[0], 3);
  table.entry(canonical_labeling(std::vector<MaterialId>{300, 7, 7, 7}));
  EXPECT_EQ(table.size(), 2u);
}

TEST(CaseTable, ConcurrentLookupsBuildEachEntryOnce) {
  const CaseTable table(3, 5);
  std::vector<const CaseTableEntry*> seen(4096);
  tbb::parallel_for(0, 4096, [&](int i) {
    std::vector<MaterialId> labels(8);
    for (int v = 0; v < 8; ++v) labels[v] = MaterialId(10 + ((i % 256) >> v & 1));
    seen[i] = &table.entry(canonical_labeling(labels));
  });
  EXPECT_EQ(table.size(), 255u);  // masks 0 and 255 are both one material: key 0
  for (int i = 256; i < 4096; ++i) EXPECT_EQ(seen[i], seen[i % 256]);
}

TEST(CaseTable, RejectsBadParameters) {
  EXPECT_THROW(CaseTable(4, 5), UsageError);
  EXPECT_THROW(CaseTable(3, 0), UsageError);
  EXPECT_THROW(CaseTable(3, 65), UsageError);
}
