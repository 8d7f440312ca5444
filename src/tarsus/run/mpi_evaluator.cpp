#include "tarsus/run/mpi_evaluator.hpp"

// The C API only: no MPI C++ bindings.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <list>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>
#include <unordered_map>

#include "tarsus/core/core_share.hpp"
#include "tarsus/genome/genome_json.hpp"
#include "tarsus/run/objective.hpp"
#include "tarsus/run/record_json.hpp"
#include "tarsus/run/run_config.hpp"

namespace tarsus::run {

namespace {

using nlohmann::json;

// Message tags. Rank 0 → worker: setup, task, stop. Worker → rank 0: hello, result, error.
enum Tag : int { kSetup = 1, kTask = 2, kStop = 3, kHello = 4, kResult = 5, kError = 6 };

struct Message {
  int source = 0;
  int tag = 0;
  std::string text;
};

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI call failed: ") + what);
}

// A waiting message from `source` (MPI_ANY_SOURCE allowed), if one has arrived.
bool try_receive(int source, Message& out) {
  int flag = 0;
  MPI_Status st;
  check(MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st), "MPI_Iprobe");
  if (!flag) return false;
  int n = 0;
  check(MPI_Get_count(&st, MPI_CHAR, &n), "MPI_Get_count");
  out.source = st.MPI_SOURCE;
  out.tag = st.MPI_TAG;
  out.text.assign(static_cast<std::size_t>(n), '\0');
  check(MPI_Recv(out.text.data(), n, MPI_CHAR, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD,
                 MPI_STATUS_IGNORE),
        "MPI_Recv");
  return true;
}

// Non-blocking sends whose buffers live until MPI has taken them. Blocking sends could
// deadlock: a task and a result larger than the eager limit may cross on the wire.
class Outbox {
 public:
  void send(int dest, int tag, std::string text) {
    pending_.push_back({MPI_REQUEST_NULL, std::move(text)});
    Pending& p = pending_.back();
    check(MPI_Isend(p.text.data(), static_cast<int>(p.text.size()), MPI_CHAR, dest, tag,
                    MPI_COMM_WORLD, &p.request),
          "MPI_Isend");
  }
  void reap() {
    for (auto it = pending_.begin(); it != pending_.end();) {
      int done = 0;
      check(MPI_Test(&it->request, &done, MPI_STATUS_IGNORE), "MPI_Test");
      it = done ? pending_.erase(it) : std::next(it);
    }
  }
  void wait_all() {
    for (auto& p : pending_) MPI_Wait(&p.request, MPI_STATUS_IGNORE);
    pending_.clear();
  }

 private:
  struct Pending {
    MPI_Request request;
    std::string text;
  };
  std::list<Pending> pending_;  // stable addresses for the buffers
};

// Polling back-off: 50 µs doubling to 1 ms while nothing happens.
class Idle {
 public:
  void reset() { us_ = 50; }
  void wait() {
    std::this_thread::sleep_for(std::chrono::microseconds(us_));
    us_ = std::min(us_ * 2, 1000);
  }

 private:
  int us_ = 50;
};

