#include "tarsus/env/soil/soil_params.hpp"

#include <gtest/gtest.h>

#include <string>

#include "tarsus/core/error.hpp"

namespace tarsus::soil {
namespace {

void expect_same(const SoilParams& a, const SoilParams& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_DOUBLE_EQ(a.n, b.n);
  EXPECT_DOUBLE_EQ(a.k_c, b.k_c);
  EXPECT_DOUBLE_EQ(a.k_phi, b.k_phi);
  EXPECT_DOUBLE_EQ(a.cohesion_pa, b.cohesion_pa);
  EXPECT_DOUBLE_EQ(a.friction_angle_deg, b.friction_angle_deg);
  EXPECT_DOUBLE_EQ(a.shear_modulus_m, b.shear_modulus_m);
  EXPECT_DOUBLE_EQ(a.elastic_modulus_pa_per_m, b.elastic_modulus_pa_per_m);
  EXPECT_DOUBLE_EQ(a.damping_pa_s_per_m, b.damping_pa_s_per_m);
  EXPECT_DOUBLE_EQ(a.density_kg_per_m3, b.density_kg_per_m3);
  EXPECT_EQ(a.lateral_resistance, b.lateral_resistance);
}

TEST(SoilParams, PresetsAreValidAndRoundTripThroughToml) {
  ASSERT_EQ(soil_preset_names().size(), 6u);
  for (const auto& name : soil_preset_names()) {
    const SoilParams p = soil_preset(name);
    EXPECT_NO_THROW(validate_soil(p, name));
    expect_same(soil_from_toml(soil_to_toml(p), name + ".toml"), p);
  }
}

TEST(SoilParams, ConfigFilesEqualTheBuiltInPresets) {
  for (const auto& name : soil_preset_names())
    expect_same(load_soil_file(std::string(TARSUS_SOURCE_DIR) + "/configs/soil/" + name + ".toml"),
                soil_preset(name));
}

TEST(SoilParams, WongUnitsConvertedToSi) {
  // Wong dry sand: k_c 0.99 kN/m^(n+1), k_phi 1528.43 kN/m^(n+2).
  const SoilParams p = soil_preset("dry-sand");
  EXPECT_DOUBLE_EQ(p.k_c, 990.0);
  EXPECT_DOUBLE_EQ(p.k_phi, 1528430.0);
  EXPECT_DOUBLE_EQ(p.cohesion_pa, 1040.0);
}

TEST(SoilParams, UnknownPresetListsKnownNames) {
  try {
    soil_preset("mud");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("dry-sand"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("mud"), std::string::npos);
  }
}

TEST(SoilParams, BaseFillsMissingKeys) {
  const SoilParams p = soil_from_toml("base = \"clay\"\nname = \"wet-clay\"\nn = 0.6\n", "u.toml");
  EXPECT_EQ(p.name, "wet-clay");
  EXPECT_DOUBLE_EQ(p.n, 0.6);
  EXPECT_DOUBLE_EQ(p.k_phi, soil_preset("clay").k_phi);
}

TEST(SoilParams, BadFieldsNameFileFieldAndRange) {
  struct Bad {
    const char* text;
    const char* field;
  };
  const Bad cases[] = {
      {"base = \"clay\"\nn = -1\n", "n"},
      {"base = \"clay\"\nfriction_angle_deg = 75\n", "friction_angle_deg"},
      {"base = \"clay\"\nshear_modulus_m = 0\n", "shear_modulus_m"},
      {"base = \"clay\"\nk_phi = \"big\"\n", "k_phi"},
      {"base = \"clay\"\nkphi = 1\n", "kphi"},
      {"base = \"clay\"\nlateral_resistance = 3\n", "lateral_resistance"},
      {"base = \"nope\"\n", "soil"},
      {"n = 1.1\n", "k_c"},  // no base: every key required
      {"base = \"dry-sand\"\nk_c = -1e7\n", "k_c"},
  };
  for (const Bad& b : cases) {
    try {
      soil_from_toml(b.text, "user.toml");
      ADD_FAILURE() << b.text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), "user.toml") << b.text;
      EXPECT_EQ(e.field(), b.field) << b.text << " -> " << e.what();
    }
  }
  EXPECT_THROW(soil_from_toml("n = = 1", "user.toml"), InputError);
}

TEST(SoilParams, ResolveTakesNamesOrFiles) {
  EXPECT_EQ(resolve_soil("clay").name, "clay");
  EXPECT_EQ(resolve_soil(std::string(TARSUS_SOURCE_DIR) + "/configs/soil/lete-sand.toml").name,
            "lete-sand");
  EXPECT_THROW(resolve_soil("/nonexistent/x.toml"), InputError);
}

}  // namespace
}  // namespace tarsus::soil
