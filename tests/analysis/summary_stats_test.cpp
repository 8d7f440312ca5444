#include "tarsus/analysis/summary_stats.hpp"

#include <gtest/gtest.h>

namespace {

using namespace tarsus::analysis;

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
