// The report writer: files exist, the embedded JSON parses, nothing written on bad input.
// Optionally renders the page in headless Chromium (skipped when it is not installed).
#include "tarsus/analysis/report.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

#include "test_runs.hpp"
#include "tarsus/core/error.hpp"
#include "tarsus/core/file_io.hpp"

namespace {

namespace fs = std::filesystem;
using namespace tarsus::analysis;

Comparison toy_comparison(const ExperimentData& data) {
  ObjectiveLookup lookup = [](const std::string& env, const std::string&, const std::string&) {
    return tarsus::run::ObjectiveFactory([env] { return std::make_unique<toy::ToyObjective>(env, nullptr); });
  };
  return compare(data, lookup, 1);
}

nlohmann::json embedded_json(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"tarsus-data\">";
  const auto a = html.find(open);
  const auto b = html.find("</script>", a);
  if (a == std::string::npos || b == std::string::npos) return nullptr;
  return nlohmann::json::parse(html.substr(a + open.size(), b - a - open.size()));
}

TEST(Report, WritesPageAssetsAndLegs) {
  const fs::path dir = fs::temp_directory_path() / "tarsus_analysis_report_run";
  const fs::path out = fs::temp_directory_path() / "tarsus_analysis_report_out";
  fs::remove_all(out);
  toy::write_toy_run(dir, {"a", "b"}, 2);
  const ExperimentData data = load_experiment({dir.string()});
  const Comparison c = toy_comparison(data);
  const fs::path web = fs::path(TARSUS_SOURCE_DIR) / "web";
  if (!fs::exists(web / "node_modules")) GTEST_SKIP() << "web/node_modules missing (npm ci --prefix web)";
  const int files = write_report(c, data, out, web);
  EXPECT_EQ(files, 1 + 8 + 4);
  for (const char* f : {"index.html", "assets/three.min.js", "assets/OrbitControls.js", "assets/uPlot.iife.min.js",
                        "assets/report.js", "assets/report.css", "legs/a_r0.stl", "legs/b_r1.stl"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const std::string html = tarsus::read_text_file((out / "index.html").string());
  EXPECT_EQ(html.find("{{"), std::string::npos);  // every placeholder filled
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  const auto j = embedded_json(html);
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["legs"].size(), 4u);
  EXPECT_EQ(j["fitness"].size(), 2u);
  EXPECT_EQ(j["legs"][0]["triangles"].size() % 3, 0u);
  EXPECT_EQ(j["cross"]["cells"].size(), 4u);

  // Optional: render it (a real browser, the viewer included).
  if (std::system("command -v chromium >/dev/null 2>&1") != 0) GTEST_SKIP() << "chromium not installed";
  const fs::path png = out.parent_path() / "tarsus_analysis_report.png";
  fs::remove(png);
  const std::string cmd = "timeout 90 chromium --headless --no-sandbox --disable-gpu --enable-unsafe-swiftshader "
                          "--disable-background-networking --disable-component-update --disable-sync --no-first-run "
                          "--user-data-dir=$(mktemp -d) --screenshot='" + png.string() +
                          "' --window-size=1400,1000 'file://" + (out / "index.html").string() + "' >/dev/null 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_TRUE(fs::exists(png));
  EXPECT_GT(fs::file_size(png), 10000u);
}

TEST(Report, MissingAssetsRefusedBeforeWriting) {
  const fs::path dir = fs::temp_directory_path() / "tarsus_analysis_report_run2";
  const fs::path out = fs::temp_directory_path() / "tarsus_analysis_report_none";
  fs::remove_all(out);
  toy::write_toy_run(dir, {"a"}, 2);
  const ExperimentData data = load_experiment({dir.string()});
  const Comparison c = toy_comparison(data);
  EXPECT_THROW(write_report(c, data, out, "/nonexistent/web"), tarsus::InputError);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
