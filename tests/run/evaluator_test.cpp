#include "tarsus/run/evaluator.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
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
// Scores each genome with the OpenMP team size its evaluation would get.
class OpenMpWidthObjective : public Objective {
 public:
  EvaluationRecord evaluate(const Genome&, const EvalContext&) const override {
    EvaluationRecord r;
    r.fitness = omp_get_max_threads();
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

// Evaluations side by side share the cores: with 2 evaluation threads on 2 cores each
// evaluation's OpenMP loops run on 1 thread (not 2 each: 4 threads on 2 cores), with 1
// evaluation thread on 4 cores on 4, and the caller's own setting is left as it was.
TEST(Evaluator, EvaluationsSideBySideShareTheCoresWithOpenMp) {
  const NoOmpNumThreads env;
  EXPECT_EQ(openmp_threads_per_evaluation(2, 2), 1);
  EXPECT_EQ(openmp_threads_per_evaluation(2, 8), 4);
  EXPECT_EQ(openmp_threads_per_evaluation(3, 2), 1);
  EXPECT_GE(openmp_threads_per_evaluation(1, 0), 1);  // the machine's cores
  const std::vector<Genome> g = genomes(6, 4);
  const ObjectiveFactory width = [] { return std::make_unique<OpenMpWidthObjective>(); };
  omp_set_num_threads(3);
  {
    Evaluator ev(width, 2, 2);
    EXPECT_EQ(ev.openmp_threads(), 1);
    for (const auto& r : ev.evaluate(requests(g))) EXPECT_EQ(r.fitness, 1.0);
  }
  {
    Evaluator ev(width, 1, 4);  // on the calling thread
    for (const auto& r : ev.evaluate(requests(g))) EXPECT_EQ(r.fitness, 4.0);
  }
  EXPECT_EQ(omp_get_max_threads(), 3);
  omp_set_num_threads(omp_get_num_procs());
}

// A user's OMP_NUM_THREADS is left alone.
TEST(Evaluator, OmpNumThreadsIsRespected) {
  const NoOmpNumThreads env;
  ::setenv("OMP_NUM_THREADS", "2", 1);
  EXPECT_EQ(openmp_threads_per_evaluation(2, 2), 0);
  Evaluator ev([] { return std::make_unique<OpenMpWidthObjective>(); }, 2, 2);
  EXPECT_EQ(ev.openmp_threads(), 0);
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
