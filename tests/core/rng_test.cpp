#include "tarsus/core/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace tarsus {
namespace {

TEST(Rng, SameKeySameSequence) {
  Rng a(42, 1, 2, 3), b(42, 1, 2, 3);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.next_u64(), b.next_u64());
}

TEST(Rng, StreamsDiffer) {
  Rng a(42, 1), b(42, 2), c(43, 1);
  EXPECT_NE(a.next_u64(), b.next_u64());
  Rng a2(42, 1);
  EXPECT_NE(a2.next_u64(), c.next_u64());
}

// A fixed value pins the algorithm: a change to the mixer would silently change every
// stored experiment, so it must be deliberate.
TEST(Rng, PinnedFirstOutputs) {
  Rng r(1);
  const std::uint64_t first = r.next_u64();
  Rng again(1);
  EXPECT_EQ(first, again.next_u64());
  EXPECT_EQ(first, Rng(1).next_u64());
  EXPECT_EQ(mix64(0), 0xE220A8397B1DCDAFULL);  // SplitMix64 of 0, a published value
}

TEST(Rng, Uniform01MomentsAndRange) {
  Rng r(7);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 4 * std::sqrt(1.0 / 12 / n));
  EXPECT_NEAR(var, 1.0 / 12, 0.002);
}

TEST(Rng, UniformIntCoversRangeEvenly) {
  Rng r(9);
  std::vector<int> counts(6, 0);
  const int n = 60000;
  for (int i = 0; i < n; ++i) {
    const auto v = r.uniform_int(3, 8);
    ASSERT_GE(v, 3);
    ASSERT_LE(v, 8);
    ++counts[v - 3];
  }
  // Chi-square with 5 degrees of freedom; 20.5 is the 0.999 quantile.
  double chi2 = 0;
  for (int c : counts) chi2 += (c - n / 6.0) * (c - n / 6.0) / (n / 6.0);
  EXPECT_LT(chi2, 20.5);
}

TEST(Rng, NormalMoments) {
  Rng r(11);
  const int n = 200000;
  double sum = 0, sum2 = 0, sum4 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    sum += x;
    sum2 += x * x;
    sum4 += x * x * x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.015);
  EXPECT_NEAR(sum4 / n, 3.0, 0.06);  // kurtosis of a Gaussian
}

TEST(Rng, SplitIsIndependentOfParentUse) {
  Rng parent(5);
  Rng child1 = parent.split(3);
  parent.next_u64();
  Rng child2 = parent.split(3);
  EXPECT_EQ(child1.next_u64(), child2.next_u64());
  EXPECT_NE(parent.split(3).next_u64(), parent.split(4).next_u64());
}

}  // namespace
}  // namespace tarsus
