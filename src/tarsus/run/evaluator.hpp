#pragma once
// Batch evaluation on a pool of std::threads (the GA never spawns threads).
//
// Each worker owns its own Objective instance, built by the factory when the evaluator is
// constructed. A batch is a flat list of requests; workers take the next index from an
// atomic counter and write the record at that index, so the output depends only on the
// requests, never on the thread count or on scheduling.
//
// Failures never crash a run: an exception thrown by an objective becomes a rejection
// (reject_kind "exception", the message as reason), and an "ok" record with a non-finite
// fitness becomes a rejection of kind "non_finite".
#include <atomic>
#include <condition_variable>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

#include "tarsus/core/core_share.hpp"
#include "tarsus/run/objective.hpp"

namespace tarsus::run {

struct EvalRequest {
  const Genome* genome = nullptr;
  EvalContext context;
};

// Called once for each record of a batch as soon as it is computed (index into the batch),
// one call at a time, from whichever thread computed it: the runner stores each finished
// evaluation at once, so a killed run loses none of them.
using RecordDoneFn = std::function<void(std::size_t index, const EvaluationRecord& record)>;

// What the runner calls to score a batch: records[i] for batch[i], whatever the schedule.
// Implemented by the thread pool below and by MpiEvaluator (run/mpi_evaluator.hpp, built
// with TARSUS_WITH_MPI), which sends the batch to MPI worker ranks and reports each
// record on the calling thread as it comes back.
class BatchEvaluator {
 public:
  virtual ~BatchEvaluator() = default;
  virtual int threads() const = 0;  // evaluations that can run at once
  virtual std::vector<EvaluationRecord> evaluate(const std::vector<EvalRequest>& batch,
                                                 const RecordDoneFn& on_done = {}) = 0;
};

class Evaluator : public BatchEvaluator {
 public:
  // threads ≤ 0: std::thread::hardware_concurrency(). With 1 thread evaluation runs on
  // the calling thread. cores: the cores this evaluator may use (≤ 0: the machine's).
  // The OpenMP loops inside each evaluation (the gravel DEM, the water solver) share
  // them with the evaluations running beside it (core/core_share.hpp): one each when
  // they fill the cores, all of them for the last one left, so evaluations side by side
  // never ask for more threads than there are cores and no core idles at a batch's end.
  // With OMP_NUM_THREADS set there is no share, and that setting decides.
  Evaluator(const ObjectiveFactory& factory, int threads, int cores = 0);
  // The same with a share that other evaluators use too (an experiment's runs side by
  // side); nullptr: OpenMP's own teams.
  Evaluator(const ObjectiveFactory& factory, int threads, std::shared_ptr<core::CoreShare> share);
  ~Evaluator();
  Evaluator(const Evaluator&) = delete;
  Evaluator& operator=(const Evaluator&) = delete;

  int threads() const override { return static_cast<int>(objectives_.size()); }
  // The share the evaluations run in (nullptr with OMP_NUM_THREADS set).
  const core::CoreShare* core_share() const { return share_.get(); }
  std::vector<EvaluationRecord> evaluate(const std::vector<EvalRequest>& batch,
                                         const RecordDoneFn& on_done = {}) override;

  // Exposed for tests: one guarded evaluation.
  static EvaluationRecord evaluate_one(const Objective& objective, const EvalRequest& request);

 private:
  void worker(std::size_t w);

  std::vector<std::unique_ptr<Objective>> objectives_;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_cv_, done_cv_;
  const std::vector<EvalRequest>* batch_ = nullptr;
  std::vector<EvaluationRecord>* out_ = nullptr;
  const RecordDoneFn* on_done_ = nullptr;
  std::shared_ptr<core::CoreShare> share_;
  std::mutex done_mutex_;           // serialises on_done calls
  std::exception_ptr done_error_;   // the first exception thrown by on_done (rethrown)
  std::atomic<std::size_t> next_{0};
  std::size_t active_ = 0;
  std::uint64_t epoch_ = 0;
  bool stop_ = false;
};

// Identical genomes are evaluated once per run: the cache is keyed by the canonical
// one-line genome JSON (genome_to_json(g, -1)). Within a batch the first occurrence (in
// index order) is evaluated and the later ones copy its record, so the result is the same
// whatever the schedule; a resumed run refills the cache from the store.
class EvalCache {
 public:
  const EvaluationRecord* find(const std::string& key) const;
  void insert(const std::string& key, const EvaluationRecord& r) { map_.emplace(key, r); }
  std::size_t size() const { return map_.size(); }

 private:
  std::unordered_map<std::string, EvaluationRecord> map_;
};

struct CachedBatchResult {
  std::vector<EvaluationRecord> records;
  std::vector<bool> from_cache;  // true where the record was copied, not computed
  int evaluated = 0;  // computed now, or taken back from `resumed` (of them: resumed)
  int resumed = 0;
  int cache_hits = 0;
};

// Called for each genome evaluated (its cache key, its record) as soon as it is computed.
using EvaluatedFn = std::function<void(const std::string& key, const EvaluationRecord& record)>;

// Evaluates genomes[i] with contexts[i], consulting and filling the cache. `resumed` holds
// the records this batch computed before a kill (the store's pending evaluations): they
// are taken as computed (evaluated, not cache hits), so the resumed generation is stored
// exactly as the uninterrupted one.
CachedBatchResult evaluate_cached(BatchEvaluator& evaluator, EvalCache& cache,
                                  const std::vector<const Genome*>& genomes,
                                  const std::vector<EvalContext>& contexts,
                                  const EvaluatedFn& on_evaluated = {},
                                  const EvalCache* resumed = nullptr);

}  // namespace tarsus::run
