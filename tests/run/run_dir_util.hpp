#pragma once
// Shared by the run/ tests that drive experiments: a fresh run directory under the temp
// folder and an executor of the cheap curve objectives (test_objectives.hpp).
#include <filesystem>
#include <memory>
#include <string>

#include "tarsus/run/evaluator.hpp"
#include "tarsus/run/experiment.hpp"
#include "tarsus/run/run_directory.hpp"
#include "test_objectives.hpp"

namespace tarsus::run::testing {

// <temp>/tarsus_<prefix>_<name>, emptied, with the config written (as `--out` would).
inline RunDirectory fresh_run_dir(const std::string& prefix, const std::string& name, const RunConfig& c) {
  const auto root = std::filesystem::temp_directory_path() / ("tarsus_" + prefix + "_" + name);
  std::filesystem::remove_all(root);
  return create_run_directory(root, c, "--out");
}

// `concurrent` runs at once, each evaluating CurveObjective on one thread.
inline ExperimentExecutor curve_executor(int concurrent) {
  ExperimentExecutor ex;
  ex.concurrent_runs = concurrent;
  ex.make_evaluator = [](std::size_t) -> std::unique_ptr<BatchEvaluator> {
    return std::make_unique<Evaluator>([] { return std::make_unique<CurveObjective>(); }, 1);
  };
  return ex;
}

}  // namespace tarsus::run::testing
