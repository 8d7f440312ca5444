// `tarsus report` on a real (small) shape-target run.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "cli_util_analysis.hpp"

namespace {

using namespace tarsus::cli_test;

TEST(Report, WritesSelfContainedPage) {
  if (!fs::exists(fs::path(TARSUS_SOURCE_DIR) / "web" / "node_modules"))
    GTEST_SKIP() << "web/node_modules missing (npm ci --prefix web)";
  const fs::path d = scratch("report");
  const fs::path a = small_run(d, "a", 5);
  const fs::path out = d / "report";
  const Result r = run("report '" + a.string() + "' -o '" + out.string() + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["files"].get<int>(), 8);
  std::ifstream in(out / "index.html");
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string open = "<script type=\"application/json\" id=\"tarsus-data\">";
  const auto p = html.find(open), q = html.find("</script>", p);
  ASSERT_NE(p, std::string::npos);
  const auto data = nlohmann::json::parse(html.substr(p + open.size(), q - p - open.size()));
  EXPECT_EQ(data["legs"].size(), 1u);
  EXPECT_TRUE(fs::exists(out / "assets" / "three.min.js"));
  EXPECT_TRUE(fs::exists(out / "legs" / "shape-target_r0.stl"));
}

TEST(Report, NeedsOutputFolder) {
  const fs::path d = scratch("report_bad");
  EXPECT_EQ(run("report '" + d.string() + "'").exit_code, 2);
  EXPECT_EQ(run("report /nonexistent/run -o '" + (d / "x").string() + "'").exit_code, 2);
  EXPECT_FALSE(fs::exists(d / "x"));
}

}  // namespace
