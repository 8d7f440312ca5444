#include "tarsus/analysis/voxel_similarity.hpp"

#include <gtest/gtest.h>

#include "tarsus/core/error.hpp"

namespace {

using tarsus::VoxelGrid;
using tarsus::analysis::voxel_similarity;

TEST(VoxelSimilarity, CountsByHand) {
  VoxelGrid a, b;  // 16×32×16 = 8192 cells
  a.set(0, 0, 0, true);
  a.set(1, 0, 0, true);
  a.set(2, 0, 0, true);
  b.set(1, 0, 0, true);
  b.set(2, 0, 0, true);
  b.set(3, 0, 0, true);
  const auto s = voxel_similarity(a, b);
  EXPECT_EQ(s.both, 2);
  EXPECT_EQ(s.either, 4);
  EXPECT_DOUBLE_EQ(s.jaccard, 0.5);
  EXPECT_DOUBLE_EQ(s.agreement_percent, 100.0 * (8192 - 2) / 8192);
  const auto self = voxel_similarity(a, a);
  EXPECT_DOUBLE_EQ(self.agreement_percent, 100.0);
  EXPECT_DOUBLE_EQ(self.jaccard, 1.0);
  EXPECT_DOUBLE_EQ(voxel_similarity(VoxelGrid{}, VoxelGrid{}).jaccard, 1.0);
}

TEST(VoxelSimilarity, ComplementsDisagreeEverywhere) {
  VoxelGrid a, b;
  for (int j = 0; j < 32; ++j)
    for (int k = 0; k < 16; ++k)
      for (int i = 0; i < 16; ++i) {
        a.set(i, j, k, (i + j + k) % 2 == 0);
        b.set(i, j, k, (i + j + k) % 2 == 1);
      }
  const auto s = voxel_similarity(a, b);
  EXPECT_DOUBLE_EQ(s.agreement_percent, 0.0);
  EXPECT_DOUBLE_EQ(s.jaccard, 0.0);
}

TEST(VoxelSimilarity, DifferentGridsRefused) {
  EXPECT_THROW(voxel_similarity(VoxelGrid{}, VoxelGrid(8, 8, 8, 0.005)), tarsus::InputError);
}

}  // namespace
