// tarsus compare RUN_DIR... [--threads T] [--lanes N] [--finished] [--baseline F.json]... [--json]
// The experiment summary (analysis/compare.hpp): fitness and convergence per environment,
// Mann-Whitney tests between environments, the cross-evaluation table, voxel and
// Reeb-graph similarity.
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "tarsus/analysis/baseline_comparison.hpp"
#include "tarsus/analysis/compare.hpp"
#include "tarsus/analysis/experiment_data.hpp"

namespace tarsus::cli {

namespace {

struct CompareOptions {
  std::vector<std::string> run_dirs;
  std::vector<std::string> baselines;
  int threads = 0;
  int lanes = 0;
  bool finished = false;
  bool json = false;
};

void setup_compare(CLI::App& app) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* sub = app.add_subcommand(
      "compare", "Summary of runs: convergence, Mann-Whitney, cross table, voxel + Reeb similarity");
  sub->add_option("run_dirs", o->run_dirs, "Run directories (experiments or single runs)")
      ->required()->type_name("RUN_DIR...");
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
  sub->add_flag("--json", o->json, "Print the summary as one JSON object");
  sub->callback([o] {
    std::vector<analysis::BaselineSet> sets;
    for (const auto& f : o->baselines) sets.push_back(analysis::read_baseline_file(f));
    const auto data = analysis::load_experiment(o->run_dirs);
    auto c = analysis::compare(data, analysis::builtin_objective_lookup(), o->threads, {}, o->lanes,
                               progress_line,
                               o->finished ? analysis::CrossLegs::kFinishedRuns : analysis::CrossLegs::kAllRuns);
    c.baselines = analysis::compare_with_baselines(data, sets, c.cross_lanes);
    print(o->json ? analysis::to_json(c).dump(2) + "\n" : analysis::to_text(c));
  });
}

}  // namespace

TARSUS_COMMAND(70, setup_compare);

}  // namespace tarsus::cli
