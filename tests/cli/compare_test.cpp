// `tarsus compare` on real (small) shape-target runs.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_util_analysis.hpp"

namespace {

using namespace tarsus::cli_test;

TEST(Compare, JsonSummary) {
  const fs::path d = scratch("compare");
  const fs::path a = small_run(d, "a", 3), b = small_run(d, "b", 4);
  const Result r = run("compare '" + a.string() + "' '" + b.string() + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["fitness"].size(), 1u);
  const auto& f = j["fitness"][0];
  EXPECT_EQ(f["generation"].size(), 4u);  // generations 0..3
  EXPECT_GE(f["convergence_generation"].get<int>(), 0);
  EXPECT_LE(f["convergence_generation"].get<int>(), 3);
  EXPECT_EQ(j["morphology"]["legs"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["morphology"]["reeb"]["matrix"][0][0].get<double>(), 1.0);
  EXPECT_TRUE(j.contains("cross"));
  const Result text = run("compare '" + a.string() + "' '" + b.string() + "'");
  EXPECT_EQ(text.exit_code, 0);
  EXPECT_NE(text.out.find("Reeb"), std::string::npos);
  EXPECT_NE(text.out.find("converged"), std::string::npos);
}

// --finished reaches both commands' cross tables (with every run finished: nothing left
// out; unfinished runs left out: tests/analysis/compare_test.cpp, report_test.cpp).
TEST(Compare, FinishedWithEveryRunFinishedLeavesNothingOut) {
  const fs::path d = scratch("compare_finished");
  const fs::path a = small_run(d, "a", 1), b = small_run(d, "b", 2);
  const std::string dirs = "'" + a.string() + "' '" + b.string() + "'";
  const Result r = run("compare " + dirs + " --finished --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(nlohmann::json::parse(r.out)["cross"]["left_out"], nlohmann::json::array());
  const Result rep = run("report " + dirs + " --finished -o '" + (d / "report").string() + "'");
  EXPECT_EQ(rep.exit_code, 0) << rep.out;
}

TEST(Compare, BadDirectoryExits2) { EXPECT_EQ(run("compare /nonexistent/run").exit_code, 2); }

}  // namespace
