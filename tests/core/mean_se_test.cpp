#include "tarsus/core/mean_se.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using tarsus::mean_se;

TEST(MeanSe, MeanSdAndStandardError) {
  const auto m = mean_se({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_EQ(m.n, 8);
  EXPECT_DOUBLE_EQ(m.mean, 5.0);
  // sample sd = sqrt(32/7)
  EXPECT_NEAR(m.sd, std::sqrt(32.0 / 7.0), 1e-15);
  EXPECT_NEAR(m.se, std::sqrt(32.0 / 7.0) / std::sqrt(8.0), 1e-15);
  const double inf = std::numeric_limits<double>::infinity();
  const auto skip = mean_se({1, inf, 3});
  EXPECT_EQ(skip.n, 2);
  EXPECT_DOUBLE_EQ(skip.mean, 2.0);
  EXPECT_TRUE(std::isnan(mean_se({}).mean));
  EXPECT_TRUE(std::isnan(mean_se({1.0}).se));
}

}  // namespace
