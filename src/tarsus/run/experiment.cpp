#include "tarsus/run/experiment.hpp"

#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "tarsus/core/core_share.hpp"
#include "tarsus/run/evaluator.hpp"
#include "tarsus/run/objective.hpp"

namespace tarsus::run {

std::vector<ExperimentRunSummary> run_experiment(const RunConfig& config, const RunDirectory& dir,
                                                 int threads, const RunFinishedFn& on_finished,
                                                 const RunGenerationFn& on_generation) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // Resolve every objective first: an unavailable environment fails before any work.
  std::vector<ObjectiveFactory> factories;
  for (const auto& env : config.environments)
    factories.push_back(builtin_objectives()
                            .get(env, dir.config_path().string(), "experiment.environments")
                            .make(config_to_toml(config), dir.config_path().string()));
  const int n_runs = static_cast<int>(config.environments.size()) * config.repeats;
  const int concurrent = std::max(1, std::min(threads, n_runs));
  const int per_run = std::max(1, threads / concurrent);
  // Every run's evaluations share the same cores for their OpenMP loops: while the runs
  // fill the machine each evaluation gets its share, and the last run left gets them all.
  const std::shared_ptr<core::CoreShare> share = core::make_core_share(threads);
  ExperimentExecutor ex;
  ex.concurrent_runs = concurrent;
  ex.make_evaluator = [&](std::size_t e) -> std::unique_ptr<BatchEvaluator> {
    return std::make_unique<Evaluator>(factories[e], per_run, share);
  };
  return run_experiment(config, dir, ex, on_finished, on_generation);
}

std::vector<ExperimentRunSummary> run_experiment(const RunConfig& config, const RunDirectory& dir,
                                                 const ExperimentExecutor& executor,
                                                 const RunFinishedFn& on_finished,
                                                 const RunGenerationFn& on_generation) {
  std::vector<ExperimentRunSummary> runs;
  std::vector<std::size_t> env_of;
  for (std::size_t e = 0; e < config.environments.size(); ++e)
    for (int r = 0; r < config.repeats; ++r) {
      ExperimentRunSummary s;
      s.key = {config.environments[e], r};
      s.seed = config.seed + static_cast<std::uint64_t>(r);
      runs.push_back(s);
      env_of.push_back(e);
    }
  {
    ExperimentStore store(dir.store_path().string());
    store.set_meta("config_toml", config_to_toml(config));
    store.set_meta("kind", "experiment");  // for `tarsus status` (run/status.hpp)
    for (auto& s : runs) s.skipped = store.run_status(s.key) == std::optional<std::string>("done");
  }
  const int concurrent = std::max(1, executor.concurrent_runs);
  std::atomic<std::size_t> next{0};
  std::atomic<int> exited{0};
  std::mutex m;
  std::exception_ptr error;
  auto work = [&] {
    try {
      ExperimentStore store(dir.store_path().string());
      for (;;) {
        const std::size_t i = next.fetch_add(1);
        if (i >= runs.size()) return;
        {
          std::lock_guard<std::mutex> lock(m);
          if (error) return;
        }
        ExperimentRunSummary& s = runs[i];
        if (!s.skipped) {
          RunSpec spec;
          spec.key = s.key;
          spec.seed = s.seed;
          spec.ga = config.ga;
          spec.ga.generations = config.generations_for(s.key.env);
          if (config.legs != "none") {
            spec.legs_dir = dir.legs_path();
            spec.legs_prefix = s.key.env + "_r" + std::to_string(s.key.repeat) + "_";
            spec.legs_format = config.legs_format;
          }
          ProgressFn progress;
          if (on_generation)
            progress = [&](const GenerationReport& rep, int total) {
              std::lock_guard<std::mutex> lock(m);
              on_generation(s.key, rep, total);
            };
          run_evolution(spec, store, *executor.make_evaluator(env_of[i]), progress);
        }
        const auto stats = store.load_stats(s.key);
        s.generations = stats.empty() ? 0 : stats.back().generation;
        s.best = stats.empty() ? 0.0 : stats.back().best;
        if (on_finished) {
          std::lock_guard<std::mutex> lock(m);
          on_finished(s);
        }
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(m);
      if (!error) error = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < concurrent; ++t)
    pool.emplace_back([&] {
      work();
      ++exited;
    });
  if (executor.serve) executor.serve([&] { return exited.load() == concurrent; });
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return runs;
}

}  // namespace tarsus::run
