// The automatic process grid (parallel/decomp.cpp, auto_process_grid): the split with the
// cheaper halo exchange, by the cost model measured on 2 ranks (bench/RESULTS.md, 2026-12-15):
// 4 nz/pz for a split x (strided, packed halos) against nx/px for a split z (whole planes).
#include <gtest/gtest.h>

#include <utility>

#include "../common/poisson_manufactured.hpp"
#include "parallel/decomp.hpp"

using namespace turbid;

namespace {
std::pair<int, int> grid_for(int nx, int nz, int size) {
  const Grid g = turbid::testing::make_test_grid(nx, 8, nz, false);
  int px = 0, pz = 0;
  auto_process_grid(g, size, px, pz);
  return {px, pz};
}
}  // namespace

TEST(AutoProcessGrid, TwoRanksFollowTheMeasuredCosts) {
  EXPECT_EQ(grid_for(80, 80, 2), std::make_pair(1, 2));    // cube-like: z planes (measured 12-15 % faster)
  EXPECT_EQ(grid_for(40, 160, 2), std::make_pair(1, 2));   // long in z (45 % faster)
  EXPECT_EQ(grid_for(288, 8, 2), std::make_pair(2, 1));    // the paper channel's coarse mesh (48 % faster in x)
  EXPECT_EQ(grid_for(1211, 31, 2), std::make_pair(2, 1));  // the paper's mesh
  EXPECT_EQ(grid_for(160, 40, 2), std::make_pair(2, 1));   // the tie (measured alike) keeps x
  EXPECT_EQ(grid_for(96, 40, 2), std::make_pair(1, 2));    // z 96 < x 160 (x's term only where x is split)
}

TEST(AutoProcessGrid, SplitsOnlyWhereEachRankKeepsTwoGhostWidths) {
  EXPECT_EQ(grid_for(64, 1, 2), std::make_pair(2, 1));  // 2-D grids never split z
  EXPECT_EQ(grid_for(16, 6, 2), std::make_pair(2, 1));  // z would cost less (16 < 24), but 3 planes per rank < 2 ng = 4
  EXPECT_EQ(grid_for(6, 64, 2), std::make_pair(1, 2));  // nx too short for x
  const auto [px, pz] = grid_for(64, 64, 4);            // 4 ranks: 4 x 1 costs 256, 2 x 2 160, 1 x 4 64
  EXPECT_EQ(px * pz, 4);
  EXPECT_EQ(std::make_pair(px, pz), std::make_pair(1, 4));
  EXPECT_EQ(grid_for(256, 16, 4), std::make_pair(4, 1));  // 4 x 1: 64, 2 x 2: 32 + 128, 1 x 4: 256
  EXPECT_EQ(grid_for(6, 6, 4), std::make_pair(2, 2));     // 2 ng fits nowhere, ng (3 >= 2) does: 2 x 2
  EXPECT_EQ(grid_for(5, 5, 3), std::make_pair(1, 3));     // nothing fits: the old rule (x, then z; make_decomp refuses)
}
