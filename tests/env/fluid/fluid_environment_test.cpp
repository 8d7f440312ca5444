#include "tarsus/env/fluid/fluid_environment.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "tarsus/env/probes.hpp"
#include "tarsus/env/registry.hpp"

namespace tarsus::fluid {
namespace {

std::string temp_cache() {
  const auto d = std::filesystem::temp_directory_path() / "tarsus-fluid-test-cache";
  std::filesystem::create_directories(d);
  return d.string();
}

TankSpec small_tank() {
  TankSpec t;
  t.size_x_m = 0.08;
  t.size_y_m = 0.06;
  t.depth_m = 0.04;
  t.relax_time_s = 0.15;
  return t;
}

TEST(TankCache, WritesOnceThenLoadsTheSameParticles) {
  const std::string dir = temp_cache();
  FluidParams p;
  const TankSpec t = small_tank();
  std::filesystem::remove_all(dir);
  bool cached = true;
  const auto a = relaxed_tank(p, t, dir, &cached);
  EXPECT_FALSE(cached);
  const auto b = relaxed_tank(p, t, dir, &cached);
  EXPECT_TRUE(cached);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]);
  // Another parameter → another hash; a wrong hash is not accepted.
  TankSpec t2 = t;
  t2.depth_m = 0.035;
  EXPECT_NE(tank_hash(p, t), tank_hash(p, t2));
  std::vector<Vec3> out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_FALSE(read_tank_cache(e.path().string(), tank_hash(p, t2), out));
}

// A box held still, half submerged: the fluid pushes it up by about its submerged weight.
TEST(FluidEnvironment, StepsABodyAndReturnsAFiniteWrench) {
  FluidEnvironment env(FluidParams{}, small_tank(), temp_cache());
  env.set_body(probes::make_box_mesh(Vec3(0.01, 0.01, 0.02)));
  BodyState s;
  s.pose.translation() = Vec3(0.0, 0.0, 0.0);
  Wrench w;
  Vec3 mean = Vec3::Zero();
  for (int i = 0; i < 150; ++i) {
    const StepStatus st = env.step(s, 1e-3, w);
    ASSERT_TRUE(st.ok) << st.reason;
    if (i >= 100) mean += w.force_n / 50.0;
  }
  EXPECT_TRUE(w.force_n.allFinite());
  // The fluid inside the box (and within d0 of its particles) was carved at the first step,
  // so the tank starts without the violent expulsion; the water still has to settle around
  // the box, so only a loose bound here (the settled buoyancy check is the submerged-box
  // probe).
  EXPECT_GT(env.carved(), 0u);
  EXPECT_LT(env.solver().last_stats().max_speed_mps, 1.0);
  const double archimedes = 1000 * 9.81 * 0.02 * 0.02 * 0.02;  // lower half submerged
  EXPECT_LT(std::abs(mean.z()), 10.0 * archimedes);
  EXPECT_EQ(env.stats().control_steps, 150);
  env.reset();
  EXPECT_EQ(env.stats().control_steps, 0);
}

TEST(Registry, MakesFluidByName) {
  const auto names = environment_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "fluid"), names.end());
}

}  // namespace
}  // namespace tarsus::fluid
