#include "tarsus/robot/gait.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace tarsus {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(Gait, ProfileAtStartMiddleEnd) {
  const Gait g;
  const JointCommand s0 = gait_command(g, 0.0);
  EXPECT_NEAR(s0.q_rad[0], 30 * kDeg, 1e-12);   // coxa forward
  EXPECT_NEAR(s0.q_rad[1], 30 * kDeg, 1e-12);   // femur elevated
  EXPECT_NEAR(s0.q_rad[2], -30 * kDeg, 1e-12);  // tibia declined
  const JointCommand s5 = gait_command(g, 0.5 * g.period_s);
  EXPECT_NEAR(s5.q_rad[0], 0.0, 1e-12);
  EXPECT_NEAR(s5.q_rad[1], 0.0, 1e-12);
  EXPECT_NEAR(s5.q_rad[2], 0.0, 1e-12);
  const JointCommand s1 = gait_command(g, g.period_s);
  EXPECT_NEAR(s1.q_rad[0], -30 * kDeg, 1e-12);
  EXPECT_NEAR(s1.q_rad[1], 30 * kDeg, 1e-12);
  EXPECT_NEAR(s1.q_rad[2], -30 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(g.dt_s(), 1e-3);
}

TEST(Gait, DerivativesMatchFiniteDifferences) {
  const Gait g;
  const double h = 1e-5;
  for (double t : {0.1, 0.7, 1.5, 2.2, 2.9}) {
    const JointCommand c = gait_command(g, t);
    const JointCommand p = gait_command(g, t + h);
    const JointCommand m = gait_command(g, t - h);
    for (int j = 0; j < kLegJoints; ++j) {
      EXPECT_NEAR(c.qd_radps[j], (p.q_rad[j] - m.q_rad[j]) / (2 * h), 1e-8);
      EXPECT_NEAR(c.qdd_radps2[j], (p.qd_radps[j] - m.qd_radps[j]) / (2 * h), 1e-7);
    }
  }
}

}  // namespace
}  // namespace tarsus
