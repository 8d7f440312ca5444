// The report writer: files exist, the embedded JSON parses, nothing written on bad input.
#include "tarsus/analysis/report.hpp"

#include <gtest/gtest.h>

#include "test_runs.hpp"
#include "tarsus/analysis/html_util.hpp"
#include "tarsus/core/error.hpp"
#include "tarsus/run/sqlite.hpp"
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

TEST(Report, SaysWhichRepeatsAreUnfinished) {
  const fs::path dir = fs::temp_directory_path() / "tarsus_analysis_report_unfinished";
  toy::write_toy_run(dir, {"a"}, 2, 2);
  {
    // Repeat 1 as a run still going: started for 5 generations, 2 stored, not done.
    tarsus::run::ExperimentStore store((dir / "experiment.sqlite").string(), false);
    store.db().exec("UPDATE runs SET generations_target = 5, status = 'running' WHERE repeat = 1");
  }
  const ExperimentData data = load_experiment({dir.string()});
  const std::string html = report_html(toy_comparison(data), data, "{{FITNESS_TABLE}}");
  EXPECT_NE(html.find("a: 1 unfinished, their last stored generation taken as final: a r1 at 2/5"),
            std::string::npos)
      << html;
  toy::write_toy_run(dir, {"a"}, 2, 2);  // finished: no such note
  const ExperimentData done = load_experiment({dir.string()});
  EXPECT_EQ(report_html(toy_comparison(done), done, "{{FITNESS_TABLE}}").find("unfinished"), std::string::npos);
  // Generation 0 beside the final generation (claim 1).
  const Comparison c = toy_comparison(done);
  EXPECT_NE(report_html(c, done, "{{FITNESS_TABLE}}").find("<li>" + html_escape(start_to_final_line(c.curves[0])) + "</li>"),
            std::string::npos);
}

// compare --lanes: the report shows the lanes table under its own heading; without it the
// placeholder is left empty.
TEST(Report, ShowsTheLanesTableWhenThereIsOne) {
  const fs::path dir = fs::temp_directory_path() / "tarsus_analysis_report_lanes";
  toy::write_toy_run(dir, {"a", "gravel"}, 2);
  const ExperimentData data = load_experiment({dir.string()});
  ObjectiveLookup lookup = [](const std::string& env, const std::string&, const std::string&) {
    return tarsus::run::ObjectiveFactory([env] { return std::make_unique<toy::ToyObjective>(env, nullptr); });
  };
  const std::string tpl = "[{{CROSS_LANES_TABLE}}]";
  const std::string html = report_html(compare(data, lookup, 1, {}, 4), data, tpl);
  EXPECT_NE(html.find("The same on 4 lanes (gravel)"), std::string::npos) << html;
  EXPECT_NE(html.find("re-evaluated as the mean of 4 lanes"), std::string::npos) << html;
  EXPECT_EQ(report_html(compare(data, lookup, 1), data, tpl), "[]");
  const std::string page = report_html(compare(data, lookup, 1, {}, 4), data, "{{DATA}}");
  EXPECT_TRUE(nlohmann::json::parse(page)["cross_lanes"].is_object());
  // --finished: the cross tables name the runs they left out.
  {
    tarsus::run::Database db((dir / "experiment.sqlite").string(), false);
    db.exec("UPDATE runs SET status = 'running' WHERE env = 'gravel' AND repeat = 1");
  }
  const ExperimentData running = load_experiment({dir.string()});
  const Comparison part = compare(running, lookup, 1, {}, 4, {}, CrossLegs::kFinishedRuns);
  for (const char* placeholder : {"{{CROSS_TABLE}}", "{{CROSS_LANES_TABLE}}"})
    EXPECT_NE(report_html(part, running, placeholder).find("Finished runs only (--finished); left out, unfinished: gravel r1 at "),
              std::string::npos)
        << placeholder;
  EXPECT_EQ(report_html(compare(running, lookup, 1, {}, 4), running, "{{CROSS_TABLE}}").find("left out"), std::string::npos);
  // Claim 3's test under the voxel counts.
  EXPECT_NE(report_html(compare(data, lookup, 1), data, "{{VOXEL_COUNTS}}").find("Mann–Whitney U of the voxel counts"),
            std::string::npos);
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
  EXPECT_EQ(files, 1 + 8 + 4 + 7 + 4 * 3);  // page, assets, legs, figures, run pages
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

  // Figures for papers and a page per run (rendered in a browser by tests/cli/report_browser_test.cpp).
  for (const char* f : {"figures/fitness_a.svg", "figures/fitness_b.svg", "figures/fitness_best.svg",
                        "figures/cross_evaluation.svg", "figures/voxel_counts.svg", "figures/voxel_agreement.svg",
                        "figures/reeb_similarity.svg", "figures/run_a_r0.svg", "runs/a_r0.html", "runs/b_r1.html",
                        "runs/b_r1.genome.json"}) {
    ASSERT_TRUE(fs::exists(out / f)) << f;
    const std::string text = tarsus::read_text_file((out / f).string());
    EXPECT_EQ(text.find("{{"), std::string::npos) << f;
    EXPECT_EQ(text.find("nan"), std::string::npos) << f;
  }
  const std::string run_page = tarsus::read_text_file((out / "runs" / "b_r1.html").string());
  EXPECT_NE(run_page.find("../assets/report.js"), std::string::npos);
  EXPECT_NE(run_page.find("[run]"), std::string::npos);  // the config is shown
  EXPECT_NE(run_page.find("<td>toy</td>"), std::string::npos);  // b's rejections by kind
  const auto rj = embedded_json(run_page);
  ASSERT_TRUE(rj.is_object());
  EXPECT_EQ(rj["legs"].size(), 1u);
  EXPECT_EQ(rj["legs"][0]["file"], "../legs/b_r1.stl");
  EXPECT_NE(html.find("href=\"runs/a_r0.html\""), std::string::npos);
  EXPECT_NE(html.find("href=\"figures/reeb_similarity.svg\""), std::string::npos);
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
