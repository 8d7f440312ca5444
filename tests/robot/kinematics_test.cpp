#include "tarsus/robot/kinematics.hpp"

#include <gtest/gtest.h>

#include "tarsus/robot/leg_model.hpp"

namespace tarsus {
namespace {

TEST(Kinematics, NeutralPoseHangsStraightDown) {
  const LegModel m = default_leg_model();
  const Vec3 origin(0.0, 0.158, 0.13);
  const LegKinematics k = forward_kinematics(m, origin, JointVector::Zero());
  // Femur horizontal, reaching along −y.
  EXPECT_TRUE(k.joint_position_m[1].isApprox(origin + Vec3(0, -0.066, 0), 1e-12));
  EXPECT_TRUE(k.joint_position_m[2].isApprox(origin + Vec3(0, -0.176, 0), 1e-12));
  // Grid +y (down the leg) is world −z; the grid's top-face centre is on the tibia axis.
  const Vec3 foot_grid(0.040, 0.160, 0.040);
  const Vec3 foot = k.tibia_pose * grid_point_in_tibia_frame(foot_grid, m);
  EXPECT_TRUE(foot.isApprox(k.joint_position_m[2] + Vec3(0, 0, -0.160), 1e-12));
  // Grid +x is world +x (the sweep direction).
  const Vec3 side = k.tibia_pose * grid_point_in_tibia_frame(Vec3(0.080, 0.0, 0.040), m);
  EXPECT_TRUE(side.isApprox(k.joint_position_m[2] + Vec3(0.040, 0, 0), 1e-12));
  EXPECT_NEAR(grid_to_tibia_rotation().determinant(), 1.0, 1e-12);
}

TEST(Kinematics, SignConventions) {
  const LegModel m = default_leg_model();
  const Vec3 origin(0.0, 0.0, 0.0);
  // Positive coxa swings the leg forward (+x).
  EXPECT_GT(forward_kinematics(m, origin, JointVector(0.3, 0, 0)).joint_position_m[2].x(), 0.0);
  // Positive femur is elevation.
  EXPECT_GT(forward_kinematics(m, origin, JointVector(0, 0.3, 0)).joint_position_m[2].z(), 0.0);
  // tibia = −femur keeps the tibia vertical.
  const LegKinematics k = forward_kinematics(m, origin, JointVector(0.2, 0.4, -0.4));
  EXPECT_TRUE((k.rotation[2] * grid_to_tibia_rotation() * Vec3::UnitY()).isApprox(-Vec3::UnitZ(), 1e-12));
}

// Foot point in world for configuration q.
Vec3 point_world(const LegModel& m, const JointVector& q, const Vec3& p_tibia) {
  return forward_kinematics(m, Vec3(0.01, 0.15, 0.12), q).tibia_pose * p_tibia;
}

TEST(Kinematics, WrenchTorquesMatchFiniteDifferencesOfForwardKinematics) {
  const LegModel m = default_leg_model();
  const Vec3 origin(0.01, 0.15, 0.12);
  const Vec3 p_tibia(0.013, -0.021, -0.145);  // a point on the tibia, tibia frame
  const Vec3 force(1.7, -2.3, 5.1);
  for (const JointVector& q :
       {JointVector(0.0, 0.0, 0.0), JointVector(0.4, 0.3, -0.3), JointVector(-0.5, 0.1, 0.6)}) {
    const LegKinematics k = forward_kinematics(m, origin, q);
    const Vec3 x = k.tibia_pose * p_tibia;
    // The wrench of a point force: F and (x − p2) × F about the tibia origin.
    const JointVector tau = wrench_joint_torques(k, force, (x - k.joint_position_m[2]).cross(force));
    const double h = 1e-6;
    for (int j = 0; j < kLegJoints; ++j) {
      const JointVector dq = JointVector::Unit(j) * h;
      const Vec3 dx = (point_world(m, q + dq, p_tibia) - point_world(m, q - dq, p_tibia)) / (2 * h);
      EXPECT_NEAR(tau[j], force.dot(dx), 1e-7) << "joint " << j;  // τ_j = F·∂x/∂q_j
    }
    // A pure couple as well: τ_j = T·(∂ orientation/∂q_j) = T·a_j.
    const Vec3 couple(0.3, 0.2, -0.4);
    const JointVector tc = wrench_joint_torques(k, Vec3::Zero(), couple);
    for (int j = 0; j < kLegJoints; ++j) EXPECT_NEAR(tc[j], couple.dot(k.axis[j]), 1e-12);
  }
}

TEST(Kinematics, TibiaVelocityMatchesFiniteDifferences) {
  const LegModel m = default_leg_model();
  const Vec3 origin(0.0, 0.158, 0.1);
  const JointVector q(0.3, 0.2, -0.1), qd(0.5, -0.7, 0.9);
  const LegKinematics k = forward_kinematics(m, origin, q);
  Vec3 v, w;
  tibia_velocity(k, qd, v, w);
  const double h = 1e-6;
  const LegKinematics kp = forward_kinematics(m, origin, q + h * qd);
  const LegKinematics km = forward_kinematics(m, origin, q - h * qd);
  EXPECT_TRUE(v.isApprox((kp.joint_position_m[2] - km.joint_position_m[2]) / (2 * h), 1e-6));
  const Mat3 dr = (kp.rotation[2] - km.rotation[2]) / (2 * h);
  const Mat3 skew = dr * k.rotation[2].transpose();  // [ω]×
  EXPECT_NEAR(w.x(), skew(2, 1), 1e-6);
  EXPECT_NEAR(w.y(), skew(0, 2), 1e-6);
  EXPECT_NEAR(w.z(), skew(1, 0), 1e-6);
}

}  // namespace
}  // namespace tarsus
