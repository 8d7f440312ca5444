// `tarsus cross` on real (small) shape-target runs.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_util_analysis.hpp"

namespace {

using namespace tarsus::cli_test;

TEST(Cross, JsonTableOfTwoRuns) {
  const fs::path d = scratch("cross");
  const fs::path a = small_run(d, "a", 1), b = small_run(d, "b", 2);
  ASSERT_TRUE(fs::exists(a / "experiment.sqlite"));
  const Result r = run("cross '" + a.string() + "' '" + b.string() + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["environments"], nlohmann::json::array({"shape-target"}));
  ASSERT_EQ(j["cells"].size(), 1u);
  EXPECT_EQ(j["cells"][0]["n"], 2);  // two directories = two repeats
  EXPECT_TRUE(j["cells"][0]["diagonal"].get<bool>());
  const Result text = run("cross '" + a.string() + "' '" + b.string() + "'");
  EXPECT_EQ(text.exit_code, 0);
  EXPECT_NE(text.out.find("shape-target"), std::string::npos);
}

// --finished with every run finished leaves nothing out: the same cells as without it.
// (Unfinished runs left out: tests/analysis/cross_evaluation_test.cpp.)
TEST(Cross, FinishedWithEveryRunFinishedIsTheFullTable) {
  const fs::path d = scratch("cross_finished");
  const fs::path a = small_run(d, "a", 1), b = small_run(d, "b", 2);
  const std::string dirs = "'" + a.string() + "' '" + b.string() + "'";
  const Result part = run("cross " + dirs + " --finished --json");
  ASSERT_EQ(part.exit_code, 0) << part.out;
  const Result full = run("cross " + dirs + " --json");
  ASSERT_EQ(full.exit_code, 0) << full.out;
  const auto jp = nlohmann::json::parse(part.out), jf = nlohmann::json::parse(full.out);
  EXPECT_EQ(jp["left_out"], nlohmann::json::array());
  EXPECT_EQ(jp["cells"], jf["cells"]);
}

TEST(Cross, BadDirectoryExits2) {
  const Result r = run("cross /nonexistent/run", true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("not a run directory"), std::string::npos);
  EXPECT_EQ(run("cross").exit_code, 2);
}

}  // namespace
