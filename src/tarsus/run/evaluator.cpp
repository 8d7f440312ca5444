#include "tarsus/run/evaluator.hpp"

#include <cmath>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <utility>

#include "tarsus/genome/genome_json.hpp"

namespace tarsus::run {

namespace {
// This thread's processor time. An evaluation's OpenMP loops run on this thread too (as
// the team's master), so on an otherwise idle machine it is the evaluation's wall time.
double thread_cpu_s() {
  timespec ts{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) != 0) return 0.0;
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
}  // namespace

EvaluationRecord Evaluator::evaluate_one(const Objective& objective, const EvalRequest& request) {
  const double cpu0 = thread_cpu_s();
  EvaluationRecord r;
  try {
    r = objective.evaluate(*request.genome, request.context);
  } catch (const std::exception& e) {
    r = EvaluationRecord{};
    r.status = EvalStatus::kRejected;
    r.reject_kind = "exception";
    r.reject_reason = e.what();
  } catch (...) {
    r = EvaluationRecord{};
    r.status = EvalStatus::kRejected;
    r.reject_kind = "exception";
    r.reject_reason = "unknown exception";
  }
  if (r.ok() && !std::isfinite(r.fitness)) {
    r.status = EvalStatus::kRejected;
    r.reject_kind = "non_finite";
    r.reject_reason = "the objective returned a non-finite fitness";
  }
  if (!r.ok()) r.fitness = std::numeric_limits<double>::infinity();
  r.time_cpu_s = thread_cpu_s() - cpu0;
  return r;
}

Evaluator::Evaluator(const ObjectiveFactory& factory, int threads, int cores)
    : Evaluator(factory, threads, core::make_core_share(cores)) {}

Evaluator::Evaluator(const ObjectiveFactory& factory, int threads,
                     std::shared_ptr<core::CoreShare> share)
    : share_(std::move(share)) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (int i = 0; i < threads; ++i) objectives_.push_back(factory());
  if (threads > 1)
    for (int i = 0; i < threads; ++i) workers_.emplace_back([this, i] { worker(static_cast<std::size_t>(i)); });
}

Evaluator::~Evaluator() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_cv_.notify_all();
  for (auto& t : workers_) t.join();
}

void Evaluator::worker(std::size_t w) {
  std::uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_cv_.wait(lock, [&] { return stop_ || epoch_ != seen; });
      if (stop_) return;
      seen = epoch_;
    }
    const auto& batch = *batch_;
    for (;;) {
      const std::size_t i = next_.fetch_add(1);
      if (i >= batch.size()) break;
      {
        const core::ScopedCoreShare running(share_.get());
        (*out_)[i] = evaluate_one(*objectives_[w], batch[i]);
      }
      if (*on_done_) {
        std::lock_guard<std::mutex> lock(done_mutex_);
        try {
          if (!done_error_) (*on_done_)(i, (*out_)[i]);
        } catch (...) {
          done_error_ = std::current_exception();
          next_.store(batch.size());  // start nothing more: the batch fails
        }
      }
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (--active_ == 0) done_cv_.notify_one();
    }
  }
}

std::vector<EvaluationRecord> Evaluator::evaluate(const std::vector<EvalRequest>& batch,
                                                  const RecordDoneFn& on_done) {
  std::vector<EvaluationRecord> out(batch.size());
  if (batch.empty()) return out;
  if (workers_.empty()) {
    for (std::size_t i = 0; i < batch.size(); ++i) {
      {
        const core::ScopedCoreShare running(share_.get());
        out[i] = evaluate_one(*objectives_[0], batch[i]);
      }
      if (on_done) on_done(i, out[i]);
    }
    return out;
  }
  std::unique_lock<std::mutex> lock(mutex_);
  batch_ = &batch;
  out_ = &out;
  on_done_ = &on_done;
  done_error_ = nullptr;
  next_.store(0);
  active_ = workers_.size();
  ++epoch_;
  start_cv_.notify_all();
  done_cv_.wait(lock, [&] { return active_ == 0; });
  batch_ = nullptr;
  out_ = nullptr;
  on_done_ = nullptr;
  if (done_error_) std::rethrow_exception(std::exchange(done_error_, nullptr));
  return out;
}

const EvaluationRecord* EvalCache::find(const std::string& key) const {
  const auto it = map_.find(key);
  return it == map_.end() ? nullptr : &it->second;
}

CachedBatchResult evaluate_cached(BatchEvaluator& evaluator, EvalCache& cache,
                                  const std::vector<const Genome*>& genomes,
                                  const std::vector<EvalContext>& contexts,
                                  const EvaluatedFn& on_evaluated, const EvalCache* resumed) {
  const std::size_t n = genomes.size();
  CachedBatchResult res;
  res.records.resize(n);
  res.from_cache.assign(n, false);
  std::vector<std::string> keys(n);
  std::vector<EvalRequest> todo;
  std::vector<std::size_t> todo_index;
  std::unordered_map<std::string, std::size_t> first_in_batch;
  std::vector<std::size_t> copy_from(n, n);
  for (std::size_t i = 0; i < n; ++i) {
    keys[i] = genome_to_json(*genomes[i], -1);
    if (const EvaluationRecord* hit = cache.find(keys[i])) {
      res.records[i] = *hit;
      res.from_cache[i] = true;
      continue;
    }
    if (const EvaluationRecord* done = resumed ? resumed->find(keys[i]) : nullptr) {
      // Evaluated for this batch before a kill: counts as evaluated, as it did then.
      res.records[i] = *done;
      cache.insert(keys[i], *done);
      ++res.evaluated;
      ++res.resumed;
      continue;
    }
    const auto [it, fresh] = first_in_batch.emplace(keys[i], i);
    if (!fresh) {
      copy_from[i] = it->second;
      continue;
    }
    todo.push_back({genomes[i], contexts[i]});
    todo_index.push_back(i);
  }
  RecordDoneFn on_done;
  if (on_evaluated)
    on_done = [&](std::size_t t, const EvaluationRecord& r) { on_evaluated(keys[todo_index[t]], r); };
  const std::vector<EvaluationRecord> computed = evaluator.evaluate(todo, on_done);
  for (std::size_t t = 0; t < todo.size(); ++t) {
    res.records[todo_index[t]] = computed[t];
    cache.insert(keys[todo_index[t]], computed[t]);
  }
  for (std::size_t i = 0; i < n; ++i)
    if (copy_from[i] < n) {
      res.records[i] = res.records[copy_from[i]];
      res.from_cache[i] = true;
    }
  res.evaluated += static_cast<int>(todo.size());
  res.cache_hits = static_cast<int>(n) - res.evaluated;
  return res;
}

}  // namespace tarsus::run
