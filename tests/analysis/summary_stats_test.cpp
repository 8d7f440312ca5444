#include "tarsus/analysis/summary_stats.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using namespace tarsus::analysis;

TEST(SummaryStats, MeanAndStandardError) {
  const auto m = mean_se({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_EQ(m.n, 8);
  EXPECT_DOUBLE_EQ(m.mean, 5.0);
  // sample sd = sqrt(32/7)
  EXPECT_NEAR(m.se, std::sqrt(32.0 / 7.0) / std::sqrt(8.0), 1e-15);
  const double inf = std::numeric_limits<double>::infinity();
  const auto skip = mean_se({1, inf, 3});
  EXPECT_EQ(skip.n, 2);
  EXPECT_DOUBLE_EQ(skip.mean, 2.0);
  EXPECT_TRUE(std::isnan(mean_se({}).mean));
  EXPECT_TRUE(std::isnan(mean_se({1.0}).se));
}

TEST(SummaryStats, ConvergenceIndex) {
  // Final 100; within 1 %: |s − 100| ≤ 1 from index 3 on (index 4 dips out? no: 100.5).
  EXPECT_EQ(convergence_index({200, 150, 102, 100.9, 100.5, 100}), 3);
  // A late excursion resets it.
  EXPECT_EQ(convergence_index({100, 100, 105, 100}), 3);
  EXPECT_EQ(convergence_index({5, 5, 5}), 0);
  // Final value 0: must equal it.
  EXPECT_EQ(convergence_index({3, 1, 0, 0}), 2);
  EXPECT_EQ(convergence_index({}), -1);
}

}  // namespace
