// `tarsus evaluate`: runs the built binary (TARSUS_BINARY) on a fixture genome in soil.
#include <sys/wait.h>

#include <gtest/gtest.h>

#include "cli_util.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

namespace {

namespace fs = std::filesystem;

using tarsus::cli_test::Result;
using tarsus::cli_test::run;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("tarsus_evaluate_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

const std::string kGenome = std::string(TARSUS_TEST_DATA_DIR) + "/genomes/good_column.json";

TEST(EvaluateCli, SoilJsonReportsTheFitnessAndItsParts) {
  const fs::path d = scratch("json");
  const fs::path trace = d / "trace.csv";
  const Result r = run("evaluate '" + kGenome + "' --env soil --json --trace '" + trace.string() +
                       "' --frames '" + (d / "frames").string() + "' --frame-every 1000");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.at("status"), "ok") << r.out;
  const double tau = j.at("torque_mean_nm"), env = j.at("env_torque_mean_nm");
  const double delta = j.at("occupancy_percent");
  EXPECT_GT(tau, 0.0);
  EXPECT_GT(env, 0.0);  // the foot dips 30 mm into the soil
  EXPECT_NEAR(j.at("fitness").get<double>(), tau + tau * delta / 5.0, 1e-9 * tau);
  for (const char* joint : {"coxa", "femur", "tibia"}) {
    EXPECT_TRUE(j.at("joints").at(joint).contains("peak_abs_nm"));
    EXPECT_LE(j.at("joints").at(joint).at("peak_abs_nm").get<double>(), 6.0);
  }
  EXPECT_EQ(j.at("steps"), 3000);
  // One header and one row per step.
  std::ifstream in(trace);
  const std::string csv((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3001);
  EXPECT_EQ(csv.rfind("t_s,coxa_cmd_rad", 0), 0u);
  // Frames at steps 0, 1000, 2000 and the end; terrain frames from the soil's height field.
  EXPECT_TRUE(fs::exists(d / "frames" / "leg_00000.vtp"));
  EXPECT_TRUE(fs::exists(d / "frames" / "leg_03000.vtp"));
  EXPECT_TRUE(fs::exists(d / "frames" / "terrain_02000.vtp"));
}

TEST(EvaluateCli, HumanOutputByDefault) {
  const Result r = run("evaluate '" + kGenome + "' --env soil");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("fitness"), std::string::npos);
  EXPECT_NE(r.out.find("environment alone"), std::string::npos);
  EXPECT_NE(r.out.find("femur"), std::string::npos);
}

TEST(EvaluateCli, BadInputExitsTwoNamingFileAndFieldAndWritesNothing) {
  const fs::path d = scratch("bad");
  const fs::path robot = d / "robot.toml";
  std::ofstream(robot) << "[joints.femur]\ntorque_limit_nm = 0.0\n";
  const fs::path trace = d / "trace.csv";
  Result r = run("evaluate '" + kGenome + "' --env soil --robot '" + robot.string() + "' --trace '" +
                     trace.string() + "'",
                 true);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("joints.femur.torque_limit_nm"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(robot.string()), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(trace));
  r = run("evaluate '" + kGenome + "' --env soil --trace '" + (d / "missing" / "t.csv").string() + "'", true);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  r = run("evaluate '" + kGenome + "' --env nowhere", true);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  r = run("evaluate '" + kGenome + "' --env soil --soil no-such-preset", true);
  EXPECT_EQ(r.exit_code, 2) << r.out;
}

}  // namespace
