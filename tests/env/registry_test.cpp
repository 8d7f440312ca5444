#include "tarsus/env/registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "tarsus/core/error.hpp"

namespace tarsus {
namespace {

TEST(Registry, SoilIsRegistered) {
  const auto names = environment_names();
  ASSERT_FALSE(names.empty());
  EXPECT_NE(std::find(names.begin(), names.end(), "soil"), names.end());
  auto env = make_environment("soil");
  ASSERT_NE(env, nullptr);
  EXPECT_EQ(env->name(), "soil");
}

TEST(Registry, UnknownNameListsKnownOnes) {
  try {
    make_environment("lava");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("soil"), std::string::npos);
    EXPECT_EQ(e.source(), "--env");
  }
}

TEST(Registry, OptionsReachTheModel) {
  EnvironmentOptions o;
  o.material = "clay";
  o.grid_spacing_m = 0.002;
  auto env = make_environment("soil", o);
  HeightField h;
  ASSERT_TRUE(env->height_field(h));
  EXPECT_DOUBLE_EQ(h.spacing_m, 0.002);
  EXPECT_EQ(h.nx, 181);  // 0.36 / 0.002 + 1
  o.material = "no-such-soil";
  EXPECT_THROW(make_environment("soil", o), InputError);
  o.material = "clay";
  o.grid_spacing_m = -1.0;
  EXPECT_THROW(make_environment("soil", o), InputError);
}

}  // namespace
}  // namespace tarsus
