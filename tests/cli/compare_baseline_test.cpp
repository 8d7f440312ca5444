// `tarsus compare --baseline`: the evolved best against the best stock leg.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_util_analysis.hpp"

namespace {

using namespace tarsus::cli_test;

TEST(CompareBaseline, RatioAndOneSidedTestPerEnvironment) {
  const fs::path d = scratch("compare_baseline");
  const fs::path a = small_run(d, "a", 3), b = small_run(d, "b", 4);
  const fs::path base = d / "base.json", other = d / "other.json";
  std::ofstream(base) << R"({"environment": "shape-target", "legs": [
      {"leg": "x", "status": "ok", "fitness": 1e6}, {"leg": "y", "status": "ok", "fitness": 2e6}]})";
  std::ofstream(other) << R"({"environment": "gravel", "legs": []})";
  const Result r = run("compare '" + a.string() + "' '" + b.string() + "' --json --baseline '" + base.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["baselines"].size(), 1u);
  const auto& c = j["baselines"][0];
  EXPECT_EQ(c["best_stock_leg"], "x");
  EXPECT_EQ(c["repeat_best"].size(), 2u);
  EXPECT_NEAR(c["ratio"].get<double>(), c["evolved_best"].get<double>() / 1e6, 1e-12);
  EXPECT_TRUE(c["mann_whitney"].contains("p_less"));
  const Result text = run("compare '" + a.string() + "' --baseline '" + base.string() + "'");
  EXPECT_NE(text.out.find("Evolved best against the best stock leg"), std::string::npos) << text.out;
  const Result bad = run("compare '" + a.string() + "' --baseline '" + other.string() + "'", true);
  EXPECT_EQ(bad.exit_code, 2) << bad.out;
  EXPECT_NE(bad.out.find("'gravel' has no repeat in the runs given"), std::string::npos) << bad.out;
}

}  // namespace
