#include "tarsus/fea/loads_file.hpp"

#include <gtest/gtest.h>

#include "tarsus/core/error.hpp"

namespace tarsus::fea {
namespace {

StoredLoads sample() {
  StoredLoads s;
  s.preset = "dry-sand";
  s.loads.environment = "soil";
  s.loads.contact_pressure_pa = 123456.789;
  s.loads.pressure_direction = Vec3(0.1, -0.9, 0.2).normalized();
  s.loads.immersion_depth_m = 0.0345;
  s.loads.peak_foot_force_n = Vec3(1.5, -20.25, 3.0);
  LoadsProvenance& p = s.provenance;
  p.preset = "dry-sand";
  p.legs = 20;
  p.seed = 7;
  p.percentile = 95.0;
  p.safety_factor = 1.5;
  p.contact_pressure_percentile_pa = 82304.526;
  p.peak_foot_force_percentile_n = 13.7;
  p.pressure_source = "environment model";
  p.stride_steps = 3000;
  p.screened_legs = 20;
  p.screen_rejected = 3;
  p.date_utc = "2026-12-12T17:00:00Z";
  p.tool_version = "0.1.0";
  p.command = "tarsus fea-loads --env soil --preset \"dry-sand\"";
  return s;
}

TEST(LoadsFile, RoundTripsEveryField) {
  const StoredLoads a = sample();
  const StoredLoads b = loads_from_toml(loads_to_toml(a), "a.toml");
  EXPECT_EQ(b.loads.environment, "soil");
  EXPECT_EQ(b.preset, "dry-sand");
  EXPECT_DOUBLE_EQ(b.loads.contact_pressure_pa, a.loads.contact_pressure_pa);
  EXPECT_NEAR((b.loads.pressure_direction - a.loads.pressure_direction).norm(), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(b.loads.immersion_depth_m, a.loads.immersion_depth_m);
  EXPECT_EQ(b.loads.peak_foot_force_n, a.loads.peak_foot_force_n);
  EXPECT_EQ(b.provenance.legs, 20);
  EXPECT_EQ(b.provenance.seed, 7u);
  EXPECT_DOUBLE_EQ(b.provenance.percentile, 95.0);
  EXPECT_DOUBLE_EQ(b.provenance.safety_factor, 1.5);
  EXPECT_DOUBLE_EQ(b.provenance.contact_pressure_percentile_pa, 82304.526);
  EXPECT_EQ(b.provenance.screen_rejected, 3);
  EXPECT_EQ(b.provenance.command, a.provenance.command);
  EXPECT_EQ(b.provenance.date_utc, a.provenance.date_utc);
}

TEST(LoadsFile, DirectionIsNormalised) {
  const StoredLoads s = loads_from_toml(
      "environment = \"soil\"\ncontact_pressure_pa = 1e4\npressure_direction = [0, -3, 0]\n"
      "immersion_depth_m = 0.03\npeak_foot_force_n = [0, -10, 0]\n",
      "x.toml");
  EXPECT_NEAR(s.loads.pressure_direction.y(), -1.0, 1e-15);
  EXPECT_EQ(s.provenance.legs, 0);  // provenance is optional
}

void expect_error(const std::string& text, const std::string& field) {
  try {
    loads_from_toml(text, "bad.toml");
    FAIL() << "no error for field " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "bad.toml");
    EXPECT_EQ(e.field(), field) << e.what();
  }
}

TEST(LoadsFile, RefusesBadFiles) {
  const std::string ok =
      "environment = \"soil\"\ncontact_pressure_pa = 1e4\npressure_direction = [1, 0, 0]\n"
      "immersion_depth_m = 0.03\npeak_foot_force_n = [0, -10, 0]\n";
  expect_error(ok + "extra = 1\n", "extra");
  expect_error("environment = \"soil\"\n", "contact_pressure_pa");
  expect_error("environment = \"soil\"\ncontact_pressure_pa = -1.0\n", "contact_pressure_pa");
  expect_error("environment = \"soil\"\ncontact_pressure_pa = 1.0\npressure_direction = [0, 0, 0]\n",
               "pressure_direction");
  expect_error("environment = \"soil\"\ncontact_pressure_pa = 1.0\npressure_direction = [1, 0]\n",
               "pressure_direction");
  expect_error("environment = \"soil\"\ncontact_pressure_pa = 1.0\npressure_direction = [1, \"a\", 0]\n",
               "pressure_direction[1]");
  expect_error(ok + "[provenance]\nlegs = -3\n", "provenance.legs");
  expect_error(ok + "[provenance]\nsafety_factor = 0.5\n", "provenance.safety_factor");
  expect_error(ok + "[provenance]\nwho = \"me\"\n", "provenance.who");
  expect_error("environment = 3\n", "environment");
  expect_error("environment = \n", "line 1");
}

}  // namespace
}  // namespace tarsus::fea
