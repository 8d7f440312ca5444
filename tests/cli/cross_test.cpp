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

TEST(Cross, BadDirectoryExits2) {
  const Result r = run("cross /nonexistent/run", true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("not a run directory"), std::string::npos);
  EXPECT_EQ(run("cross").exit_code, 2);
}

}  // namespace
