// `tarsus fea-loads` (and its loads used by `tarsus fea --env`, `tarsus evaluate`): runs the
// built binary (TARSUS_BINARY). Soil strides cost ~0.2 s, so the runs here use 2 legs.
#include <unistd.h>

#include <gtest/gtest.h>

#include "cli_util.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

using tarsus::cli_test::Result;
using tarsus::cli_test::run;

fs::path scratch() {
  const fs::path d = fs::temp_directory_path() / ("tarsus_fea_loads_cli_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kGenomes = std::string(TARSUS_TEST_DATA_DIR) + "/genomes/";

TEST(CliFeaLoads, BadFlagsExit2WithOneLineAndWriteNothing) {
  const fs::path d = scratch();
  const std::string out = " -o '" + (d / "x.toml").string() + "'";
  const std::pair<std::string, std::string> cases[] = {
      {"fea-loads" + out, "--env"},
      {"fea-loads --env mud" + out, "unknown environment 'mud'"},
      {"fea-loads --env soil --legs 0" + out, "--legs"},
      {"fea-loads --env soil --legs two" + out, "--legs"},
      {"fea-loads --env soil --percentile 101" + out, "--percentile"},
      {"fea-loads --env soil --safety-factor 0.5" + out, "--safety-factor"},
      {"fea-loads --env soil --seed -1" + out, "--seed"},
      {"fea-loads --env soil --preset no-such-soil" + out, "no-such-soil"},
      {"fea-loads --env soil -o /nonexistent/folder/x.toml", "does not exist"},
      {"fea-loads --env soil --robot /nonexistent/robot.toml" + out, "robot.toml"},
  };
  for (const auto& [args, text] : cases) {
    const Result r = run(args, true);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(text), std::string::npos) << args << "\n" << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << args << "\n" << r.out;
  }
  EXPECT_FALSE(fs::exists(d / "x.toml"));
  fs::remove_all(d);
}

TEST(CliFeaLoads, WritesAFileThatFeaAndEvaluateUse) {
  const fs::path d = scratch();
  const fs::path f = d / "soil.fea-loads.toml";
  const Result r = run("fea-loads --env soil --legs 2 --seed 4 -o '" + f.string() + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("environment"), "soil");
  EXPECT_EQ(j.at("preset"), "dry-sand");
  EXPECT_EQ(j.at("legs"), 2);
  EXPECT_EQ(j.at("samples").size(), 2u);
  EXPECT_GT(j.at("contact_pressure_pa").get<double>(), 0.0);
  EXPECT_NEAR(j.at("contact_pressure_pa").get<double>(),
              1.5 * j.at("contact_pressure_percentile_pa").get<double>(), 1e-6);
  const std::string text = slurp(f);
  EXPECT_NE(text.find("environment = \"soil\""), std::string::npos) << text;
  EXPECT_NE(text.find("legs = 2"), std::string::npos);
  EXPECT_NE(text.find("seed = 4"), std::string::npos);
  EXPECT_NE(text.find("tarsus fea-loads --env soil --preset dry-sand --legs 2 --seed 4"), std::string::npos);

  const Result fea = run("fea '" + kGenomes + "good_column.json' --env soil --fea-loads '" + f.string() + "' --json");
  ASSERT_EQ(fea.exit_code, 0) << fea.out;
  EXPECT_GT(nlohmann::json::parse(fea.out).at("max_von_mises_pa").get<double>(), 0.0);
  // A soil loads file is not a gravel one.
  EXPECT_EQ(run("fea '" + kGenomes + "good_column.json' --env gravel --fea-loads '" + f.string() + "'").exit_code, 2);
  fs::remove_all(d);
}

TEST(CliFeaLoads, MissingStoredLoadsNameTheFileAndTheCommand) {
  const fs::path d = scratch();
  ::setenv("TARSUS_CONFIG_DIR", d.c_str(), 1);
  const Result fea = run("fea '" + kGenomes + "good_column.json' --env soil", true);
  const Result ev = run("evaluate '" + kGenomes + "good_column.json' --env soil", true);
  ::unsetenv("TARSUS_CONFIG_DIR");
  for (const Result& r : {fea, ev}) {
    EXPECT_EQ(r.exit_code, 2) << r.out;
    EXPECT_NE(r.out.find((d / "soil" / "dry-sand.fea-loads.toml").string()), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("tarsus fea-loads --env soil --preset dry-sand"), std::string::npos) << r.out;
  }
  fs::remove_all(d);
}

TEST(CliFeaLoads, StoredSoilLoadsRejectAThinNeckInEvaluate) {
  const std::string g = "'" + kGenomes + "good_thin_neck_paddle.json'";
  const Result j = run("evaluate " + g + " --env soil --json");
  ASSERT_EQ(j.exit_code, 0) << j.out;
  const auto e = nlohmann::json::parse(j.out);
  EXPECT_EQ(e.at("status"), "rejected");
  EXPECT_EQ(e.at("reject_kind"), "structure");
  EXPECT_TRUE(e.at("fea_screened").get<bool>());
  const std::string reason = e.at("reject_reason");
  EXPECT_NE(reason.find("FEA screen (soil loads)"), std::string::npos) << reason;
  EXPECT_NE(reason.find("elements above the tensile strength"), std::string::npos) << reason;
  EXPECT_NE(reason.find("in layers j = 0.."), std::string::npos) << reason;  // the neck, at the top
  EXPECT_EQ(e.at("steps"), 0);  // no stride for a broken leg
  const Result human = run("evaluate " + g + " --env soil");
  EXPECT_NE(human.out.find("rejected: structure"), std::string::npos) << human.out;
  // Without the screen it walks; a sturdy leg passes the screen.
  const auto off = nlohmann::json::parse(run("evaluate " + g + " --env soil --no-fea --json").out);
  EXPECT_EQ(off.at("status"), "ok");
  EXPECT_FALSE(off.at("fea_screened").get<bool>());
  const auto column = nlohmann::json::parse(run("evaluate '" + kGenomes + "good_column.json' --env soil --json").out);
  EXPECT_EQ(column.at("status"), "ok");
  EXPECT_TRUE(column.at("fea_screened").get<bool>());
}

}  // namespace
