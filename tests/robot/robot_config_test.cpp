#include "tarsus/robot/robot_config.hpp"

#include <gtest/gtest.h>

#include <string>

#include "tarsus/core/error.hpp"
#include "tarsus/core/file_io.hpp"

namespace tarsus {
namespace {

const std::string kRobot = std::string(TARSUS_SOURCE_DIR) + "/configs/robot/flexipod.toml";
const std::string kGait = std::string(TARSUS_SOURCE_DIR) + "/configs/gait/study.toml";

TEST(RobotConfig, ShippedFilesEqualTheDefaults) {
  const LegModel m = load_leg_model(kRobot);
  const LegModel d = default_leg_model();
  EXPECT_DOUBLE_EQ(m.coxa_length_m, d.coxa_length_m);
  EXPECT_DOUBLE_EQ(m.femur_length_m, d.femur_length_m);
  EXPECT_DOUBLE_EQ(m.coxa_y_m, d.coxa_y_m);
  EXPECT_DOUBLE_EQ(m.coxa_link.mass_kg, d.coxa_link.mass_kg);
  EXPECT_TRUE(m.femur_link.inertia_kgm2.isApprox(d.femur_link.inertia_kgm2));
  for (int j = 0; j < kLegJoints; ++j) {
    EXPECT_NEAR(m.joints[j].min_rad, d.joints[j].min_rad, 1e-12);
    EXPECT_NEAR(m.joints[j].max_rad, d.joints[j].max_rad, 1e-12);
    EXPECT_DOUBLE_EQ(m.joints[j].torque_limit_nm, 6.0);
    EXPECT_NEAR(m.joints[j].speed_limit_radps, d.joints[j].speed_limit_radps, 1e-2);
  }
  EXPECT_EQ(m.substeps, d.substeps);
  const Gait g = load_gait(kGait);
  EXPECT_EQ(g.steps, 3000);
  EXPECT_DOUBLE_EQ(g.period_s, 3.0);
  EXPECT_NEAR(g.coxa_amplitude_rad, Gait{}.coxa_amplitude_rad, 1e-15);
  EXPECT_DOUBLE_EQ(g.foot_depth_m, 0.030);
  EXPECT_NO_THROW(check_gait_against_model(g, m, kGait));
}

void expect_error(const std::string& text, const std::string& field, const std::string& needle) {
  try {
    leg_model_from_toml(text, "r.toml");
    FAIL() << "no error for " << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "r.toml");
    EXPECT_EQ(e.field(), field);
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(RobotConfig, EveryFieldIsValidated) {
  expect_error("[joints.tibia]\ntorque_limit_nm = -1.0\n", "joints.tibia.torque_limit_nm", "-1");
  expect_error("[joints.coxa]\nmin_deg = 10\nmax_deg = 5\n", "joints.coxa.max_deg", "min_deg");
  expect_error("[geometry]\nfemur_length_m = \"long\"\n", "geometry.femur_length_m", "number");
  expect_error("[geometry]\ncoxa_axis_xy_m = [0.0]\n", "geometry.coxa_axis_xy_m", "2 numbers");
  expect_error("[links.coxa]\ncom_m = [0.0, nan, 0.0]\n", "links.coxa.com_m[1]", "nan");
  expect_error("[servo]\nsubsteps = 0\n", "servo.substeps", "[1, 1000]");
  expect_error("[servo]\nsubstep = 3\n", "servo.substep", "unknown");
  expect_error("[tibia]\nmass_from = \"clay\"\n", "tibia.mass_from", "voxels, mesh");
  expect_error("[joints]\nankle = {}\n", "joints.ankle", "unknown");
}

TEST(RobotConfig, GaitValidationAndLimits) {
  EXPECT_THROW(gait_from_toml("[stride]\nsteps = -3\n", "g.toml"), InputError);
  EXPECT_THROW(gait_from_toml("[stride]\nperiod = 3\n", "g.toml"), InputError);
  const Gait fast = gait_from_toml("[stride]\nperiod_s = 0.05\nsteps = 50\n", "g.toml");
  try {
    check_gait_against_model(fast, default_leg_model(), "g.toml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "joints.coxa.speed_limit_rpm");
  }
  LegModel narrow = default_leg_model();
  narrow.joints[1].max_rad = 0.2;
  EXPECT_THROW(check_gait_against_model(Gait{}, narrow, "g.toml"), InputError);
}

TEST(RobotConfig, LoadRobotAndGaitKeepsDefaultsAndNamesTheRobotSource) {
  LegModel m = default_leg_model();
  Gait g;
  g.period_s = 0.05;  // too fast for the default servos
  try {
    load_robot_and_gait("", "", m, g);
    FAIL() << "a gait beyond the speed limit passed";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "--robot (defaults)");
  }
  Gait ok;
  EXPECT_NO_THROW(load_robot_and_gait("", "", m, ok));
  EXPECT_DOUBLE_EQ(ok.period_s, Gait{}.period_s);
  EXPECT_THROW(load_robot_and_gait("/nonexistent/robot.toml", "", m, ok), InputError);
}

}  // namespace
}  // namespace tarsus
