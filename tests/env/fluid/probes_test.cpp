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

// A resting column (80 × 80 mm, 60 mm of water, 3 072 particles) is hydrostatic: the
// layer means of the time-averaged pressure (0.2 s after 0.3 s of relaxation), away from
// the walls' kernel support, match the weight of the water above per unit area.
TEST(RestingColumn, PressureProfileIsHydrostatic) {
  const FluidParams p;
  const RestingColumnResult r = resting_column(p);
  ASSERT_GE(r.profile.size(), 8u);
  EXPECT_LT(r.rms_pressure_error, 0.02);
  EXPECT_LT(r.max_pressure_error, 0.03);
  EXPECT_NEAR(r.pressure_gradient_pa_per_m, p.density_kg_per_m3 * p.gravity_mps2,
              0.05 * p.density_kg_per_m3 * p.gravity_mps2);
  EXPECT_EQ(r.truncated_neighbours, 0);
  EXPECT_LT(r.max_speed_mps, 0.1);
}

}  // namespace
}  // namespace tarsus::fluid
