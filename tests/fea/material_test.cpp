#include "tarsus/fea/material.hpp"

#include <gtest/gtest.h>

#include "tarsus/core/error.hpp"

namespace tarsus::fea {
namespace {

TEST(Material, ConfigFileMatchesDefaults) {
  const Material m = load_material(std::string(TARSUS_SOURCE_DIR) + "/configs/material/pla.toml");
  const Material d = pla();
  EXPECT_EQ(m.name, d.name);
  EXPECT_DOUBLE_EQ(m.youngs_modulus_pa, d.youngs_modulus_pa);
  EXPECT_DOUBLE_EQ(m.poisson_ratio, d.poisson_ratio);
  EXPECT_DOUBLE_EQ(m.tensile_strength_pa, d.tensile_strength_pa);
  EXPECT_DOUBLE_EQ(m.density_kgpm3, d.density_kgpm3);
}

void expect_field(const std::string& text, const std::string& field) {
  try {
    material_from_toml(text, "m.toml");
    ADD_FAILURE() << "accepted: " << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_EQ(e.source(), "m.toml");
  }
}

TEST(Material, RejectsBadValuesNamingTheKey) {
  const std::string ok_rest = "tensile_strength_pa = 5e7\ndensity_kgpm3 = 1240\n";
  expect_field("youngs_modulus_pa = -1\npoisson_ratio = 0.3\n" + ok_rest, "youngs_modulus_pa");
  expect_field("youngs_modulus_pa = 3e9\npoisson_ratio = 0.5\n" + ok_rest, "poisson_ratio");
  expect_field("youngs_modulus_pa = 3e9\npoisson_ratio = 'x'\n" + ok_rest, "poisson_ratio");
  expect_field("youngs_modulus_pa = 3e9\n" + ok_rest, "poisson_ratio");
  expect_field("youngs_modulus_pa = 3e9\npoisson_ratio = 0.3\nfoo = 1\n" + ok_rest, "foo");
  expect_field("youngs_modulus_pa = nan\npoisson_ratio = 0.3\n" + ok_rest, "youngs_modulus_pa");
}

TEST(Material, IntegersAreNumbers) {
  const Material m = material_from_toml(
      "youngs_modulus_pa = 3000000000\npoisson_ratio = 0\ntensile_strength_pa = 1\n"
      "density_kgpm3 = 1000\n",
      "m.toml");
  EXPECT_DOUBLE_EQ(m.youngs_modulus_pa, 3e9);
}

}  // namespace
}  // namespace tarsus::fea
