#pragma once
// How far a run directory has got (`tarsus status`): each run's generations and stored
// evaluations, each environment's measured time per evaluation, and an estimate of the
// time left. Reads the store only, so it can watch a running experiment (WAL mode lets a
// reader in beside the writer) or a stopped one.
//
// The estimate: per environment, the wall time of its stored generations divided by the
// individuals they hold (the time one more evaluation costs a run there, at the
// experiment's own concurrency); each run's remaining individuals times that; the
// experiment's remaining time is their sum divided by the runs it drives at once. Before
// an environment's first stored generation its time per evaluation is the mean time of
// the evaluations stored so far (their shape + FEA + stride times) divided by the
// evaluations a run has in flight at once (threads / runs at once, at least 1), marked
// as provisional; with none of those either it has no estimate yet.
// Where at least kMinProcessorTimes of an environment's evaluations (computed, not taken
// from the cache; stored or pending), and at least half of them, carry their processor
// time (builds since 2026-12-23), the estimate uses that instead: their mean processor time × the share of individuals
// computed rather than cached ÷ the evaluations a run has in flight at once. Unlike the wall
// time it does not grow while other work takes the machine's cores.
#include <optional>
#include <string>
#include <vector>

#include "tarsus/run/run_config.hpp"
#include "tarsus/run/run_directory.hpp"
#include "tarsus/run/sqlite.hpp"
#include "tarsus/run/store.hpp"

namespace tarsus::run {

struct RunProgress {
  RunKey key;
  std::string state;            // "done", "started" (not finished: running or stopped), "waiting"
  int generation = -1;          // highest generation stored (-1: none)
  int generations_target = 0;
  int evaluations = 0;          // individuals of the stored generations (cache hits included)
  int pending = 0;              // evaluations of the next generation stored before it is
  int planned = 0;              // population + target × children
  std::optional<double> best;   // of the last stored generation
  double wall_s = 0.0;          // wall time of the stored generations
  std::optional<double> remaining_s;
};

struct EnvironmentProgress {
  std::string env;
  int runs = 0, evaluations = 0, pending = 0, planned = 0;
  std::optional<double> wall_per_evaluation_s;  // none before its first stored evaluation
  // From its pending evaluations' own times: no generation of it is stored yet.
  bool provisional = false;
  int provisional_from = 0;                     // the evaluations that mean is over
  // From its evaluations' processor times (see above); none with fewer than kMinProcessorTimes
  // or fewer than half of its computed evaluations.
  std::optional<double> cpu_per_evaluation_s;
  int cpu_from = 0;                             // evaluations with a processor time
  std::optional<double> remaining_s;            // sum over its runs (run time, not wall time)
  // The figure the estimate uses: the processor-time one where there is one.
  std::optional<double> per_evaluation_s() const {
    return cpu_per_evaluation_s ? cpu_per_evaluation_s : wall_per_evaluation_s;
  }
};

inline constexpr int kMinProcessorTimes = 10;

struct ExperimentProgress {
  bool experiment = false;  // an experiment's directory (else one evolve run)
  std::vector<RunProgress> runs;  // as the experiment orders them: environments, then repeats
  std::vector<EnvironmentProgress> environments;
  int evaluations = 0, pending = 0, planned = 0;
  int runs_at_once = 1;  // as `tarsus experiment` drives them on this machine's cores
  // Wall time left: none while an unfinished environment has no estimate.
  std::optional<double> remaining_s;
  double remaining_measured_s = 0.0;  // the same over the runs with an estimate only
  std::optional<double> seconds_since_last_write;  // the store file's age
};

// InputError (flag) when dir holds no store. cores ≤ 0: this machine's (for runs_at_once
// when the config's threads is 0).
ExperimentProgress experiment_progress(const RunDirectory& dir, const std::string& flag,
                                       int cores = 0);

std::string to_text(const ExperimentProgress& p, const std::string& dir_label);

}  // namespace tarsus::run
