#include "tarsus/env/soil/scm_terrain.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tarsus/core/error.hpp"
#include "tarsus/env/probes.hpp"
#include "tarsus/env/soil/bekker.hpp"
#include "tarsus/env/soil/soil_probes.hpp"

namespace tarsus::soil {
namespace {

// Plate sinkage within 2 % of Bekker for every preset at two plate sizes.
TEST(ScmTerrain, PlateSinkageMatchesBekkerForEveryPreset) {
  for (const std::string& name : soil_preset_names()) {
    const SoilParams p = soil_preset(name);
    for (double side : {0.05, 0.10}) {
      const double load = load_for_sinkage_n(p, side, 0.015);
      const PlateSinkageCheck c = plate_sinkage_check(p, side, load);
      EXPECT_NEAR(c.sinkage_m / c.bekker_sinkage_m, 1.0, 0.02)
          << name << " W=" << side << " sinkage " << c.sinkage_m << " bekker "
          << c.bekker_sinkage_m << " patch b " << c.patch_b_m;
      EXPECT_NEAR(c.patch_b_m / c.b_m, 1.0, 0.02) << name;
    }
  }
}

TEST(ScmTerrain, WidePlateSinksLessThanThinRod) {
  const SoilParams p = soil_preset("dry-sand");
  const double load = 20.0;
  const double plate = plate_sinkage_check(p, 0.10, load).sinkage_m;
  const double rod = plate_sinkage_check(p, 0.01, load).sinkage_m;
  EXPECT_GT(plate, 0.0);
  EXPECT_LT(plate, 0.2 * rod) << "plate " << plate << " rod " << rod;
}

TEST(ScmTerrain, UnloadingAndReloadingAreElastic) {
  for (const char* name : {"dry-sand", "clay"}) {
    const SoilParams p = soil_preset(name);
    const double load = load_for_sinkage_n(p, 0.1, 0.015);
    const UnloadReloadCheck c = unload_reload_check(p, 0.1, load);
    // Unloading recovers the elastic part σ/K_e only.
    const double elastic = load / 0.01 / p.elastic_modulus_pa_per_m;
    EXPECT_NEAR(c.loaded_sinkage_m - c.unloaded_sinkage_m, 0.95 * elastic, 0.05 * elastic) << name;
    EXPECT_NEAR(c.reloaded_sinkage_m, c.loaded_sinkage_m, 1e-3 * c.loaded_sinkage_m) << name;
    EXPECT_NEAR(c.plastic_reloaded_m, c.plastic_loaded_m, 1e-3 * c.plastic_loaded_m) << name;
  }
}

TEST(ScmTerrain, ShearSaturatesAtMohrCoulomb) {
  for (const char* name : {"dry-sand", "clay", "chrono-mid"}) {
    const SoilParams p = soil_preset(name);
    const double load = load_for_sinkage_n(p, 0.1, 0.015);
    const ShearCheck c = shear_saturation_check(p, 0.1, load, 20.0 * p.shear_modulus_m);
    EXPECT_NEAR(c.normal_force_n, load, 0.01 * load) << name;
    EXPECT_NEAR(c.contact_area_m2, 0.01, 1e-9) << name;
    EXPECT_NEAR(c.shear_force_n / c.reference_n, 1.0, 1e-3) << name;
  }
}

TEST(ScmTerrain, GridConvergenceOfPlateSinkage) {
  const SoilParams p = soil_preset("lete-sand");
  const double load = load_for_sinkage_n(p, 0.1, 0.015);
  ScmGridOptions coarse, fine;
  fine.spacing_m = 0.00125;
  const double a = plate_sinkage_check(p, 0.1, load, coarse).sinkage_m;
  const double b = plate_sinkage_check(p, 0.1, load, fine).sinkage_m;
  EXPECT_NEAR(a / b, 1.0, 0.02);
}

TEST(ScmTerrain, NoContactAboveTheSurface) {
  ScmTerrain t(soil_preset("dry-sand"));
  t.set_body(probes::make_box_mesh(Vec3(0.01, 0.01, 0.08)));
  BodyState s;
  s.pose.translation() = Vec3(0.0, 0.0, 0.081);
  Wrench w;
  ASSERT_TRUE(t.step(s, 1e-3, w).ok);
  EXPECT_EQ(w.force_n, Vec3::Zero());
  EXPECT_EQ(t.last_stats().touched_nodes, 0);
}

TEST(ScmTerrain, RotatedBodyUsesExactLowerSurface) {
  // A box tilted 30° about y: the lowest node hit must lie on the tilted bottom face.
  ScmTerrain t(soil_preset("dry-sand"));
  t.set_body(probes::make_box_mesh(Vec3(0.02, 0.02, 0.005)));
  BodyState s;
  s.pose = Eigen::Isometry3d(Eigen::AngleAxisd(0.5235987755982988, Vec3::UnitY()));
  s.pose.translation() = Vec3(0.0, 0.0, 0.0);
  Wrench w;
  ASSERT_TRUE(t.step(s, 1e-3, w).ok);
  // Deepest point of the rotated box: corner at depth 0.02·sin30 + 0.005·cos30.
  const double deepest = 0.02 * 0.5 + 0.005 * std::cos(0.5235987755982988);
  EXPECT_LE(t.last_stats().max_sinkage_m, deepest + 1e-12);
  EXPECT_GT(t.last_stats().max_sinkage_m, deepest - 0.0025);
  EXPECT_GT(w.force_n.z(), 0.0);
}

TEST(ScmTerrain, ResetRestoresTheSurface) {
  ScmTerrain t(soil_preset("clay"));
  probes::plate_sinkage(t, 0.05, 50.0);
  EXPECT_GT(t.max_plastic_sinkage_m(), 0.0);
  t.reset();
  EXPECT_EQ(t.max_plastic_sinkage_m(), 0.0);
}

TEST(ScmTerrain, HeightFieldReportsPlasticSurface) {
  ScmTerrain t(soil_preset("dry-sand"));
  probes::plate_sinkage(t, 0.05, 20.0);
  HeightField h;
  ASSERT_TRUE(t.height_field(h));
  EXPECT_EQ(h.nx, t.nx());
  EXPECT_EQ(h.height_m.size(), static_cast<std::size_t>(h.nx * h.ny));
  double lowest = 0.0;
  for (double z : h.height_m) lowest = std::min(lowest, z);
  EXPECT_LT(lowest, -0.001);
}

TEST(ScmTerrain, BadGridSpacingIsAnInputError) {
  ScmGridOptions g;
  g.spacing_m = 0.0;
  EXPECT_THROW(ScmTerrain(soil_preset("dry-sand"), g), tarsus::InputError);
}

}  // namespace
}  // namespace tarsus::soil