int resolve_threads(int threads) {
  return threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

// --- worker side -------------------------------------------------------------------

struct WorkerTask {
  std::uint64_t id = 0;
  std::size_t env = 0;
  Genome genome;
  EvalContext context;
};

struct WorkerResult {
  std::uint64_t id = 0;
  EvaluationRecord record;
};

std::string encode_result(const WorkerResult& r) {
  return json{{"id", r.id},
              {"record", record_to_json(r.record)},
              {"time_shape_s", r.record.time_shape_s},
              {"time_fea_s", r.record.time_fea_s},
              {"time_sim_s", r.record.time_sim_s},
              {"time_cpu_s", r.record.time_cpu_s}}
      .dump();
}

WorkerResult decode_result(const std::string& text) {
  const json j = json::parse(text);
  WorkerResult r;
  r.id = j.at("id").get<std::uint64_t>();
  r.record = record_from_json(j.at("record").get<std::string>());
  r.record.time_shape_s = j.at("time_shape_s").get<double>();
  r.record.time_fea_s = j.at("time_fea_s").get<double>();
  r.record.time_sim_s = j.at("time_sim_s").get<double>();
  r.record.time_cpu_s = j.at("time_cpu_s").get<double>();
  return r;
}

std::string encode_task(std::uint64_t id, std::size_t env, const EvalRequest& req) {
  const EvalContext& c = req.context;
  return json{{"id", id},
              {"env", env},
              {"seed", c.seed},
              {"repeat", c.repeat},
              {"generation", c.generation},
              {"individual", c.individual},
              {"genome", genome_to_json(*req.genome, -1)}}
      .dump();
}

WorkerTask decode_task(const std::string& text, const GenomeLimits& limits) {
  const json j = json::parse(text);
  WorkerTask t;
  t.id = j.at("id").get<std::uint64_t>();
  t.env = j.at("env").get<std::size_t>();
  t.context.seed = j.at("seed").get<std::uint64_t>();
  t.context.repeat = j.at("repeat").get<int>();
  t.context.generation = j.at("generation").get<int>();
  t.context.individual = j.at("individual").get<int>();
  t.genome = genome_from_json(j.at("genome").get<std::string>(), "MPI task", limits);
  return t;
}

// The worker's own threads: each builds its objectives lazily (one per environment it is
// sent) and takes tasks from a local queue; the MPI thread forwards tasks and results.
class LocalPool {
 public:
  // A rank's --threads are its cores: the evaluations running on them share them with
  // their OpenMP loops, one each when all threads are busy (core/core_share.hpp;
  // OMP_NUM_THREADS, when set, decides instead).
  LocalPool(std::vector<ObjectiveFactory> factories, int threads)
      : factories_(std::move(factories)), share_(core::make_core_share(threads)) {
    for (int i = 0; i < threads; ++i) threads_.emplace_back([this] { run(); });
  }
  ~LocalPool() {
    {
      std::lock_guard<std::mutex> lock(m_);
      stop_ = true;
      tasks_.clear();  // queued work is dropped; running evaluations finish
    }
    cv_.notify_all();
    for (auto& t : threads_) t.join();
  }
  void push(WorkerTask t) {
    {
      std::lock_guard<std::mutex> lock(m_);
      tasks_.push_back(std::move(t));
    }
    cv_.notify_one();
  }
  bool pop_result(WorkerResult& out) {
    std::lock_guard<std::mutex> lock(m_);
    if (results_.empty()) return false;
    out = std::move(results_.front());
    results_.pop_front();
    return true;
  }

 private:
  void run() {
    std::vector<std::unique_ptr<Objective>> objectives(factories_.size());
    for (;;) {
      WorkerTask t;
      {
        std::unique_lock<std::mutex> lock(m_);
        cv_.wait(lock, [&] { return stop_ || !tasks_.empty(); });
        if (stop_) return;
        t = std::move(tasks_.front());
        tasks_.pop_front();
      }
      WorkerResult r;
      r.id = t.id;
      if (t.env >= objectives.size()) {
        r.record.status = EvalStatus::kRejected;
        r.record.reject_kind = "exception";
        r.record.reject_reason = "MPI task names environment index " + std::to_string(t.env);
      } else {
        if (!objectives[t.env]) {
          // Factories are called one at a time, as the threaded Evaluator does.
          std::lock_guard<std::mutex> lock(build_m_);
          objectives[t.env] = factories_[t.env]();
        }
        const core::ScopedCoreShare running(share_.get());
        r.record = Evaluator::evaluate_one(*objectives[t.env], {&t.genome, t.context});
      }
      std::lock_guard<std::mutex> lock(m_);
      results_.push_back(std::move(r));
    }
  }

  std::vector<ObjectiveFactory> factories_;
  std::shared_ptr<core::CoreShare> share_;
  std::vector<std::thread> threads_;
  std::mutex m_, build_m_;
  std::condition_variable cv_;
  std::deque<WorkerTask> tasks_;
  std::deque<WorkerResult> results_;
  bool stop_ = false;
};

Message wait_for_message(int source) {
  Message m;
  Idle idle;
  while (!try_receive(source, m)) idle.wait();
  return m;
}

}  // namespace

// --- session -----------------------------------------------------------------------

MpiSession::MpiSession() {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (initialised) throw std::logic_error("MPI is already initialised");
  int provided = 0;
  check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw std::runtime_error("the MPI library does not support MPI_THREAD_FUNNELED");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
  if (is_root()) release_workers();
  MPI_Finalize();
}

void MpiSession::release_workers() {
  if (!is_root() || released_) return;
  released_ = true;
  for (int r = 1; r < size_; ++r) MPI_Send(nullptr, 0, MPI_CHAR, r, kStop, MPI_COMM_WORLD);
}

// --- worker ------------------------------------------------------------------------

