#pragma once
// Evaluation on MPI ranks (built with TARSUS_WITH_MPI; docs/scaling.md).
//
//   rank 0   runs the GA (evolve) or every run of an experiment at once; its MpiPool keeps
//            one queue of evaluations and sends the next one to whichever worker slot is
//            free (dynamic load balancing: strides differ in cost)
//   rank k   mpi_worker_main: builds the objectives from the configuration rank 0 sends,
//            evaluates tasks on `threads` local threads and sends each record back
//
// Messages are plain MPI point-to-point sends of JSON text: a task is the canonical
// genome JSON with its EvalContext, a result the record JSON (record_json.hpp) with its
// timings. Both round-trip doubles exactly and evaluate_cached stays on rank 0, so the
// stored results are those of the threaded Evaluator, whatever the number of ranks.
//
// Every MPI call is made on the thread that initialised MPI (MPI_THREAD_FUNNELED): rank
// 0's GA or experiment runs on other threads, which block in evaluate() while serve()
// moves messages; each record is handed to the waiting thread (and so to the runner,
// which stores it) as soon as it arrives, so a killed job loses only those in flight.
// Waiting ranks poll (MPI_Iprobe + a short sleep) rather than block, because a blocking
// OpenMPI receive spins a core that the evaluations need.
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "tarsus/run/evaluator.hpp"
#include "tarsus/run/objective.hpp"

namespace tarsus::run {

// MPI_Init_thread / MPI_Finalize. On rank 0 the destructor also releases the workers if
// no pool did (e.g. rank 0 refused its input), so they never wait forever.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool is_root() const { return rank_ == 0; }
  // Rank 0: tells every worker to stop (idempotent).
  void release_workers();

 private:
  int rank_ = 0;
  int size_ = 1;
  bool released_ = false;
};

// Ranks ≥ 1: serve evaluations until rank 0 says stop. threads ≤ 0: all cores. The
// environments rank 0 names are looked up in `objectives` (another registry: tests).
void mpi_worker_main(MpiSession& session, int threads,
                     const ObjectiveRegistry& objectives = builtin_objectives());

// Rank 0 of a session with at least one worker.
class MpiPool {
 public:
  // Sends the run's whole configuration and the environment names to every worker and
  // waits until each has built its objectives (a worker's failure throws here).
  MpiPool(MpiSession& session, const std::string& config_toml, const std::string& source,
          const std::vector<std::string>& environments);
  ~MpiPool();  // releases the workers
  MpiPool(const MpiPool&) = delete;
  MpiPool& operator=(const MpiPool&) = delete;

  int slots() const;  // evaluations that can run at once over all workers
  // An evaluator for environments[env_index]; any number may be used at once from
  // different threads, all sharing the one queue.
  std::unique_ptr<BatchEvaluator> evaluator(std::size_t env_index);
  // Moves messages on the calling (MPI) thread until finished() returns true. A failure
  // (a worker's error) makes every waiting and later evaluate() throw, and is rethrown
  // here once finished() holds.
  void serve(const std::function<bool()>& finished);
  // Runs work() on a new thread while serving on this one; rethrows what work() threw.
  void drive(const std::function<void()>& work);

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace tarsus::run
