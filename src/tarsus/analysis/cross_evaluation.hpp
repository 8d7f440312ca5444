#pragma once
// Cross-evaluation (DESIGN §2): the best leg of every repeat is evaluated in every
// environment present in the given runs; the table holds, per (origin, environment), the
// mean fitness ± standard error over the origin's repeats, and in each column the
// Mann–Whitney U test of the diagonal cell (legs evolved there) against every other cell.
//
// - Evaluating in environment E uses the configuration of the first run directory that
//   evolved in E (its [robot], [gait], [env] sections), so a column compares legs under
//   exactly the conditions E's own legs were evolved in.
// - The diagonal is not re-evaluated: it is the stored fitness of the best leg.
// - lanes ≥ 2 (`tarsus cross --lanes N`): in every environment with lanes (gravel, where
//   one stride is one chaotic sample of the packing) every leg, the diagonal's included,
//   is re-evaluated as the mean over N lanes ([env] lanes = N, env/registry.hpp). The GA
//   selected its legs on the one stride of lane offset 0, so their stored fitness is
//   partly that lane's luck, which legs from elsewhere never had; with an even N no lane
//   is that stride (N = 4: offsets ±1.5, ±4.5 mm), so every cell of the column is measured
//   alike on strides no leg was selected on.
// - Rejected legs (e.g. an FEA failure under another environment's loads) have fitness
//   +inf: they are left out of the mean, counted in n_rejected, and rank worst in the
//   Mann–Whitney test (replaced by one value above every finite one, so they tie).
// - Cache: every cross evaluation is stored in the origin run's store, table
//   cross_evaluations (docs/analysis.md), keyed by the leg (env, repeat, birth), the target
//   environment and a hash of the target configuration; re-running reads it back.
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tarsus/analysis/experiment_data.hpp"
#include "tarsus/analysis/mann_whitney.hpp"
#include "tarsus/analysis/summary_stats.hpp"
#include "tarsus/run/objective.hpp"

namespace tarsus::analysis {

// Makes the objective factory for an environment name and a run configuration.
using ObjectiveLookup = std::function<run::ObjectiveFactory(
    const std::string& env, const std::string& config_toml, const std::string& source)>;
// The objectives built into this binary (run/objective_registry).
ObjectiveLookup builtin_objective_lookup();

struct CrossCell {
  std::string origin, target;
  std::vector<double> fitness;  // (origin repeats) +inf when rejected
  int n_rejected = 0;
  MeanSe stats;                 // over the valid ones
  bool diagonal = false;
  std::optional<MannWhitneyResult> vs_diagonal;       // two-sided
  std::optional<MannWhitneyResult> vs_diagonal_less;  // H1: the diagonal's fitness is lower
};

// Whose best legs are evaluated: every repeat's, or only those of the runs the store marks
// done (`tarsus cross --finished`: the finished environments' cells while other runs still
// go on; the cells it stores are those the full cross-evaluation reads back from the cache).
// Each column's configuration is its environment's, finished or not.
enum class CrossLegs { kAllRuns, kFinishedRuns };

struct CrossTable {
  std::vector<std::string> environments;
  std::vector<std::string> left_out;  // kFinishedRuns: the unfinished repeats ("fluid r0 at 7/15")
  std::vector<int> lanes;  // per environment: strides averaged per cell (1: as evolved, diagonal stored)
  std::vector<std::vector<CrossCell>> cells;  // [origin][target]
  int evaluated = 0;  // evaluations run now
  int cached = 0;     // read from the stores
};

// lanes: 0 or 1 as evolved; 2 … kMaxLanes as above (InputError "--lanes" otherwise, from
// check_lanes_option).
void check_lanes_option(int lanes);
// The environments whose column was re-evaluated on lanes ("gravel"; comma-separated) and
// how many lanes (1 when none was).
std::string lane_environments(const CrossTable& t);
int lane_count(const CrossTable& t);
// One line of progress (no newline): a line per environment with legs to evaluate, and
// one per evaluation as it finishes, with its fitness, the count and the time so far.
using CrossProgressFn = std::function<void(const std::string& line)>;
// Each evaluation is stored in the cache as it finishes, so a stopped cross-evaluation
// keeps every finished one and a rerun evaluates only the rest.
CrossTable cross_evaluate(const ExperimentData& data, const ObjectiveLookup& lookup, int threads,
                          int lanes = 0, const CrossProgressFn& progress = {},
                          CrossLegs legs = CrossLegs::kAllRuns);

// The configuration text with [env] lanes = n.
std::string config_with_lanes(const std::string& config_toml, int n, const std::string& source);

nlohmann::json to_json(const CrossTable& t);
// compare --lanes's second table: null when there is none.
nlohmann::json to_json(const std::optional<CrossTable>& t);
std::string to_text(const CrossTable& t);

// FNV-1a 64-bit of a text, as 16 hex digits (the configuration key of the cache).
std::string fnv1a_hex(const std::string& text);

}  // namespace tarsus::analysis
