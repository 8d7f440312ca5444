// tarsus report RUN_DIR... -o DIR [--threads T] [--lanes N] [--finished] [--baseline F.json]... [--json]
// A self-contained HTML report (analysis/report.hpp, docs/report.md): fitness plots with
// standard-error bands, the cross-evaluation and morphology tables, a three.js viewer of
// the best legs. Open DIR/index.html in a browser; no network needed.
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "command.hpp"
#include "tarsus/analysis/baseline_comparison.hpp"
#include "tarsus/analysis/compare.hpp"
#include "tarsus/analysis/experiment_data.hpp"
#include "tarsus/analysis/report.hpp"

namespace tarsus::cli {

namespace {

struct ReportOptions {
  std::vector<std::string> run_dirs;
  std::string out;
  std::vector<std::string> baselines;
  int threads = 0;
  int lanes = 0;
  bool finished = false;
  bool json = false;
};

void setup_report(CLI::App& app) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* sub = app.add_subcommand("report", "Write an HTML report with plots, tables and a 3D leg viewer");
  sub->add_option("run_dirs", o->run_dirs, "Run directories (experiments or single runs)")
      ->required()->type_name("RUN_DIR...");
  sub->add_option("-o,--out", o->out, "Output folder (created; index.html + assets/ + legs/)")
      ->required()->type_name("DIR");
  sub->add_option("--threads", o->threads, "Evaluation threads for the cross table, 0 = all cores")
      ->type_name("T")->check(CLI::NonNegativeNumber);
  sub->add_option("--lanes", o->lanes,
                  "Also the cross table with every gravel leg, the diagonal's too, re-evaluated as the mean "
                  "of N lanes (as `tarsus cross --lanes N`)")
      ->type_name("N");
  sub->add_flag("--finished", o->finished,
                "Cross tables: only the legs of finished runs (as `tarsus cross --finished`; the runs still "
                "going on are left out and named)");
  sub->add_option("--baseline", o->baselines,
                  "Stock-leg results (`tarsus baseline --env E --out F.json`): evolved best vs best stock leg")
      ->type_name("F.json");
  sub->add_flag("--json", o->json, "Print what was written as JSON");
  sub->callback([o] {
    analysis::check_report_assets(analysis::default_web_dir());
    std::vector<analysis::BaselineSet> sets;
    for (const auto& f : o->baselines) sets.push_back(analysis::read_baseline_file(f));
    const auto data = analysis::load_experiment(o->run_dirs);
    auto c = analysis::compare(data, analysis::builtin_objective_lookup(), o->threads, {}, o->lanes,
                               progress_line,
                               o->finished ? analysis::CrossLegs::kFinishedRuns : analysis::CrossLegs::kAllRuns);
    c.baselines = analysis::compare_with_baselines(data, sets, c.cross_lanes);
    const int files = analysis::write_report(c, data, o->out, analysis::default_web_dir());
    const std::string index = o->out + "/index.html";
    if (o->json)
      print(nlohmann::json{{"out", o->out}, {"index", index}, {"files", files}}.dump(2) + "\n");
    else
      print("report: " + index + " (" + std::to_string(files) + " files)\n");
  });
}

}  // namespace

TARSUS_COMMAND(80, setup_report);

}  // namespace tarsus::cli
