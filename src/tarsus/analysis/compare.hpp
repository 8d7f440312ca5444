#pragma once
// `tarsus compare`: one summary of an experiment (DESIGN §2 "Analysis reported by the
// study"): fitness curves per environment, convergence, Mann–Whitney tests between
// environments of the final best / mean / worst fitness, the cross-evaluation table and
// the morphology tables.
//
// Convergence point of an environment: the first generation after which the mean (over
// repeats) best fitness stays within 1 % of its final value (summary_stats.hpp
// convergence_index); given per repeat too. The "converged" fitness of a repeat is its
// last generation's best, mean and worst (over the valid survivors).
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tarsus/analysis/baseline_comparison.hpp"
#include "tarsus/analysis/cross_evaluation.hpp"
#include "tarsus/analysis/experiment_data.hpp"
#include "tarsus/analysis/mann_whitney.hpp"
#include "tarsus/analysis/morphology.hpp"
#include "tarsus/analysis/summary_stats.hpp"

namespace tarsus::analysis {

// Per generation, across the repeats of one environment that reached it.
struct FitnessCurves {
  std::string env;
  std::vector<int> generation;
  std::vector<MeanSe> best, mean, worst;
  int convergence_generation = -1;        // of the mean best curve
  std::vector<int> repeat_convergence;    // per repeat (of_env order)
  MeanSe final_best, final_mean, final_worst;
  // Repeats still running (or killed): their last stored generation stands in for the
  // final one above, so the table mixes generations until the experiment is complete.
  struct Unfinished {
    std::string label;
    int generation = 0, of = -1;
  };
  std::vector<Unfinished> unfinished;
};

std::vector<FitnessCurves> fitness_curves(const ExperimentData& data, double tolerance_fraction = 0.01);
// "soil  generation 0 → final: best 1.19 ± 0.23 → 0.325 ± 0.022 (×0.27), mean …, worst …"
// (claim 1 of the study: fitness improves); empty without a stored generation. The name
// is padded to env_width (compare's text lines them up under its table).
std::string start_to_final_line(const FitnessCurves& c, int env_width = 0);
// True when the mean best curve was still moving by more than the tolerance into its last
// generation: its "convergence generation" is then the last one, which means it had not
// converged. convergence_label: the generation, with "(still improving)" in that case.
bool still_improving(const FitnessCurves& c);
std::string convergence_label(const FitnessCurves& c);
// The mean best's relative change per generation over the curve's last `window`
// generations, geometric: (last / window generations before)^(1/window) − 1, so −0.025 is
// falling 2.5 % a generation. The 1 % rule looks only at how far the last generations lie
// from the final value: a curve whose last step is flat reads "converged" however fast it
// fell before. This says how fast it was still moving. NaN with fewer than window + 1
// generations or a mean best that is not positive and finite at either end.
inline constexpr int kRecentWindow = 5;
double recent_best_change(const FitnessCurves& c, int window = kRecentWindow);
// "-2.5 %/gen" (one decimal), or "n/a" where recent_best_change is NaN.
std::string recent_best_change_label(const FitnessCurves& c, int window = kRecentWindow);
// "soil: 2 unfinished, their last stored generation taken as final: soil r0 at 3/15, …";
// empty when every repeat of the environment is finished (compare's text, the report).
std::string unfinished_note(const FitnessCurves& c);

struct EnvironmentTest {
  std::string metric;  // "best", "mean", "worst" (final generation)
  std::string env_a, env_b;
  MannWhitneyResult result;  // two-sided, x = env_a's repeats
};

std::vector<EnvironmentTest> final_fitness_tests(const ExperimentData& data);

struct Comparison {
  std::vector<std::string> environments;
  std::vector<FitnessCurves> curves;
  std::vector<EnvironmentTest> tests;
  CrossTable cross;  // as evolved: one stride per cell, the diagonal stored
  // With lanes ≥ 2 and an environment that has lanes (gravel): the table again with every
  // leg of those environments re-evaluated as the mean of that many lanes (cross_evaluate).
  std::optional<CrossTable> cross_lanes;
  Morphology morphology;
  std::vector<BaselineComparison> baselines;  // set by the caller (--baseline; baseline_comparison.hpp)
};

// lanes: 0 or 1, the as-evolved table only; 2 … kMaxLanes, also cross_lanes (InputError
// "--lanes" out of range, before any evaluation). progress: the cross-evaluations' lines.
// legs: whose best legs both cross tables evaluate (kFinishedRuns: `compare --finished`,
// nothing spent on the legs of runs still going on; the rest of the comparison reads every
// run, and names the unfinished ones).
Comparison compare(const ExperimentData& data, const ObjectiveLookup& lookup, int threads,
                   const MorphologyOptions& opt = {}, int lanes = 0, const CrossProgressFn& progress = {},
                   CrossLegs legs = CrossLegs::kAllRuns);

nlohmann::json to_json(const FitnessCurves& c);
nlohmann::json to_json(const Comparison& c);
std::string to_text(const Comparison& c);

}  // namespace tarsus::analysis
