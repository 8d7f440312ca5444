// `tarsus probe`: runs the built binary (TARSUS_BINARY).
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "cli_util.hpp"

#include <algorithm>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

using tarsus::cli_test::Result;
using tarsus::cli_test::run;

TEST(ProbeCli, PlateSinkageJsonMatchesBekker) {
  const Result r = run("probe --env soil --soil dry-sand --test plate-sinkage --plate-size 0.1 "
                       "--load 100 --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j.at("sinkage_m").get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(j.at("pressure_pa").get<double>(), 1e4);
  EXPECT_NEAR(j.at("sinkage_m").get<double>() / j.at("bekker_sinkage_m").get<double>(), 1.0, 0.02);
  EXPECT_EQ(j.at("soil"), "dry-sand");
}

TEST(ProbeCli, HumanOutputNamesTheQuantities) {
  const Result r = run("probe --env soil --test plate-sinkage --plate-size 0.05 --load 20");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("sinkage_m"), std::string::npos);
  EXPECT_NE(r.out.find("bekker_sinkage_m"), std::string::npos);
}

TEST(ProbeCli, PlateDragReportsForces) {
  const Result r = run("probe --env soil --soil clay --test plate-drag --depth 0.02 --speed 0.1 "
                       "--json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j.at("mean_drag_n").get<double>(), j.at("rankine_passive_n").get<double>());
}

TEST(ProbeCli, BadInputExitsTwoWithOneLine) {
  for (const char* args :
       {"probe --env lava --test plate-sinkage", "probe --env soil --test squash",
        "probe --env soil --test plate-sinkage --plate-size 0.5",
        "probe --env soil --test plate-sinkage --load -3",
        "probe --env soil --test plate-sinkage --grid-spacing 0",
        "probe --env soil --soil mud --test plate-sinkage"}) {
    const Result r = run(args, true);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.out;
    EXPECT_NE(r.out.find("error"), std::string::npos) << args;
  }
}

TEST(ProbeCli, UserSoilFileIsValidated) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("tarsus_probe_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto good = dir / "mine.toml", bad = dir / "bad.toml";
  std::ofstream(good) << "base = \"dry-sand\"\nname = \"mine\"\nk_phi = 3e6\n";
  std::ofstream(bad) << "base = \"dry-sand\"\nfriction_angle_deg = 95\n";
  const Result ok = run("probe --env soil --test plate-sinkage --json --soil " + good.string());
  ASSERT_EQ(ok.exit_code, 0) << ok.out;
  EXPECT_EQ(nlohmann::json::parse(ok.out).at("soil"), "mine");
  const Result no = run("probe --env soil --test plate-sinkage --soil " + bad.string(), true);
  EXPECT_EQ(no.exit_code, 2);
  EXPECT_NE(no.out.find(bad.string()), std::string::npos) << no.out;
  EXPECT_NE(no.out.find("friction_angle_deg"), std::string::npos) << no.out;
  EXPECT_NE(no.out.find("95"), std::string::npos) << no.out;
  std::filesystem::remove_all(dir);
}

TEST(ProbeCli, FluidBadInputExitsTwoNamingTheFlag) {
  const std::pair<const char*, const char*> cases[] = {
      {"probe --env fluid --test submerged-box --box 0.04,a,0.04", "--box"},
      {"probe --env fluid --test submerged-box --box 0.04,0.04", "--box"},
      {"probe --env fluid --test submerged-box --depth -1", "--depth"},
      {"probe --env fluid --test dam-break --column-width 0", "--column-width"},
      {"probe --env fluid --test plate-drag --speed 9", "--speed"},
      {"probe --env fluid --test vortex", "--test"},
      {"probe --env fluid --test dam-break --fluid honey", "honey"}};
  for (const auto& [args, needle] : cases) {
    const Result r = run(args, true);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(needle), std::string::npos) << args << "\n" << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << args << "\n" << r.out;
  }
}

}  // namespace
