// scripts/study-workstation.sh, the study's one command: experiment → cross → compare →
// report → best legs, run on a small experiment (STUDY_CONFIG) as a user runs it. It
// writes every result, and run again it continues: the runs are skipped and the cross
// table comes from the store.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../cli/cli_util_analysis.hpp"

namespace {

using namespace tarsus::cli_test;

const std::string kScript = std::string(TARSUS_SOURCE_DIR) + "/scripts/study-workstation.sh";

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Result run_study(const fs::path& d) {
  return run_shell("TARSUS='" + std::string(TARSUS_BINARY) + "' STUDY_CONFIG='" + (d / "exp.toml").string() +
                   "' STUDY_RUN='" + (d / "run").string() + "' STUDY_CHECKPOINT='" + (d / "ck").string() +
                   "' '" + kScript + "' '" + (d / "report").string() + "' 2>&1");
}

TEST(StudyScript, WritesEveryResultAndContinuesWhenRunAgain) {
  if (run_shell("command -v sqlite3 >/dev/null").exit_code != 0)
    GTEST_SKIP() << "sqlite3 missing (scripts/install-deps.sh installs it)";
  const fs::path d = scratch("study_script");
  std::ofstream(d / "exp.toml") << "[ga]\ngenerations = 1\npopulation = 4\nchildren = 4\n[output]\n"
                                   "dir = \"" + (d / "run").string() +
                                       "\"\nlegs = \"best\"\n[experiment]\nrepeats = 2\n"
                                       "environments = [\"shape-target\", \"soil\"]\n";
  const Result first = run_study(d);
  ASSERT_EQ(first.exit_code, 0) << first.out;
  EXPECT_NE(first.out.find("4 evaluated now, 0 from the cache"), std::string::npos) << first.out;
  for (const char* f : {"index.html", "compare.txt", "compare.json", "best/soil_r0_g1_rank0.stl",
                        "best/soil_r1_g1_rank0.svg", "best/shape-target_r1_g1_rank0.json",
                        "best/soil_r0_g1_rank0.voxels.json"})
    EXPECT_TRUE(fs::exists(d / "report" / f)) << f;
  EXPECT_FALSE(fs::exists(d / "report" / "compare.txt.tmp"));
  // Soil's stock legs are compared (baselines/results/soil.json); shape-target has none.
  const auto c = nlohmann::json::parse(std::ifstream(d / "report" / "compare.json"));
  ASSERT_EQ(c["baselines"].size(), 1u) << c["baselines"].dump();
  EXPECT_EQ(c["baselines"][0]["environment"], "soil");
  // --lanes 4 adds a lanes table only for an environment with lanes (gravel): none here.
  EXPECT_TRUE(c["cross_lanes"].is_null()) << c["cross_lanes"].dump();
  const std::string table = read_file(d / "report" / "compare.txt");
  EXPECT_NE(table.find("Cross-evaluation"), std::string::npos);
  EXPECT_NE(table.find("Reeb-graph similarity"), std::string::npos);

  const Result again = run_study(d);
  ASSERT_EQ(again.exit_code, 0) << again.out;
  EXPECT_NE(again.out.find("soil r1 already done"), std::string::npos) << again.out;
  EXPECT_NE(again.out.find("0 evaluated now, 4 from the cache"), std::string::npos) << again.out;
  EXPECT_EQ(read_file(d / "report" / "compare.txt"), table);
}

}  // namespace
