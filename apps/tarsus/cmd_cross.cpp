// tarsus cross RUN_DIR... [--threads T] [--lanes N] [--finished] [--json]
// The cross-evaluation table (analysis/cross_evaluation.hpp): the best leg of each repeat
// evaluated in every environment of the given runs, cached in the runs' stores.
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "tarsus/analysis/cross_evaluation.hpp"
#include "tarsus/analysis/experiment_data.hpp"
#include "tarsus/env/registry.hpp"

namespace tarsus::cli {

namespace {

struct CrossOptions {
  std::vector<std::string> run_dirs;
  int threads = 0;
  int lanes = 0;
  bool finished = false;
  bool json = false;
};

void setup_cross(CLI::App& app) {
  auto o = std::make_shared<CrossOptions>();
  CLI::App* sub = app.add_subcommand(
      "cross", "Cross-evaluation: each repeat's best leg in every environment (table, Mann-Whitney)");
  sub->add_option("run_dirs", o->run_dirs, "Run directories (experiments or single runs)")
      ->required()->type_name("RUN_DIR...");
  sub->add_option("--threads", o->threads, "Evaluation threads, 0 = all cores")
      ->type_name("T")->check(CLI::NonNegativeNumber);
  sub->add_option("--lanes", o->lanes,
                  "Gravel: re-evaluate every leg, the diagonal's too, as the mean of N lanes (4: none is "
                  "the stride the legs were selected on)")
      ->type_name("N")->check(CLI::Range(2, tarsus::kMaxLanes));
  sub->add_flag("--finished", o->finished,
                "Only the legs of finished runs (the others still running are left out and named); "
                "what it evaluates is cached for the full cross-evaluation");
  sub->add_flag("--json", o->json, "Print the table as one JSON object");
  sub->callback([o] {
    const auto data = analysis::load_experiment(o->run_dirs);
    const auto table = analysis::cross_evaluate(data, analysis::builtin_objective_lookup(), o->threads,
                                               o->lanes, progress_line,
                                               o->finished ? analysis::CrossLegs::kFinishedRuns
                                                           : analysis::CrossLegs::kAllRuns);
    print(o->json ? analysis::to_json(table).dump(2) + "\n" : analysis::to_text(table));
  });
}

}  // namespace

TARSUS_COMMAND(60, setup_cross);

}  // namespace tarsus::cli
