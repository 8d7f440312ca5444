#include "tarsus/env/fluid/probes.hpp"

#include <gtest/gtest.h>

namespace tarsus::fluid {
namespace {

TEST(MartinMoyce, InterpolatesTheSeries) {
  EXPECT_DOUBLE_EQ(martin_moyce_front(1.997), 2.292);
  EXPECT_NEAR(martin_moyce_front(0.5 * (1.997 + 2.547)), 0.5 * (2.292 + 2.995), 1e-12);
}

// Small, quick dam break (a = 5 cm, 800 particles): stable, front moves ahead monotonically
// and lies within 25 % of Martin & Moyce (the 10 % check at a = 10 cm is a validation case).
TEST(DamBreak, SmallColumnFollowsMartinMoyce) {
  FluidParams p;
  DamBreakOptions o;
  o.column_width_m = 0.05;
  o.end_T = 2.6;
  const DamBreakResult r = dam_break(p, o);
  ASSERT_GT(r.samples.size(), 10u);
  for (std::size_t i = 1; i < r.samples.size(); ++i)
    EXPECT_GE(r.samples[i].front_m, r.samples[i - 1].front_m - 0.5 * p.spacing_m);
  EXPECT_LT(dam_break_max_error(r, 1.0), 0.25);
}

}  // namespace
}  // namespace tarsus::fluid