void mpi_worker_main(MpiSession& session, int threads, const ObjectiveRegistry& objectives) {
  threads = resolve_threads(threads);
  Outbox out;
  Message setup = wait_for_message(0);
  if (setup.tag == kStop) return;
  std::vector<ObjectiveFactory> factories;
  GenomeLimits limits;
  try {
    if (setup.tag != kSetup) throw std::runtime_error("expected the setup message first");
    const json j = json::parse(setup.text);
    const std::string toml = j.at("config_toml").get<std::string>();
    const std::string source = j.at("source").get<std::string>();
    limits = config_from_toml(toml, source).ga.limits;
    for (const auto& env : j.at("environments"))
      factories.push_back(objectives.get(env.get<std::string>(), source, "experiment.environments")
                              .make(toml, source));
  } catch (const std::exception& e) {
    out.send(0, kError, "rank " + std::to_string(session.rank()) + ": " + e.what());
    while (wait_for_message(0).tag != kStop) {
    }
    out.wait_all();
    return;
  }
  LocalPool pool(std::move(factories), threads);
  out.send(0, kHello, json{{"slots", threads}}.dump());
  Idle idle;
  for (;;) {
    bool busy = false;
    WorkerResult r;
    while (pool.pop_result(r)) {
      out.send(0, kResult, encode_result(r));
      busy = true;
    }
    out.reap();
    Message m;
    if (try_receive(0, m)) {
      busy = true;
      if (m.tag == kStop) break;
      try {
        if (m.tag != kTask) throw std::runtime_error("unexpected message tag " + std::to_string(m.tag));
        pool.push(decode_task(m.text, limits));
      } catch (const std::exception& e) {
        out.send(0, kError, "rank " + std::to_string(session.rank()) + ": " + e.what());
      }
    }
    if (busy) idle.reset(); else idle.wait();
  }
  out.wait_all();
}

// --- rank 0 ------------------------------------------------------------------------

struct MpiPool::Impl {
  struct Batch {
    std::vector<EvaluationRecord> out;
    std::deque<std::size_t> arrived;  // indices whose record is in `out`, not yet reported
  };
  struct Task {
    std::uint64_t id = 0;
    Batch* batch = nullptr;
    std::size_t index = 0;
    std::string message;
  };

  explicit Impl(MpiSession& s) : session(s), free_slots(static_cast<std::size_t>(s.size()), 0) {}

  MpiSession& session;
  std::vector<int> free_slots;  // free evaluation slots per rank (index 0 unused)
  int total_slots = 0;
  std::size_t n_env = 0;
  int next_rank = 1;  // round-robin start among free workers
  Outbox out;

  std::mutex m;
  std::condition_variable cv;
  std::deque<Task> queue;  // not yet sent, first come first served
  std::unordered_map<std::uint64_t, std::pair<Batch*, std::size_t>> in_flight;
  std::uint64_t next_id = 0;
  std::exception_ptr failure;

  // Queues the batch and waits on the calling thread, reporting each record through
  // on_done (without the lock: it writes the store) as soon as pump() has received it.
  std::vector<EvaluationRecord> evaluate(std::size_t env, const std::vector<EvalRequest>& batch,
                                         const RecordDoneFn& on_done) {
    Batch b;
    b.out.resize(batch.size());
    if (batch.empty()) return b.out;
    std::uint64_t first = 0;
    {
      std::lock_guard<std::mutex> lock(m);
      if (failure) std::rethrow_exception(failure);
      first = next_id;
      next_id += batch.size();
    }
    std::vector<Task> tasks(batch.size());
    for (std::size_t i = 0; i < batch.size(); ++i)
      tasks[i] = {first + i, &b, i, encode_task(first + i, env, batch[i])};
    std::unique_lock<std::mutex> lock(m);
    if (failure) std::rethrow_exception(failure);
    for (auto& t : tasks) queue.push_back(std::move(t));
    try {
      for (std::size_t reported = 0; reported < batch.size(); ++reported) {
        cv.wait(lock, [&] { return !b.arrived.empty() || failure; });
        if (b.arrived.empty()) std::rethrow_exception(failure);
        const std::size_t i = b.arrived.front();
        b.arrived.pop_front();
        if (on_done) {
          lock.unlock();
          on_done(i, b.out[i]);
          lock.lock();
        }
      }
    } catch (...) {
      // on_done threw or the pool failed: nothing may point at `b` once it is gone. A
      // result that still arrives frees its slot and is dropped.
      if (!lock.owns_lock()) lock.lock();
      std::erase_if(queue, [&](const Task& t) { return t.batch == &b; });
      std::erase_if(in_flight, [&](const auto& kv) { return kv.second.first == &b; });
      throw;
    }
    return std::move(b.out);
  }

