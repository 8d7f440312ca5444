#include "tarsus/run/evaluator.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "test_objectives.hpp"

namespace tarsus::run {
namespace {

std::vector<Genome> genomes(int n, std::uint64_t seed) {
  std::vector<Genome> v;
  for (int i = 0; i < n; ++i) {
    Rng r(seed, static_cast<std::uint64_t>(i));
    v.push_back(random_genome(r));
  }
  return v;
}

std::vector<EvalRequest> requests(const std::vector<Genome>& g) {
  std::vector<EvalRequest> r;
  for (std::size_t i = 0; i < g.size(); ++i) r.push_back({&g[i], {1, 0, 1, static_cast<int>(i)}});
  return r;
}

TEST(Evaluator, ExceptionsAndNonFiniteBecomeRejections) {
  Evaluator ev([] { return std::make_unique<testing::ThrowingObjective>(); }, 2);
  std::vector<Genome> g;
  for (int n : {5, 6, 7}) {
    Genome x;
    x.splines.resize(static_cast<std::size_t>(n));
    g.push_back(x);
  }
  const auto out = ev.evaluate(requests(g));
  EXPECT_TRUE(out[0].ok());
  EXPECT_FALSE(out[1].ok());
  EXPECT_EQ(out[1].reject_kind, "exception");
  EXPECT_EQ(out[1].reject_reason, "boom: even spline count");
  EXPECT_TRUE(std::isinf(out[1].fitness));
  EXPECT_EQ(out[2].reject_kind, "non_finite");
}

// Busy for about `busy_s` of processor time, then asleep for `sleep_s`.
class BusyThenSleepingObjective : public Objective {
 public:
  BusyThenSleepingObjective(double busy_s, double sleep_s) : busy_s_(busy_s), sleep_s_(sleep_s) {}
  EvaluationRecord evaluate(const Genome&, const EvalContext&) const override {
    timespec t0{}, t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t0);
    volatile double x = 0.0;
    do {
      for (int i = 0; i < 10000; ++i) x = x + 1e-9 * i;
      clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    } while (static_cast<double>(t.tv_sec - t0.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec - t0.tv_nsec) <
             busy_s_);
    std::this_thread::sleep_for(std::chrono::duration<double>(sleep_s_));
    EvaluationRecord r;
    r.fitness = 1.0;
    return r;
  }
  bool thread_safe() const override { return true; }

 private:
  double busy_s_, sleep_s_;
};

// Each record carries the processor time of the thread that evaluated it: the busy part
// counts, the time spent waiting (asleep here; descheduled for other work on a busy
// machine) does not. Margins are wide: this checks which clock, not how fast.
TEST(Evaluator, RecordsCarryTheEvaluationsProcessorTime) {
  const Genome g = genomes(1, 4)[0];
  for (int threads : {1, 2}) {
    Evaluator ev([] { return std::make_unique<BusyThenSleepingObjective>(0.15, 0.4); }, threads);
    const auto out = ev.evaluate({{&g, {1, 0, 1, 0}}, {&g, {1, 0, 1, 1}}});
    for (const auto& r : out) {
      EXPECT_GE(r.time_cpu_s, 0.15) << threads;
      EXPECT_LT(r.time_cpu_s, 0.15 + 0.3) << threads;  // not the 0.4 s asleep
    }
  }
}

TEST(Evaluator, SameResultsWhateverTheThreadCount) {
  const auto g = genomes(37, 3);
  auto make = [] { return std::make_unique<testing::CurveObjective>(); };
  Evaluator one(make, 1), two(make, 2), five(make, 5);
  EXPECT_EQ(five.threads(), 5);
  const auto a = one.evaluate(requests(g));
  for (int rep = 0; rep < 3; ++rep) {
    const auto b = two.evaluate(requests(g));
    const auto c = five.evaluate(requests(g));
    for (std::size_t i = 0; i < g.size(); ++i) {
      EXPECT_EQ(a[i].fitness, b[i].fitness);
      EXPECT_EQ(a[i].fitness, c[i].fitness);
      EXPECT_EQ(a[i].status, c[i].status);
    }
  }
  EXPECT_TRUE(two.evaluate({}).empty());
}

// A failing on_done (the caller could not store a record) fails the batch: it is
// rethrown, and the workers start no more evaluations, whose results would be thrown away.
TEST(Evaluator, AFailingOnDoneStopsTheBatch) {
  const auto g = genomes(40, 4);
  std::atomic<int> calls{0};
  Evaluator two([&] { return std::make_unique<testing::CurveObjective>(&calls); }, 2);
  int done = 0;
  EXPECT_THROW(two.evaluate(requests(g),
                            [&](std::size_t, const EvaluationRecord&) {
                              if (++done == 1) throw std::runtime_error("cannot store");
                            }),
               std::runtime_error);
  EXPECT_EQ(done, 1);
  EXPECT_LE(calls.load(), 3);  // the failed one, the one beside it, and at most one more
  // The evaluator is still usable.
  EXPECT_EQ(two.evaluate(requests(g)).size(), g.size());
}

// Each worker gets its own instance, and an instance is only ever used by one thread.
class ThreadCheckingObjective : public Objective {
 public:
  ThreadCheckingObjective(std::mutex& m, std::set<const void*>& instances) : m_(m), inst_(instances) {}
  EvaluationRecord evaluate(const Genome&, const EvalContext&) const override {
    std::lock_guard<std::mutex> lock(m_);
    if (owner_ == std::thread::id()) owner_ = std::this_thread::get_id();
    if (owner_ != std::this_thread::get_id()) shared_ = true;
    inst_.insert(this);
    EvaluationRecord r;
    r.fitness = 1.0;
    if (shared_) r.status = EvalStatus::kRejected;
    return r;
  }

