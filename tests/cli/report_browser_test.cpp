// `tarsus report` in a real browser: headless Chromium (Debian `chromium`) driven by
// playwright-core (web/node_modules) loads the report of a small real run from disk
// (file://) and checks it renders (tests/report/browser_check.mjs): no console or page
// errors, every uPlot plot inked, the WebGL viewer's pixels read back non-blank and shaded,
// no broken or external links, every SVG figure valid, every run page clean.
// Skipped only when node or chromium is missing (scripts/install-deps.sh --test installs both).
#include <gtest/gtest.h>

#include <cstdlib>
#include <nlohmann/json.hpp>

#include "cli_util_analysis.hpp"

namespace {

using namespace tarsus::cli_test;

bool have(const char* cmd) {
  return std::system((std::string("command -v ") + cmd + " >/dev/null 2>&1").c_str()) == 0;
}

TEST(ReportBrowser, RendersFromDiskWithoutErrors) {
  const char* chromium_env = std::getenv("CHROMIUM");
  const bool chromium =
      (chromium_env != nullptr && fs::exists(chromium_env)) || fs::exists("/usr/bin/chromium");
  if (!have("node") || !chromium)
    GTEST_SKIP() << "node or chromium missing (scripts/install-deps.sh --test)";
  const fs::path web = fs::path(TARSUS_SOURCE_DIR) / "web";
  ASSERT_TRUE(fs::exists(web / "node_modules" / "playwright-core"))
      << "web/node_modules/playwright-core missing: run `npm ci --prefix web` "
         "(scripts/install-deps.sh)";

  const fs::path d = scratch("report_browser");
  const fs::path a = small_run(d, "a", 5), b = small_run(d, "b", 6);
  const fs::path out = d / "report";
  const Result rep =
      run("report '" + a.string() + "' '" + b.string() + "' -o '" + out.string() + "'");
  ASSERT_EQ(rep.exit_code, 0) << rep.out;

  const Result r =
      run_shell("timeout 300 node '" +
                (fs::path(TARSUS_SOURCE_DIR) / "tests" / "report" / "browser_check.mjs").string() +
                "' '" + out.string() + "' --screenshot '" + (d / "report.png").string() + "' 2>&1");
  const auto open = r.out.find('{');
  ASSERT_NE(open, std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(r.out.substr(open), nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << r.out;
  EXPECT_EQ(r.exit_code, 0) << j["failures"].dump(1);
  EXPECT_TRUE(j["ok"].get<bool>());
  // index.html + one page per run, each with a plot and a lit WebGL viewer.
  ASSERT_EQ(j["pages"].size(), 3u);
  for (const auto& p : j["pages"]) {
    EXPECT_TRUE(p["errors"].empty()) << p.dump();
    ASSERT_EQ(p["plots"].size(), 1u) << p["page"];
    EXPECT_GT(p["plots"][0].get<double>(), 0.002) << p["page"];
    ASSERT_TRUE(p["viewer"].is_object()) << p["page"];
    EXPECT_GT(p["viewer"]["foreground_fraction"].get<double>(), 0.002) << p["page"];
    EXPECT_GE(p["viewer"]["distinct_colours"].get<int>(), 8) << p["page"];
  }
  EXPECT_EQ(j["pages"][0]["viewer"]["meshes"].get<int>(), 2);
  // fitness_<env>, fitness_best, cross_evaluation, voxel_counts, two heatmaps, one per run.
  EXPECT_EQ(j["figures"].size(), 8u);
  EXPECT_GT(fs::file_size(d / "report.png"), 20000u);
}

}  // namespace
