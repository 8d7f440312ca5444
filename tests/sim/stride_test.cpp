#include "tarsus/sim/stride.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "tarsus/robot/dynamics.hpp"
#include "tarsus/shape/mass_properties.hpp"
#include "test_environments.hpp"

// Counts heap allocations (malloc/free pairs; GCC cannot see that new and delete match).
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
// Counts heap allocations (for the no-allocation-in-the-loop check).
namespace {
std::atomic<long> g_allocations{0};
}
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace tarsus {
namespace {

LinkInertia tibia_of(const TriangleMesh& mesh, const LegModel& model) {
  const MassProperties mp = mass_properties(mesh, model.tibia_density_kg_m3);
  return tibia_link_inertia(mp.mass_kg, mp.com_m, mp.inertia_kgm2, model);
}

TEST(Stride, MountHeightPutsTheFootTipAtTheGaitDepth) {
  const LegModel model = default_leg_model();
  const Gait gait;
  const TriangleMesh rod = testenv::rod_leg(0.01);
  const Vec3 o = coxa_origin(rod, model, gait);
  EXPECT_NEAR(o.z(), 0.160 - 0.030, 1e-12);
  const LegKinematics k = forward_kinematics(model, o, JointVector::Zero());
  double zmin = 1e9;
  for (const Vec3& v : rod.vertices) {
    zmin = std::min(zmin, (k.tibia_pose * grid_point_in_tibia_frame(v, model)).z());
  }
  EXPECT_NEAR(zmin, -0.030, 1e-12);
}

// A leg that never touches material costs only its link dynamics: env torque exactly 0,
// and the servo torque equals the inverse dynamics of the commanded motion.
TEST(Stride, NoContactCostsOnlyLinkDynamics) {
  const LegModel model = default_leg_model();
  const Gait gait;
  const TriangleMesh rod = testenv::rod_leg(0.01);
  const LinkInertia tibia = tibia_of(rod, model);
  testenv::NoContact env;
  const StrideResult r = evaluate_stride(rod, tibia, model, gait, env);
  ASSERT_TRUE(r.ok) << r.reject_reason;
  EXPECT_EQ(env.steps, gait.steps);
  EXPECT_EQ(r.env_torque_mean_nm, 0.0);
  EXPECT_EQ(r.saturated_fraction, 0.0);
  EXPECT_LT(r.max_tracking_error_rad, 1e-4);
  // The same stride by inverse dynamics along the command.
  const LegInertias li = leg_inertias(model, tibia);
  const Vec3 origin = coxa_origin(rod, model, gait);
  double expected = 0.0;
  for (int n = 0; n < gait.steps; ++n) {
    const JointCommand c = gait_command(gait, n * gait.dt_s());
    const LegKinematics k = forward_kinematics(model, origin, c.q_rad);
    JointVector tau = inverse_dynamics(k, li, c.qd_radps, c.qdd_radps2, model.gravity_mps2);
    for (int j = 0; j < kLegJoints; ++j) tau[j] += model.joints[j].armature_kgm2 * c.qdd_radps2[j];
    expected += tau.cwiseAbs().sum();
  }
  expected /= gait.steps;
  EXPECT_GT(r.torque_mean_nm, 0.05);  // gravity holds the femur and tibia
  EXPECT_NEAR(r.torque_mean_nm, expected, 2e-3 * expected);
  // Without feedforward the PD servo alone carries the load, tracking within a few mrad.
  LegModel pd = model;
  pd.feedforward = false;
  const StrideResult rp = evaluate_stride(rod, tibia, pd, gait, env);
  ASSERT_TRUE(rp.ok);
  EXPECT_EQ(rp.env_torque_mean_nm, 0.0);
  EXPECT_LT(rp.max_tracking_error_rad, 5e-3);
  EXPECT_NEAR(rp.torque_mean_nm, expected, 0.05 * expected);
}

TEST(Stride, ContactLoadsTheJointsThroughTheJacobian) {
  const LegModel model = default_leg_model();
  const Gait gait;
  const TriangleMesh rod = testenv::rod_leg(0.02);
  testenv::SpringFloor floor(0.0, 2.0e4, 50.0);
  const StrideResult r = evaluate_stride(rod, tibia_of(rod, model), model, gait, floor);
  ASSERT_TRUE(r.ok) << r.reject_reason;
  EXPECT_GT(r.env_torque_mean_nm, 0.1);
  EXPECT_GT(r.peak_force_n, 10.0);
  // The trace's env torques are Jᵀ·W of the recorded force (here a pure vertical push).
  ASSERT_EQ(static_cast<int>(r.trace.size()), gait.steps);
  const StrideSample& mid = r.trace[static_cast<std::size_t>(gait.steps / 2)];
  EXPECT_GT(mid.force_n.z(), 0.0);
  EXPECT_NEAR(mid.env_torque_nm[0], 0.0, 1e-9);  // vertical force, vertical coxa axis
  // No contact at the start and the end of the stride (the foot is 25 mm up).
  EXPECT_EQ(r.trace.front().force_n.norm(), 0.0);
  EXPECT_EQ(r.trace.back().force_n.norm(), 0.0);
}

TEST(Stride, HeavyLoadSaturatesAtTheTorqueLimitAndTheLegLags) {
  const LegModel model = default_leg_model();
  const Gait gait;
  const TriangleMesh rod = testenv::rod_leg(0.02);
  const LinkInertia tibia = tibia_of(rod, model);
  testenv::ConstantLoad light(5.0), heavy(80.0);
  const StrideResult a = evaluate_stride(rod, tibia, model, gait, light);
  const StrideResult b = evaluate_stride(rod, tibia, model, gait, heavy);
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_EQ(a.saturated_fraction, 0.0);
  EXPECT_LT(a.max_tracking_error_rad, 1e-3);
  EXPECT_GT(b.saturated_fraction, 0.05);
  EXPECT_DOUBLE_EQ(b.joints[1].peak_abs_nm, 6.0);  // femur: 80 N at ≥ 0.11 m
  for (const JointTorqueStats& j : b.joints) EXPECT_LE(j.peak_abs_nm, 6.0);
  EXPECT_GT(b.joints[1].max_tracking_error_rad, 0.05);  // pushed up: the femur lags
  // A lower configured limit saturates at that limit.
  LegModel weak = model;
  for (JointParams& p : weak.joints) p.torque_limit_nm = 2.5;
  const StrideResult c = evaluate_stride(rod, tibia, weak, gait, light);
  ASSERT_TRUE(c.ok);
  EXPECT_GE(b.saturated_fraction, c.saturated_fraction);
  for (const JointTorqueStats& j : c.joints) EXPECT_LE(j.peak_abs_nm, 2.5);
}

TEST(Stride, UnstableEnvironmentIsARejectionNotACrash) {
  const LegModel model = default_leg_model();
  const Gait gait;
  const TriangleMesh rod = testenv::rod_leg(0.01);
  for (bool nan : {false, true}) {
    testenv::Failing env(100, nan);
    const StrideResult r = evaluate_stride(rod, tibia_of(rod, model), model, gait, env);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.reject_kind, "unstable");
    EXPECT_EQ(r.steps_completed, 100);
    EXPECT_NE(r.reject_reason.find(nan ? "non-finite" : "particle blow-up"), std::string::npos)
        << r.reject_reason;
  }
}

TEST(Stride, NoHeapAllocationInsideTheStepLoop) {
  const LegModel model = default_leg_model();
  const TriangleMesh rod = testenv::rod_leg(0.01);
  const LinkInertia tibia = tibia_of(rod, model);
  testenv::NoContact env;
  auto count = [&](int steps) {
    Gait g;
    g.steps = steps;
    g.period_s = steps * 1e-3;
    const long before = g_allocations.load();
    const StrideResult r = evaluate_stride(rod, tibia, model, g, env);
    EXPECT_TRUE(r.ok);
    return g_allocations.load() - before;
  };
  EXPECT_EQ(count(10), count(3000));
}

TEST(Stride, Deterministic) {
  const LegModel model = default_leg_model();
  const TriangleMesh rod = testenv::rod_leg(0.02);
  testenv::SpringFloor a(0.0, 2.0e4, 50.0), b(0.0, 2.0e4, 50.0);
  const StrideResult ra = evaluate_stride(rod, tibia_of(rod, model), model, Gait{}, a);
  const StrideResult rb = evaluate_stride(rod, tibia_of(rod, model), model, Gait{}, b);
  EXPECT_EQ(ra.torque_mean_nm, rb.torque_mean_nm);
  EXPECT_EQ(ra.env_torque_mean_nm, rb.env_torque_mean_nm);
}

}  // namespace
}  // namespace tarsus
