#include "tarsus/run/runner.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <stdexcept>

#include "store_dump.hpp"
#include "tarsus/run/shape_target_objective.hpp"
#include "test_objectives.hpp"

namespace tarsus::run {
namespace {

std::string temp_db(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / ("tarsus_runner_" + name + ".sqlite");
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(p.string() + suffix);
  return p.string();
}

RunSpec spec(int generations) {
  RunSpec s;
  s.key = {"curve", 0};
  s.seed = 1234;
  s.ga.generations = generations;
  return s;
}

ObjectiveFactory curve() {
  return [] { return std::make_unique<testing::CurveObjective>(); };
}

std::string run_to_dump(const std::string& name, int threads, const RunSpec& sp,
                        const ObjectiveFactory& f) {
  ExperimentStore store(temp_db(name));
  Evaluator ev(f, threads);
  run_evolution(sp, store, ev);
  return testing::dump_results(store);
}

TEST(Runner, SameSeedSameStoredResultsWithOneAndTwoThreads) {
  const std::string one = run_to_dump("t1", 1, spec(8), curve());
  const std::string two = run_to_dump("t2", 2, spec(8), curve());
  EXPECT_GT(one.size(), 10000u);
  EXPECT_EQ(one, two);
  RunSpec other = spec(8);
  other.seed = 99;
  EXPECT_NE(run_to_dump("t3", 2, other, curve()), one);
}

TEST(Runner, ShapeTargetDeterministicAcrossThreads) {
  auto f = [] { return std::make_unique<ShapeTargetObjective>(); };
  RunSpec s = spec(3);
  s.key.env = "shape-target";
  EXPECT_EQ(run_to_dump("s1", 1, s, f), run_to_dump("s2", 2, s, f));
}

TEST(Runner, ResumeAfterStopEqualsUninterrupted) {
  const std::string full = run_to_dump("full", 2, spec(10), curve());
  const std::string path = temp_db("resume");
  {
    ExperimentStore store(path);
    Evaluator ev(curve(), 2);
    RunSpec s = spec(10);
    s.stop_after_generation = 4;
    const RunResult r = run_evolution(s, store, ev);
    EXPECT_FALSE(r.resumed);
    EXPECT_EQ(r.generations.size(), 5u);
    EXPECT_EQ(store.run_status(s.key).value(), "running");
  }
  ExperimentStore store(path);
  Evaluator ev(curve(), 1);
  const RunResult r = run_evolution(spec(10), store, ev);
  EXPECT_TRUE(r.resumed);
  EXPECT_EQ(r.first_generation_run, 5);
  EXPECT_EQ(r.generations.size(), 11u);
  EXPECT_EQ(testing::dump_results(store), full);
}

// Evaluates one request at a time and dies (an exception out of the run, like a kill)
// after `budget` evaluations, reporting each finished one as the thread pool does.
class DyingEvaluator : public BatchEvaluator {
 public:
  DyingEvaluator(const ObjectiveFactory& f, int budget) : inner_(f, 1), budget_(budget) {}
  int threads() const override { return 1; }
  std::vector<EvaluationRecord> evaluate(const std::vector<EvalRequest>& batch,
                                         const RecordDoneFn& on_done = {}) override {
    std::vector<EvaluationRecord> out;
    for (std::size_t i = 0; i < batch.size(); ++i) {
      if (budget_-- == 0) throw std::runtime_error("killed");
      out.push_back(inner_.evaluate({batch[i]}).front());
      if (on_done) on_done(i, out.back());
    }
    return out;
  }

 private:
  Evaluator inner_;
  int budget_;
};

TEST(Runner, AKillInsideAGenerationLosesNoFinishedEvaluation) {
  std::atomic<int> full_calls{0};
  const ObjectiveFactory counted_full = [&] { return std::make_unique<testing::CurveObjective>(&full_calls); };
  const std::string full = run_to_dump("kill_full", 1, spec(6), counted_full);
  const std::string path = temp_db("kill");
  const int before_kill = 47;  // generation 0 (20) and 1, then part of generation 2
  {
    ExperimentStore store(path);
    DyingEvaluator dying(curve(), before_kill);
    EXPECT_THROW(run_evolution(spec(6), store, dying), std::runtime_error);
    ASSERT_LT(store.last_generation({"curve", 0}).value_or(-1), 6);
  }
  std::atomic<int> calls{0};
  ExperimentStore store(path);
  Evaluator ev([&] { return std::make_unique<testing::CurveObjective>(&calls); }, 2);
  int computed = 0, resumed = 0;
  run_evolution(spec(6), store, ev, [&](const GenerationReport& r, int) {
    computed += r.evaluations - r.resumed_evaluations;
    resumed += r.resumed_evaluations;
  });
  // Nothing evaluated before the kill is evaluated again, and the stored run (records,
  // cache flags, per-generation counts) is the uninterrupted one.
  EXPECT_EQ(calls.load(), full_calls.load() - before_kill);
  // The reports tell the evaluations taken back (computed before the kill) from the new ones.
  EXPECT_EQ(computed, calls.load());
  EXPECT_GT(resumed, 0);
  EXPECT_EQ(testing::dump_results(store), full);
  Statement s = store.db().prepare("SELECT COUNT(*) FROM pending");
  ASSERT_TRUE(s.step());
  EXPECT_EQ(s.column_int(0), 0);  // cleared as each generation is stored
}

TEST(Runner, ImprovesAndKeepsBestMonotone) {
  ExperimentStore store(temp_db("mono"));
  Evaluator ev(curve(), 2);
  const RunResult r = run_evolution(spec(15), store, ev);
  for (std::size_t g = 1; g < r.generations.size(); ++g)
    EXPECT_LE(r.generations[g].best, r.generations[g - 1].best);  // (μ+λ) is elitist
  EXPECT_LT(r.generations.back().best, r.generations.front().best);
  EXPECT_EQ(r.best.record.fitness, r.generations.back().best);
}

TEST(Runner, ThrowingObjectiveNeverCrashesTheRun) {
  ExperimentStore store(temp_db("throw"));
  Evaluator ev([] { return std::make_unique<testing::ThrowingObjective>(); }, 2);
  const RunResult r = run_evolution(spec(3), store, ev);
  EXPECT_EQ(r.generations.size(), 4u);
  Statement s = store.db().prepare(
      "SELECT COUNT(*) FROM individuals WHERE status = 'rejected' AND reject_kind = 'exception' "
      "AND reject_reason = 'boom: even spline count'");
  ASSERT_TRUE(s.step());
  EXPECT_GT(s.column_int(0), 0);
}

}  // namespace
}  // namespace tarsus::run
