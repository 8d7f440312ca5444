// tarsus status: an evolve run's and an experiment's progress, as text and JSON; a folder
// without a store is one clear error, exit 2.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_util_analysis.hpp"

namespace {

using namespace tarsus::cli_test;

TEST(StatusCli, AnEvolveRunAndAnExperiment) {
  const fs::path d = scratch("status");
  const fs::path one = small_run(d, "one", 3);
  const Result t = run("status '" + one.string() + "'");
  ASSERT_EQ(t.exit_code, 0) << t.out;
  EXPECT_NE(t.out.find("evolve run, 1 run"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("shape-target r0  done     3/3"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("(100 %); complete"), std::string::npos) << t.out;

  const fs::path f = d / "exp.toml";
  std::ofstream(f) << "[ga]\ngenerations = 2\npopulation = 4\nchildren = 4\n[output]\ndir = \"" +
                          (d / "exp").string() +
                          "\"\nlegs = \"none\"\n[experiment]\nrepeats = 3\nenvironments = [\"shape-target\"]\n";
  ASSERT_EQ(run("experiment '" + f.string() + "' --threads 2").exit_code, 0);
  const Result j = run("status '" + (d / "exp").string() + "' --json");
  ASSERT_EQ(j.exit_code, 0) << j.out;
  const auto p = nlohmann::json::parse(j.out);
  EXPECT_EQ(p["kind"], "experiment");
  ASSERT_EQ(p["runs"].size(), 3u);
  EXPECT_EQ(p["runs"][2]["state"], "done");
  EXPECT_EQ(p["runs"][2]["evaluations"], 12);
  EXPECT_EQ(p["planned"], 36);
  EXPECT_EQ(p["remaining_s"], 0.0);
  ASSERT_TRUE(p["environments"][0]["wall_per_evaluation_s"].is_number());
  EXPECT_EQ(p["environments"][0]["wall_per_evaluation_from"], "generations");
  EXPECT_TRUE(p["seconds_since_last_write"].is_number());
}

TEST(StatusCli, AFolderWithoutAStoreExits2) {
  const fs::path d = scratch("status_none");
  const Result r = run("status '" + d.string() + "'", true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("no experiment.sqlite"), std::string::npos) << r.out;
}

}  // namespace
