// tarsus compare RUN_DIR... [--threads T] [--json]
// The experiment summary (analysis/compare.hpp): fitness and convergence per environment,
// Mann-Whitney tests between environments, the cross-evaluation table, voxel and
// Reeb-graph similarity.
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "tarsus/analysis/compare.hpp"
#include "tarsus/analysis/experiment_data.hpp"

namespace tarsus::cli {

namespace {

struct CompareOptions {
  std::vector<std::string> run_dirs;
  int threads = 0;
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
  sub->add_flag("--json", o->json, "Print the summary as one JSON object");
  sub->callback([o] {
    const auto data = analysis::load_experiment(o->run_dirs);
    const auto c = analysis::compare(data, analysis::builtin_objective_lookup(), o->threads);
    print(o->json ? analysis::to_json(c).dump(2) + "\n" : analysis::to_text(c));
  });
}

}  // namespace

TARSUS_COMMAND(70, setup_compare);

}  // namespace tarsus::cli
