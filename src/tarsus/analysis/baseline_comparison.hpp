#pragma once
// Evolved legs against the stock tibiae (docs/baselines.md): per environment, the best
// evolved leg against the best stock leg of `tarsus baseline --env E --out F.json`.
//
// Definitions, per environment E with baseline results for E:
//   x_r   = fitness of repeat r's best leg (rank 0 of its last stored generation), r = 1..n
//   y_s   = fitness of stock leg s in E, over the stock legs not rejected, s = 1..m
//   best stock   = min_s y_s (and its name)
//   evolved best = min_r x_r;  ratio = evolved best / best stock (< 1: the evolved leg
//                  needs less; fitness is minimised)
//   median ratio = median_r x_r / best stock
//   Mann–Whitney U (mann_whitney.hpp, SciPy conventions), x = the repeats' bests, y = the
//   stock legs' fitnesses, alternative "less" (H1: evolved fitness is stochastically
//   smaller); p and U1 reported, and the two-sided p beside it. With few stock legs
//   (m = 4) the smallest one-sided p reachable is 1/C(n+m, m) (exact test: 1/1001 for
//   n = 10), so p < 0.05 needs most repeats to beat every stock leg.
//
// Gravel (an environment with lanes, env::has_lanes): the stored x_r is the stride the GA
// selected leg r on, which the stock legs never had. When the stock file is a lane mean
// (`tarsus baseline --lanes N`) and the cross table on lanes (`compare --lanes N`, the
// same N, so the same lane offsets: env::lane_offset_m) is given, x_r is instead leg r's
// mean over those N lanes (the lanes table's diagonal cell): both sides the same strides
// (with an even N none of them the selected stride; an odd N includes offset 0, and the
// note says so). Otherwise x_r stays the stored fitness and the note says so.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tarsus/analysis/cross_evaluation.hpp"
#include "tarsus/analysis/experiment_data.hpp"
#include "tarsus/analysis/mann_whitney.hpp"

namespace tarsus::analysis {

struct StockResult {
  std::string leg;
  bool ok = false;
  double fitness = 0.0;  // +inf when rejected
  double torque_mean_nm = 0.0;
  double occupancy_percent = 0.0;
};

// One `tarsus baseline --json` output.
struct BaselineSet {
  std::string source;  // file
  std::string environment;
  std::string material;
  int lanes = 1;  // `tarsus baseline --lanes N` (gravel): each leg's fitness is the mean of N
  std::vector<StockResult> legs;
};

// Parses and checks the JSON that `tarsus baseline --out` writes; InputError(source, ...).
BaselineSet baseline_set_from_json(const std::string& text, const std::string& source);
BaselineSet read_baseline_file(const std::string& path);

struct BaselineComparison {
  std::string env;
  std::string baseline_source;
  std::vector<double> repeat_best;   // x, of_env order
  std::vector<double> stock_fitness; // y, stock legs not rejected
  std::string best_stock_leg;
  double best_stock_fitness = 0.0;
  double evolved_best = 0.0;
  double ratio = 0.0;         // evolved_best / best_stock_fitness
  double median_ratio = 0.0;  // median(x) / best_stock_fitness
  int repeats_beating_best_stock = 0;
  bool tested = false;        // false when either sample is empty
  MannWhitneyResult less;     // alternative "less"
  MannWhitneyResult two_sided;
  int stock_lanes = 1;        // BaselineSet::lanes
  int evolved_lanes = 1;      // > 1: x is the lanes table's diagonal (both sides on the same lanes)
  // For an environment whose stride is one chaotic sample (gravel, env::has_lanes): what the
  // two sides are, since the evolved legs were selected on their stored stride and the stock
  // legs were not ("" otherwise). Printed under the table, in the HTML and in the JSON.
  std::string note;
};

// One entry per environment of `data` that has a baseline set (later sets for the same
// environment replace earlier ones). Throws InputError when a set names an environment
// the data does not have (its source and environment named). lanes_table: the cross table
// on lanes (Comparison::cross_lanes), if any; used as above for a set whose lanes equal
// that table's lanes for its environment.
std::vector<BaselineComparison> compare_with_baselines(const ExperimentData& data,
                                                       const std::vector<BaselineSet>& sets,
                                                       const std::optional<CrossTable>& lanes_table = {});

nlohmann::json to_json(const BaselineComparison& c);
// A text table, one row per environment (empty string when there is nothing to show).
std::string baseline_table_text(const std::vector<BaselineComparison>& cs);
// The same as an HTML section for the report ("" when empty).
std::string baseline_table_html(const std::vector<BaselineComparison>& cs);

}  // namespace tarsus::analysis
