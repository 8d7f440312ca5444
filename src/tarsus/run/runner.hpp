#pragma once
// Drives one evolutionary run (one environment, one repeat) against a store:
//   generation 0: initial population → evaluate → rank → write
//   generation g: children(pop) → evaluate → (μ+λ) survivors → write   (one transaction)
// If the store already holds generations of this run, the run resumes after the last one
// written: the population and the evaluation cache are reloaded from the store, and since
// every random draw is keyed by (seed, generation, individual), the resumed run ends
// exactly as an uninterrupted one.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tarsus/evo/ga_config.hpp"
#include "tarsus/evo/selection.hpp"
#include "tarsus/run/evaluator.hpp"
#include "tarsus/run/store.hpp"

namespace tarsus::run {

struct RunSpec {
  RunKey key;
  std::uint64_t seed = 1;
  evo::GaConfig ga;
  // Leg files (empty legs_dir: none): legs_dir/<prefix>gen_NNNN_best.<fmt> after each
  // generation, legs_dir/<prefix>final_rank_NN.<fmt> at the end.
  std::filesystem::path legs_dir;
  std::string legs_prefix;
  std::string legs_format = "stl";
  // Test hook: stop (as if killed) after writing this generation.
  std::optional<int> stop_after_generation;
};

struct GenerationReport {
  evo::GenerationStats stats;
  int evaluations = 0, cache_hits = 0;
  // Of the evaluations, those computed before a kill and taken back from the store (their
  // time is not in wall_s).
  int resumed_evaluations = 0;
  double wall_s = 0.0;
  bool resumed_from_store = false;  // reported once for the generation a resume starts after
};

struct RunResult {
  std::vector<evo::GenerationStats> generations;  // 0..N, from the store
  evo::Individual best;
  bool resumed = false;
  int first_generation_run = 0;  // the first generation computed by this call
};

using ProgressFn = std::function<void(const GenerationReport&, int total_generations)>;

RunResult run_evolution(const RunSpec& spec, ExperimentStore& store, BatchEvaluator& evaluator,
                        const ProgressFn& progress = {});

}  // namespace tarsus::run
