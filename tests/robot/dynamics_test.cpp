#include "tarsus/robot/dynamics.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

namespace tarsus {
namespace {

constexpr double kG = 9.81;

// Only a point mass m on the tibia at p (tibia frame); the other links massless.
LegInertias point_mass_on_tibia(double m, const Vec3& p) {
  LegInertias li;
  li.link[2].mass_kg = m;
  li.link[2].com_m = p;
  return li;
}

TEST(Dynamics, GravityTorqueOfPointMassMatchesClosedForm) {
  const LegModel model = default_leg_model();
  const double m = 0.25;
  const double lt = 0.12;  // mass on the tibia axis, lt below the tibia joint
  const LegInertias li = point_mass_on_tibia(m, Vec3(0, 0, -lt));
  for (double q1 : {0.0, 0.3, 0.6}) {
    for (double q2 : {-0.5, 0.0, 0.4}) {
      const JointVector q(0.2, q1, q2);
      const LegKinematics k = forward_kinematics(model, Vec3(0, 0, 0.1), q);
      const JointVector tau = inverse_dynamics(k, li, JointVector::Zero(), JointVector::Zero(), kG);
      // Planar two-link in the leg's vertical plane. Horizontal outward distance of the mass
      // from each joint: femur L_f·cos q1 + lt·sin(q1 + q2) from the femur joint,
      // lt·sin(q1 + q2) from the tibia joint. Holding torque = m g × that distance
      // (positive: the servo lifts the distal end against gravity).
      const double a = q1 + q2;
      EXPECT_NEAR(tau[0], 0.0, 1e-12);  // vertical coxa axis carries no gravity load
      EXPECT_NEAR(tau[1], m * kG * (model.femur_length_m * std::cos(q1) + lt * std::sin(a)), 1e-12);
      EXPECT_NEAR(tau[2], m * kG * lt * std::sin(a), 1e-12);
    }
  }
}

TEST(Dynamics, PointMassInertiaMatchesClosedForm) {
  const LegModel model = default_leg_model();
  const double m = 0.3, lt = 0.1;
  const LegInertias li = point_mass_on_tibia(m, Vec3(0, 0, -lt));
  const JointVector q(0.0, 0.0, 0.0);
  const LegKinematics k = forward_kinematics(model, Vec3::Zero(), q);
  const Mat3 mm = mass_matrix(k, li);
  // At neutral the mass is at horizontal radius r = L_c + L_f from the coxa axis.
  const double r = model.coxa_length_m + model.femur_length_m;
  EXPECT_NEAR(mm(0, 0), m * r * r, 1e-12);
  EXPECT_NEAR(mm(2, 2), m * lt * lt, 1e-12);
  EXPECT_NEAR(mm(1, 1), m * (model.femur_length_m * model.femur_length_m + lt * lt), 1e-12);
}

TEST(Dynamics, MassMatrixSymmetricPositiveAndConsistentWithEnergy) {
  const LegModel model = default_leg_model();
  LinkInertia tibia;
  tibia.mass_kg = 0.2;
  tibia.com_m = Vec3(0.004, -0.003, -0.07);
  tibia.inertia_kgm2 << 4e-4, 1e-5, 2e-5, 1e-5, 4.5e-4, -1e-5, 2e-5, -1e-5, 1e-4;
  const LegInertias li = leg_inertias(model, tibia);
  const JointVector q(0.3, 0.2, -0.25), qd(0.4, -0.6, 0.8);
  const LegKinematics k = forward_kinematics(model, Vec3(0, 0.1, 0.1), q);
  const Mat3 mm = mass_matrix(k, li);
  EXPECT_TRUE(mm.isApprox(mm.transpose(), 1e-12));
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat3>(mm).eigenvalues().minCoeff(), 0.0);
  // Power balance: q̇ᵀ(τ − g) = d/dt(½ q̇ᵀ M q̇) for free motion (q̈ = 0):
  // q̇ᵀ C q̇ = ½ q̇ᵀ Ṁ q̇ (skew-symmetry of Ṁ − 2C).
  const JointVector c = inverse_dynamics(k, li, qd, JointVector::Zero(), 0.0);
  const double h = 1e-6;
  const Mat3 mp = mass_matrix(forward_kinematics(model, Vec3(0, 0.1, 0.1), q + h * qd), li);
  const Mat3 mmn = mass_matrix(forward_kinematics(model, Vec3(0, 0.1, 0.1), q - h * qd), li);
  const Mat3 mdot = (mp - mmn) / (2 * h);
  EXPECT_NEAR(qd.dot(c), 0.5 * qd.dot(mdot * qd), 1e-8);
}

TEST(Dynamics, TibiaInertiaFromGridFrame) {
  const LegModel model = default_leg_model();
  Mat3 ig = Vec3(1e-4, 2e-5, 3e-4).asDiagonal();
  const LinkInertia t = tibia_link_inertia(0.2, Vec3(0.04, 0.08, 0.04), ig, model);
  EXPECT_TRUE(t.com_m.isApprox(Vec3(0, 0, -0.08), 1e-12));
  // Grid y (the long axis) becomes the tibia frame's z.
  EXPECT_NEAR(t.inertia_kgm2(2, 2), 2e-5, 1e-15);
  EXPECT_NEAR(t.inertia_kgm2(1, 1), 3e-4, 1e-15);
}

}  // namespace
}  // namespace tarsus
