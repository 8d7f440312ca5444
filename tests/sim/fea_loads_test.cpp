#include "tarsus/sim/fea_loads.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "tarsus/core/error.hpp"
#include "test_environments.hpp"

namespace tarsus {
namespace {

TEST(FeaLoads, PercentileInterpolatesBetweenClosestRanks) {
  EXPECT_DOUBLE_EQ(percentile_linear({4, 1, 3, 2}, 50.0), 2.5);
  EXPECT_DOUBLE_EQ(percentile_linear({5}, 95.0), 5.0);
  std::vector<double> v;
  for (int i = 1; i <= 20; ++i) v.push_back(i);
  EXPECT_NEAR(percentile_linear(v, 95.0), 19.05, 1e-12);  // numpy.percentile(1..20, 95)
  EXPECT_DOUBLE_EQ(percentile_linear(v, 100.0), 20.0);
  EXPECT_DOUBLE_EQ(percentile_linear(v, 0.0), 1.0);
}

TEST(FeaLoads, PressureFromForceUsesTheImmersedProjectedArea) {
  TriangleMesh box;
  testenv::add_box(box, Vec3(0, 0, 0), Vec3(0.01, 0.02, 0.01));
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Vec3(0, 0, -0.05);  // all below the surface
  // Pushed up: the downward faces (0.01 × 0.02 m) carry it.
  EXPECT_NEAR(contact_pressure_from_force(box, pose, Vec3(0, 0, 10.0)), 10.0 / 2e-4, 1e-6);
  // Pushed along +x: the −x face, 0.02 × 0.01 m.
  EXPECT_NEAR(contact_pressure_from_force(box, pose, Vec3(4.0, 0, 0)), 4.0 / 2e-4, 1e-6);
  // Above the surface: no area, no pressure.
  pose.translation() = Vec3(0, 0, 0.05);
  EXPECT_EQ(contact_pressure_from_force(box, pose, Vec3(0, 0, 10.0)), 0.0);
}

TEST(FeaLoads, ConstantLoadGivesItsForceTimesTheSafetyFactor) {
  testenv::ConstantLoad env(25.0);  // +z on the lowest vertex while it is below z = 0
  EvaluationConfig config;
  config.gait.steps = 300;  // a short stride keeps the test fast
  FeaLoadsOptions o;
  o.legs = 3;
  o.seed = 5;
  o.safety_factor = 1.5;
  const FeaLoadsMeasurement m = measure_fea_loads("test", "constant", config, env, o);
  ASSERT_EQ(m.samples.size(), 3u);
  EXPECT_GE(m.drawn, 3);
  for (const StrideLoadSample& s : m.samples) {
    EXPECT_NEAR(s.peak_force_n, 25.0, 1e-9);
    EXPECT_FALSE(s.pressure_from_model);  // the test environment reports no pressure
    EXPECT_GT(s.immersion_depth_m, 0.02);  // foot 30 mm deep mid-stride
    EXPECT_LT(s.immersion_depth_m, 0.05);
    // Up in the world is up the leg (grid −y) while the tibia is near vertical.
    EXPECT_LT(s.peak_force_grid_n.y(), -0.8 * 25.0);
  }
  const fea::StoredLoads& st = m.stored;
  EXPECT_EQ(st.loads.environment, "test");
  EXPECT_EQ(st.preset, "constant");
  EXPECT_NEAR(st.loads.peak_foot_force_n.norm(), 1.5 * 25.0, 1e-9);
  EXPECT_NEAR(st.provenance.peak_foot_force_percentile_n, 25.0, 1e-9);
  EXPECT_NEAR(st.loads.pressure_direction.norm(), 1.0, 1e-12);
  EXPECT_EQ(st.provenance.legs, 3);
  EXPECT_EQ(st.provenance.screened_legs, 3);
  EXPECT_EQ(st.provenance.stride_steps, 300);
  EXPECT_NE(st.provenance.command.find("--legs 3 --seed 5"), std::string::npos);

  // Same seed, same loads.
  const FeaLoadsMeasurement again = measure_fea_loads("test", "constant", config, env, o);
  EXPECT_EQ(again.stored.loads.contact_pressure_pa, st.loads.contact_pressure_pa);
  EXPECT_EQ(again.stored.loads.peak_foot_force_n, st.loads.peak_foot_force_n);
}

TEST(FeaLoads, PressureFromForceWhenTheModelReportsNone) {
  testenv::SpringFloor env(0.0, 2.0e4, 50.0);  // force grows with depth: peak when deepest
  EvaluationConfig config;
  config.gait.steps = 300;
  FeaLoadsOptions o;
  o.legs = 2;
  o.screen_legs = false;
  const FeaLoadsMeasurement m = measure_fea_loads("test", "floor", config, env, o);
  for (const StrideLoadSample& s : m.samples) {
    EXPECT_FALSE(s.pressure_from_model);
    EXPECT_GT(s.peak_force_n, 0.0);
    EXPECT_GT(s.peak_contact_pressure_pa, 0.0);
  }
  EXPECT_NEAR(m.stored.loads.contact_pressure_pa, 1.5 * m.stored.provenance.contact_pressure_percentile_pa, 1e-9);
  EXPECT_EQ(m.stored.provenance.screened_legs, 0);
  EXPECT_NE(m.stored.provenance.pressure_source.find("force / immersed projected area"), std::string::npos);
}

TEST(FeaLoads, RefusesBadOptions) {
  testenv::NoContact env;
  FeaLoadsOptions o;
  o.legs = 0;
  EXPECT_THROW(measure_fea_loads("t", "p", EvaluationConfig{}, env, o), InputError);
  o.legs = 1;
  o.percentile = 101;
  EXPECT_THROW(measure_fea_loads("t", "p", EvaluationConfig{}, env, o), InputError);
  o.percentile = 95;
  o.safety_factor = 0.5;
  EXPECT_THROW(measure_fea_loads("t", "p", EvaluationConfig{}, env, o), InputError);
}

TEST(FeaLoads, PathsAndMissingFileMessage) {
  EXPECT_EQ(fea_loads_path("soil", "my/sand.toml"), "my/sand.fea-loads.toml");
  const std::filesystem::path named = fea_loads_path("soil", "");
  EXPECT_EQ(named.filename(), "dry-sand.fea-loads.toml");
  EXPECT_EQ(named.parent_path().filename(), "soil");
  EXPECT_EQ(std::filesystem::path(fea_loads_path("gravel", "gravel-8mm-graded")).filename(),
            "gravel-8mm-graded.fea-loads.toml");
  try {
    load_stored_fea_loads("soil", "/nonexistent/folder/sand.toml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "/nonexistent/folder/sand.fea-loads.toml");
    EXPECT_NE(std::string(e.what()).find("tarsus fea-loads --env soil"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tarsus
