#include "tarsus/run/run_config.hpp"

#include <gtest/gtest.h>

#include "tarsus/core/error.hpp"
#include "tarsus/core/file_io.hpp"

namespace tarsus::run {
namespace {

std::string field_of(const std::string& toml) {
  try {
    config_from_toml(toml, "f.toml");
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "f.toml");
    return e.field() + " | " + e.problem();
  }
  return "no error";
}

TEST(RunConfig, EmptyGivesStudyDefaults) {
  const RunConfig c = config_from_toml("", "f.toml");
  EXPECT_EQ(c.ga.population, 20);
  EXPECT_EQ(c.ga.children, 20);
  EXPECT_EQ(c.ga.tournament_size, 4);
  EXPECT_DOUBLE_EQ(c.ga.mutation_sigma_fraction, 0.1);
  EXPECT_DOUBLE_EQ(c.ga.p_spline, 0.1);
  EXPECT_EQ(c.ga.generations, 100);
  EXPECT_EQ(c.env, "soil");
}

TEST(RunConfig, DefaultFileMatchesDefaults) {
  RunConfig c = load_config(std::string(TARSUS_SOURCE_DIR) + "/configs/default.toml");
  c.passthrough_toml.clear();  // [robot], [gait], [env] belong to other modules
  EXPECT_EQ(config_to_toml(c), config_to_toml(RunConfig{}));
}

TEST(RunConfig, RoundTrip) {
  RunConfig c = config_from_toml(
      "[run]\nseed = 77\nenv = \"gravel\"\n[ga]\np_spline = 0.3\n[robot]\nfemur_m = 0.11\n", "f");
  EXPECT_EQ(c.seed, 77u);
  EXPECT_NE(c.passthrough_toml.find("femur_m"), std::string::npos);
  const std::string text = config_to_toml(c);
  const RunConfig back = config_from_toml(text, "saved");
  EXPECT_EQ(config_to_toml(back), text);
}

TEST(RunConfig, GenerationsPerEnvironment) {
  const RunConfig c = config_from_toml(
      "[ga]\ngenerations = 15\n[experiment]\nenvironments = [\"soil\", \"gravel\"]\n"
      "generations = { soil = 100 }\n",
      "f.toml");
  EXPECT_EQ(c.generations_for("soil"), 100);
  EXPECT_EQ(c.generations_for("gravel"), 15);
  const std::string text = config_to_toml(c);
  EXPECT_NE(text.find("generations = { soil = 100 }"), std::string::npos) << text;
  EXPECT_EQ(config_to_toml(config_from_toml(text, "saved")), text);
  // Without the key nothing is written, so run directories made before it still resume.
  EXPECT_EQ(config_to_toml(RunConfig{}).find("{"), std::string::npos);
  EXPECT_NE(field_of("[experiment]\nenvironments = [\"soil\"]\ngenerations = { fluid = 5 }\n")
                .find("experiment.generations.fluid | \"fluid\" is not one of experiment.environments (soil)"),
            std::string::npos);
  EXPECT_NE(field_of("[experiment]\ngenerations = { soil = -2 }\n")
                .find("experiment.generations.soil | value -2 out of range [0, 1000000]"),
            std::string::npos);
  EXPECT_NE(field_of("[experiment]\ngenerations = { soil = \"many\" }\n")
                .find("experiment.generations.soil | expected an integer, got a string"),
            std::string::npos);
  EXPECT_NE(field_of("[experiment]\ngenerations = 100\n").find("experiment.generations | expected a table"),
            std::string::npos);
}

TEST(RunConfig, ErrorsNameFieldValueAndRange) {
  EXPECT_EQ(field_of("[ga]\npopulaton = 3\n").substr(0, 14), "ga.populaton |");
  EXPECT_NE(field_of("[ga]\npopulation = \"20\"\n").find("expected an integer, got a string"),
            std::string::npos);
  EXPECT_NE(field_of("[ga]\npopulation = 1\n").find("ga.population | value 1 out of range [2, 100000]"),
            std::string::npos);
  EXPECT_NE(field_of("[ga]\np_thickness = 1.5\n").find("ga.p_thickness | value 1.5 out of range [0, 1]"),
            std::string::npos);
  EXPECT_EQ(field_of("[bogus]\nx = 1\n").substr(0, 8), "bogus | ");
  EXPECT_NE(field_of("[run]\nseed = -1\n").find("run.seed"), std::string::npos);
  EXPECT_NE(field_of("[output]\nlegs_format = \"ply\"\n").find("output.legs_format"), std::string::npos);
  EXPECT_NE(field_of("[genome]\nmax_splines = 3\n").find("genome.max_splines"), std::string::npos);
  EXPECT_NE(field_of("[ga\n").find("line 1"), std::string::npos);
  EXPECT_NE(field_of("ga = 3\n").find("expected a table"), std::string::npos);
}

}  // namespace
}  // namespace tarsus::run
