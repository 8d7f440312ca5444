#include "tarsus/env/fluid/fluid_params.hpp"

#include <gtest/gtest.h>

#include "tarsus/core/error.hpp"

namespace tarsus::fluid {
namespace {

TEST(FluidParams, PresetsAreValidAndRoundTrip) {
  for (const auto& n : fluid_preset_names()) {
    const FluidParams p = fluid_preset(n);
    EXPECT_NO_THROW(validate_fluid(p, "x"));
    EXPECT_LE(p.spacing_m, 0.005);
    const FluidParams q = fluid_from_toml(fluid_to_toml(p), "rt.toml");
    EXPECT_EQ(q.spacing_m, p.spacing_m);
    EXPECT_EQ(q.density_kg_per_m3, p.density_kg_per_m3);
  }
  EXPECT_THROW(fluid_preset("honey"), InputError);
}

TEST(FluidParams, UserFileIsFullyValidated) {
  EXPECT_NO_THROW(fluid_from_toml("base = \"water\"\nspacing_m = 0.004\n", "u.toml"));
  try {
    fluid_from_toml("base = \"water\"\nspacing_m = 0.5\n", "u.toml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "spacing_m");
  }
  EXPECT_THROW(fluid_from_toml("base = \"water\"\nspeling = 1\n", "u.toml"), InputError);
  EXPECT_THROW(fluid_from_toml("spacing_m = 0.004\n", "u.toml"), InputError);  // no base
  EXPECT_THROW(fluid_from_toml("base = \"water\"\ncfl = \"big\"\n", "u.toml"), InputError);
  EXPECT_THROW(fluid_from_toml("base = \"water\"\nmax_iterations = 2.5\n", "u.toml"),
               InputError);
  EXPECT_THROW(fluid_from_toml("base = [\n", "u.toml"), InputError);
}

TEST(FluidParams, ShippedConfigsLoad) {
  for (const char* f : {"water.toml", "water-fine.toml"})
    EXPECT_NO_THROW(load_fluid_file(std::string(TARSUS_SOURCE_DIR) + "/configs/fluid/" + f)) << f;
}

}  // namespace
}  // namespace tarsus::fluid