 private:
  std::mutex& m_;
  std::set<const void*>& inst_;
  mutable std::thread::id owner_;
  mutable bool shared_ = false;
};

TEST(Evaluator, OneObjectivePerWorker) {
  std::mutex m;
  std::set<const void*> instances;
  int made = 0;
  Evaluator ev([&] {
    ++made;
    return std::make_unique<ThreadCheckingObjective>(m, instances);
  }, 3);
  EXPECT_EQ(made, 3);
  const auto g = genomes(300, 1);
  for (const auto& r : ev.evaluate(requests(g))) EXPECT_TRUE(r.ok());
  EXPECT_LE(instances.size(), 3u);
}

#ifdef _OPENMP
// The threads a parallel loop inside an evaluation on this thread gets, as the solvers
// ask for them.
int loop_width() {
  int width = 0;
#pragma omp parallel num_threads(core::omp_team_size())
  {
#pragma omp single
    width = omp_get_num_threads();
  }
  return width;
}

// Scores each genome with the threads its evaluation's parallel loops get.
class OpenMpWidthObjective : public Objective {
 public:
  EvaluationRecord evaluate(const Genome&, const EvalContext&) const override {
    EvaluationRecord r;
    r.fitness = loop_width();
    return r;
  }
};

// OMP_NUM_THREADS unset for the test's lifetime, restored after.
class NoOmpNumThreads {
 public:
  NoOmpNumThreads() {
    if (const char* v = std::getenv("OMP_NUM_THREADS")) saved_ = v;
    ::unsetenv("OMP_NUM_THREADS");
  }
  ~NoOmpNumThreads() {
    if (saved_) ::setenv("OMP_NUM_THREADS", saved_->c_str(), 1);
  }

 private:
  std::optional<std::string> saved_;
};

// Waits (up to 20 s) for pred; false on time-out.
template <class Pred>
bool wait_for(Pred pred) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!pred()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

// Individual 0 measures its loops' width while individual 1 runs beside it, and again
// after individual 1 has finished; fitness = 10·first + second. Individual 1 measures
// once, after individual 0's first measurement.
class TwoPhaseWidthObjective : public Objective {
 public:
  TwoPhaseWidthObjective(const core::CoreShare* share, std::atomic<bool>* first_done)
      : share_(share), first_done_(first_done) {}
  EvaluationRecord evaluate(const Genome&, const EvalContext& c) const override {
    EvaluationRecord r;
    if (c.individual == 0) {
      if (!wait_for([&] { return share_->running() == 2; })) return r;
      const int first = loop_width();
      first_done_->store(true);
      if (!wait_for([&] { return share_->running() == 1; })) return r;
      r.fitness = 10 * first + loop_width();
    } else {
      if (!wait_for([&] { return first_done_->load(); })) return r;
      r.fitness = loop_width();
    }
    return r;
  }

