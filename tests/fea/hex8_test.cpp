#include "tarsus/fea/hex8.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

namespace tarsus::fea {
namespace {

TEST(Hex8, StiffnessIsSymmetricWithSixRigidModes) {
  const Matrix24 k = hex8_stiffness(elasticity_matrix(3.5e9, 0.36), 0.005);
  EXPECT_EQ((k - k.transpose()).norm(), 0.0);
  Eigen::SelfAdjointEigenSolver<Matrix24> es(k);
  const auto ev = es.eigenvalues();
  const double scale = ev.maxCoeff();
  for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(ev(i)), 1e-9 * scale) << i;
  for (int i = 6; i < 24; ++i) EXPECT_GT(ev(i), 1e-4 * scale) << i;  // full integration: no hourglass
}

TEST(Hex8, RigidRotationGivesNoForce) {
  const double h = 0.005;
  const Matrix24 k = hex8_stiffness(elasticity_matrix(3.5e9, 0.36), h);
  Vector24 u;
  for (int a = 0; a < 8; ++a) {  // small rotation about z: u = ω × x
    const double x = kHexNodeOffsets[a][0] * h, y = kHexNodeOffsets[a][1] * h;
    u.segment<3>(3 * a) << -y * 1e-3, x * 1e-3, 0.0;
  }
  EXPECT_LT((k * u).norm(), 1e-6);
}

TEST(Hex8, LinearFieldGivesExactStrainAtAnyPoint) {
  const double h = 0.005;
  // u = G x with a general gradient G: strain = sym(G) everywhere.
  Eigen::Matrix3d grad;
  grad << 1e-3, 2e-4, -3e-4, 5e-4, -2e-3, 1e-4, 7e-4, 3e-4, 4e-4;
  Vector24 u;
  for (int a = 0; a < 8; ++a) {
    const Eigen::Vector3d x(kHexNodeOffsets[a][0] * h, kHexNodeOffsets[a][1] * h,
                            kHexNodeOffsets[a][2] * h);
    u.segment<3>(3 * a) = grad * x;
  }
  const Vector6 e = hex8_b_matrix(h, 0.3, -0.7, 0.1) * u;
  EXPECT_NEAR(e(0), grad(0, 0), 1e-15);
  EXPECT_NEAR(e(1), grad(1, 1), 1e-15);
  EXPECT_NEAR(e(2), grad(2, 2), 1e-15);
  EXPECT_NEAR(e(3), grad(0, 1) + grad(1, 0), 1e-15);
  EXPECT_NEAR(e(4), grad(1, 2) + grad(2, 1), 1e-15);
  EXPECT_NEAR(e(5), grad(2, 0) + grad(0, 2), 1e-15);
}

TEST(Hex8, StiffnessScalesWithEdgeLength) {
  const Matrix6 d = elasticity_matrix(1.0, 0.3);
  EXPECT_NEAR((hex8_stiffness(d, 2.0) - 2.0 * hex8_stiffness(d, 1.0)).norm(), 0.0, 1e-12);
}

TEST(Hex8, VonMisesOfUniaxialAndShear) {
  Vector6 s = Vector6::Zero();
  s(1) = 7.0;
  EXPECT_DOUBLE_EQ(von_mises(s), 7.0);
  s.setZero();
  s(3) = 2.0;
  EXPECT_NEAR(von_mises(s), 2.0 * std::sqrt(3.0), 1e-12);
  s << 5, 5, 5, 0, 0, 0;  // hydrostatic
  EXPECT_DOUBLE_EQ(von_mises(s), 0.0);
}

}  // namespace
}  // namespace tarsus::fea