  // One round: receive what has arrived, send queued tasks to free slots.
  bool pump() {
    bool busy = false;
    Message msg;
    while (try_receive(MPI_ANY_SOURCE, msg)) {
      busy = true;
      if (msg.tag == kError) throw std::runtime_error("MPI worker " + msg.text);
      if (msg.tag != kResult)
        throw std::runtime_error("unexpected MPI message tag " + std::to_string(msg.tag) +
                                 " from rank " + std::to_string(msg.source));
      WorkerResult r = decode_result(msg.text);
      std::lock_guard<std::mutex> lock(m);
      ++free_slots[static_cast<std::size_t>(msg.source)];
      const auto it = in_flight.find(r.id);
      if (it == in_flight.end()) continue;
      auto [batch, index] = it->second;
      in_flight.erase(it);
      batch->out[index] = std::move(r.record);
      batch->arrived.push_back(index);
      cv.notify_all();
    }
    {
      std::lock_guard<std::mutex> lock(m);
      const int size = session.size();
      while (!queue.empty()) {
        int rank = -1;
        for (int k = 0; k < size - 1 && rank < 0; ++k) {
          const int r = 1 + (next_rank - 1 + k) % (size - 1);
          if (free_slots[static_cast<std::size_t>(r)] > 0) rank = r;
        }
        if (rank < 0) break;
        next_rank = 1 + rank % (size - 1);
        Task t = std::move(queue.front());
        queue.pop_front();
        in_flight.emplace(t.id, std::make_pair(t.batch, t.index));
        --free_slots[static_cast<std::size_t>(rank)];
        out.send(rank, kTask, std::move(t.message));
        busy = true;
      }
    }
    out.reap();
    return busy;
  }

  void fail(std::exception_ptr e) {
    std::lock_guard<std::mutex> lock(m);
    if (!failure) failure = e;
    queue.clear();
    in_flight.clear();  // the waiting batches are abandoned; late results are dropped
    cv.notify_all();
  }
};

namespace {
class MpiEvaluator : public BatchEvaluator {
 public:
  MpiEvaluator(MpiPool::Impl& pool, std::size_t env) : pool_(pool), env_(env) {}
  int threads() const override { return pool_.total_slots; }
  std::vector<EvaluationRecord> evaluate(const std::vector<EvalRequest>& batch,
                                         const RecordDoneFn& on_done = {}) override {
    return pool_.evaluate(env_, batch, on_done);  // each record reported as it arrives
  }

 private:
  MpiPool::Impl& pool_;
  std::size_t env_;
};
}  // namespace

MpiPool::MpiPool(MpiSession& session, const std::string& config_toml, const std::string& source,
                 const std::vector<std::string>& environments)
    : impl_(std::make_unique<Impl>(session)) {
  if (!session.is_root() || session.size() < 2)
    throw std::logic_error("MpiPool needs rank 0 of at least two ranks");
  impl_->n_env = environments.size();
  const std::string setup =
      json{{"config_toml", config_toml}, {"source", source}, {"environments", environments}}.dump();
  for (int r = 1; r < session.size(); ++r) impl_->out.send(r, kSetup, setup);
  int hellos = 0;
  Idle idle;
  while (hellos < session.size() - 1) {
    Message m;
    if (!try_receive(MPI_ANY_SOURCE, m)) {
      impl_->out.reap();
      idle.wait();
      continue;
    }
    if (m.tag == kError) throw std::runtime_error("MPI worker " + m.text);
    if (m.tag != kHello) throw std::runtime_error("unexpected MPI message during setup");
    const int slots = json::parse(m.text).at("slots").get<int>();
    impl_->free_slots[static_cast<std::size_t>(m.source)] = slots;
    impl_->total_slots += slots;
    ++hellos;
  }
  impl_->out.wait_all();
}

MpiPool::~MpiPool() {
  impl_->out.wait_all();
  impl_->session.release_workers();
}

int MpiPool::slots() const { return impl_->total_slots; }

std::unique_ptr<BatchEvaluator> MpiPool::evaluator(std::size_t env_index) {
  if (env_index >= impl_->n_env) throw std::out_of_range("MpiPool::evaluator: no such environment");
  return std::make_unique<MpiEvaluator>(*impl_, env_index);
}

void MpiPool::serve(const std::function<bool()>& finished) {
  std::exception_ptr error;
  Idle idle;
  while (!finished()) {
    bool busy = false;
    if (!error) {
      try {
        busy = impl_->pump();
      } catch (...) {
        error = std::current_exception();
        impl_->fail(error);
      }
    }
    if (busy) idle.reset(); else idle.wait();
  }
  if (error) std::rethrow_exception(error);
}

void MpiPool::drive(const std::function<void()>& work) {
  std::atomic<bool> done{false};
  std::exception_ptr error;
  std::thread t([&] {
    try {
      work();
    } catch (...) {
      error = std::current_exception();
    }
    done = true;
  });
  try {
    serve([&] { return done.load(); });
  } catch (...) {
    t.join();
    throw;
  }
  t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace tarsus::run