 private:
  const core::CoreShare* share_;
  std::atomic<bool>* first_done_;
};

// Evaluations side by side share the cores: with 2 evaluation threads on 2 cores each
// evaluation's OpenMP loops run on 1 thread (not 2 each: 4 threads on 2 cores), a lone
// evaluation on 4 cores on 4, and the calling thread's own OpenMP setting is untouched.
TEST(Evaluator, EvaluationsSideBySideShareTheCoresWithOpenMp) {
  const NoOmpNumThreads env;
  const std::vector<Genome> g = genomes(6, 4);
  const ObjectiveFactory width = [] { return std::make_unique<OpenMpWidthObjective>(); };
  omp_set_num_threads(3);
  {
    Evaluator ev(width, 1, 4);  // on the calling thread
    ASSERT_NE(ev.core_share(), nullptr);
    for (const auto& r : ev.evaluate(requests(g))) EXPECT_EQ(r.fitness, 4.0);
  }
  EXPECT_EQ(omp_get_max_threads(), 3);
  EXPECT_EQ(loop_width(), 3);  // outside any evaluation: OpenMP's own setting
  omp_set_num_threads(omp_get_num_procs());
}

// While two evaluations run on 2 cores their loops get one thread each; when one
// finishes and nothing is left to start, the other's next loops get both cores (the
// last stride of a generation, the last run of an experiment). Two evaluators sharing
// one CoreShare (an experiment's runs) count together.
TEST(Evaluator, TheLastEvaluationRunningGetsTheFreedCores) {
  const NoOmpNumThreads env;
  std::vector<Genome> g = genomes(2, 5);
  {
    auto share = core::make_core_share(2);
    std::atomic<bool> first_done{false};
    Evaluator ev([&] { return std::make_unique<TwoPhaseWidthObjective>(share.get(), &first_done); },
                 2, share);
    const auto out = ev.evaluate(requests(g));
    EXPECT_EQ(out[0].fitness, 12.0);  // 1 beside the other, then 2 alone
    EXPECT_EQ(out[1].fitness, 1.0);
    EXPECT_EQ(share->running(), 0);
  }
  {
    // The same across two evaluators on one share, each with one thread.
    auto share = core::make_core_share(2);
    std::atomic<bool> first_done{false};
    const ObjectiveFactory f = [&] {
      return std::make_unique<TwoPhaseWidthObjective>(share.get(), &first_done);
    };
    Evaluator a(f, 1, share), b(f, 1, share);
    std::vector<EvalRequest> ra = {{&g[0], {1, 0, 1, 0}}}, rb = {{&g[1], {1, 0, 1, 1}}};
    std::vector<EvaluationRecord> oa, ob;
    std::thread ta([&] { oa = a.evaluate(ra); }), tb([&] { ob = b.evaluate(rb); });
    ta.join();
    tb.join();
    EXPECT_EQ(oa[0].fitness, 12.0);
    EXPECT_EQ(ob[0].fitness, 1.0);
  }
}

// A user's OMP_NUM_THREADS is left alone: no share, OpenMP's own teams.
TEST(Evaluator, OmpNumThreadsIsRespected) {
  const NoOmpNumThreads env;
  ::setenv("OMP_NUM_THREADS", "2", 1);
  Evaluator ev([] { return std::make_unique<OpenMpWidthObjective>(); }, 2, 2);
  EXPECT_EQ(ev.core_share(), nullptr);
  ::unsetenv("OMP_NUM_THREADS");
}
#endif

TEST(EvalCache, IdenticalGenomesEvaluatedOnce) {
  std::atomic<int> calls{0};
  Evaluator ev([&] { return std::make_unique<testing::CurveObjective>(&calls); }, 2);
  auto g = genomes(4, 9);
  g.push_back(g[1]);
  g.push_back(g[1]);
  EvalCache cache;
  std::vector<const Genome*> ptr;
  std::vector<EvalContext> ctx;
  for (std::size_t i = 0; i < g.size(); ++i) {
    ptr.push_back(&g[i]);
    ctx.push_back({1, 0, 1, static_cast<int>(i)});
  }
  auto r = evaluate_cached(ev, cache, ptr, ctx);
  EXPECT_EQ(calls.load(), 4);
  EXPECT_EQ(r.evaluated, 4);
  EXPECT_EQ(r.cache_hits, 2);
  EXPECT_FALSE(r.from_cache[1]);
  EXPECT_TRUE(r.from_cache[4]);
  EXPECT_EQ(r.records[4].fitness, r.records[1].fitness);
  auto again = evaluate_cached(ev, cache, ptr, ctx);
  EXPECT_EQ(calls.load(), 4);
  EXPECT_EQ(again.cache_hits, 6);
}

}  // namespace
}  // namespace tarsus::run
