// The leg-shape contrast the study relies on, in the real soil model: under the same
// vertical load a wide flat foot sinks far less than a thin rod (Bekker: p = (k_c/b + k_φ)·zⁿ).
#include <gtest/gtest.h>

#include "tarsus/env/registry.hpp"
#include "tarsus/robot/kinematics.hpp"
#include "test_environments.hpp"

namespace tarsus {
namespace {

// Lowers the leg quasi-statically (20 mm/s) until the soil carries load_n; returns the
// foot's depth below z = 0 then, or a negative number if it never does within 60 mm.
double sinkage_under_load(const TriangleMesh& leg, double load_n) {
  auto env = make_environment("soil");
  env->set_body(leg);
  env->reset();
  const Mat3 r = grid_to_tibia_rotation();
  const Vec3 foot = r * Vec3(0.04, 0.16, 0.04);
  const double dt = 1e-3, speed = 0.02;
  for (int n = 0; n < 3000; ++n) {
    const double depth = n * dt * speed - 0.002;
    BodyState s;
    s.pose.linear() = r;
    s.pose.translation() = Vec3(0.0, 0.0, -depth) - foot;
    s.linear_velocity_mps = Vec3(0.0, 0.0, -speed);
    Wrench w;
    const StepStatus st = env->step(s, dt, w);
    EXPECT_TRUE(st.ok) << st.reason;
    if (w.force_n.z() >= load_n) return depth;
  }
  return -1.0;
}

TEST(SoilSinkage, WideFlatFootSinksLessThanAThinRod) {
  const double rod = sinkage_under_load(testenv::rod_leg(0.010), 5.0);
  const double foot = sinkage_under_load(testenv::rod_leg(0.010, 0.060), 5.0);
  ASSERT_GT(rod, 0.0);
  ASSERT_GT(foot, 0.0);
  EXPECT_LT(foot, 0.25 * rod) << "rod " << rod << " m, foot " << foot << " m";
}

}  // namespace
}  // namespace tarsus
