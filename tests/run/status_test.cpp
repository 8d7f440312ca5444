#include "tarsus/run/status.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tarsus/core/error.hpp"
#include "tarsus/core/rng.hpp"
#include "tarsus/genome/genome_json.hpp"
#include "tarsus/genome/genome.hpp"
#include "tarsus/run/record_json.hpp"
#include "run_dir_util.hpp"

namespace tarsus::run {
namespace {

RunConfig small_config() {
  RunConfig c;
  c.environments = {"soil", "gravel"};
  c.repeats = 2;
  c.threads = 2;
  c.ga.population = 3;
  c.ga.children = 3;
  c.ga.tournament_size = 2;
  c.ga.generations = 2;
  c.legs = "none";
  return c;
}

RunDirectory fresh_dir(const std::string& name, const RunConfig& c) {
  return testing::fresh_run_dir("status", name, c);
}

std::vector<evo::Individual> batch(int generation, std::int64_t first_birth) {
  std::vector<evo::Individual> v;
  for (int k = 0; k < 3; ++k) {
    evo::Individual i;
    Rng r(9, static_cast<std::uint64_t>(first_birth + k));
    i.genome = random_genome(r);
    i.birth = first_birth + k;
    i.generation = generation;
    i.index = k;
    i.record.status = EvalStatus::kOk;
    i.record.fitness = 2.0 + k - 0.5 * generation;
    v.push_back(i);
  }
  return v;
}

// Stores generation g of a run: 3 individuals in wall_s seconds.
void store_generation(ExperimentStore& s, const RunKey& k, int g, double wall_s) {
  const auto b = batch(g, 3 * g);
  s.write_generation(k, g, b, std::vector<bool>(3, false), b, evo::compute_stats(b, g), wall_s);
}

// Stores n evaluations of generation g before the generation, each taking eval_s seconds
// (0: untimed, as in stores written before pending evaluations kept their times).
void store_pending(ExperimentStore& s, const RunKey& k, int g, int n, double eval_s = 0.0) {
  for (auto i : batch(g, 100 + 3 * g))
    if (n-- > 0) {
      i.record.time_shape_s = 0.1 * eval_s;
      i.record.time_fea_s = 0.2 * eval_s;
      i.record.time_sim_s = 0.7 * eval_s;
      s.write_pending(k, g, genome_to_json(i.genome, -1), i.record);
    }
}

// Every run is listed in the experiment's order, with its state, generation and stored
// evaluations; each environment's time per evaluation is its generations' wall time per
// individual, and the time left is known once every environment has stored a generation.
TEST(Status, ReportsEachRunAndEstimatesTheTimeLeft) {
  const RunConfig c = small_config();
  const RunDirectory dir = fresh_dir("estimate", c);
  {
    ExperimentStore s(dir.store_path().string());
    s.set_meta("kind", "experiment");
    const RunKey s0{"soil", 0}, s1{"soil", 1}, g0{"gravel", 0};
    s.begin_run(s0, 1, 2);
    for (int g = 0; g <= 2; ++g) store_generation(s, s0, g, 6.0);
    s.finish_run(s0);
    s.begin_run(s1, 2, 2);
    store_generation(s, s1, 0, 6.0);
    store_pending(s, s1, 1, 1);
    s.begin_run(g0, 1, 2);
    store_pending(s, g0, 0, 2);
  }
  ExperimentProgress p = experiment_progress(dir, "RUN_DIR", 8);
  EXPECT_TRUE(p.experiment);
  ASSERT_EQ(p.runs.size(), 4u);
  EXPECT_EQ(p.runs[0].key, (RunKey{"soil", 0}));
  EXPECT_EQ(p.runs[0].state, "done");
  EXPECT_EQ(p.runs[0].generation, 2);
  EXPECT_EQ(p.runs[0].evaluations, 9);
  EXPECT_EQ(p.runs[0].planned, 9);
  ASSERT_TRUE(p.runs[0].best);
  EXPECT_DOUBLE_EQ(*p.runs[0].best, 1.0);
  EXPECT_EQ(p.runs[1].state, "started");
  EXPECT_EQ(p.runs[1].generation, 0);
  EXPECT_EQ(p.runs[1].evaluations, 3);
  EXPECT_EQ(p.runs[1].pending, 1);
  EXPECT_EQ(p.runs[2].key, (RunKey{"gravel", 0}));
  EXPECT_EQ(p.runs[2].state, "started");
  EXPECT_EQ(p.runs[2].generation, -1);
  EXPECT_EQ(p.runs[2].pending, 2);
  EXPECT_EQ(p.runs[3].state, "waiting");
  EXPECT_EQ(p.runs_at_once, 2);  // [run] threads = 2
  ASSERT_EQ(p.environments.size(), 2u);
  EXPECT_EQ(p.environments[0].env, "soil");
  ASSERT_TRUE(p.environments[0].wall_per_evaluation_s);
  EXPECT_DOUBLE_EQ(*p.environments[0].wall_per_evaluation_s, 2.0);  // 24 s / 12
  ASSERT_TRUE(p.runs[1].remaining_s);
  EXPECT_DOUBLE_EQ(*p.runs[1].remaining_s, 10.0);  // (9 − 3 − 1) × 2 s
  EXPECT_FALSE(p.environments[1].wall_per_evaluation_s);
  EXPECT_FALSE(p.remaining_s);  // gravel has no generation yet
  EXPECT_EQ(p.evaluations, 12);
  EXPECT_EQ(p.pending, 3);
  EXPECT_EQ(p.planned, 36);
  const std::string text = to_text(p, "RUN");
  EXPECT_NE(text.find("gravel r1        waiting"), std::string::npos) << text;
  EXPECT_NE(text.find("soil r1          started  0/2         3+1/9"), std::string::npos) << text;
  // gravel's two pending evaluations are untimed here (time 0), so no estimate from them
  EXPECT_NE(text.find("no estimate before its first generation (its evaluations so far carry "
                      "no times)"),
            std::string::npos) << text;
  EXPECT_NE(text.find("15 of 36 evaluations"), std::string::npos) << text;
  EXPECT_DOUBLE_EQ(p.remaining_measured_s, 10.0 / 2);  // soil r1's 10 s, 2 runs at a time
  EXPECT_NE(text.find("more than ~5s (environments without an estimate not counted)"),
            std::string::npos) << text;

  {
    ExperimentStore s(dir.store_path().string());
    store_generation(s, {"gravel", 0}, 0, 30.0);  // clears its pending: 10 s per evaluation
  }
  p = experiment_progress(dir, "RUN_DIR", 8);
  ASSERT_TRUE(p.environments[1].wall_per_evaluation_s);
  EXPECT_DOUBLE_EQ(*p.environments[1].wall_per_evaluation_s, 10.0);
  ASSERT_TRUE(p.environments[1].remaining_s);
  EXPECT_DOUBLE_EQ(*p.environments[1].remaining_s, 60.0 + 90.0);  // r0: 6 left, r1: 9
  ASSERT_TRUE(p.remaining_s);
  EXPECT_DOUBLE_EQ(*p.remaining_s, (10.0 + 150.0) / 2);
  EXPECT_NE(to_text(p, "RUN").find("~1m20s left at 2 runs at a time"), std::string::npos) << to_text(p, "RUN");
  EXPECT_NE(to_text(p, "RUN").find("time the machine gave to other work"), std::string::npos) << to_text(p, "RUN");
}

// Where evaluations carry their processor time, the estimate uses it: a generation whose
// wall time other work stretched does not stretch the estimate. Below kMinProcessorTimes
// evaluations with one, the wall time is used as before.
TEST(Status, ProcessorTimesGiveTheEstimateWhereEnoughEvaluationsCarryOne) {
  RunConfig c = small_config();
  c.environments = {"soil"};
  c.threads = 1;
  c.ga.generations = 10;
  const RunDirectory dir = fresh_dir("cpu", c);
  const RunKey k{"soil", 0};
  auto stored = [&](int first, int end, double cpu_s) {
    ExperimentStore s(dir.store_path().string());
    s.set_meta("kind", "experiment");
    if (!s.run_status(k)) s.begin_run(k, 1, 10);
    for (int g = first; g < end; ++g) {
      auto b = batch(g, 3 * g);
      for (auto& i : b) i.record.time_cpu_s = cpu_s;
      // 3 evaluations of cpu_s each, in 30 s of wall time: the machine was busy elsewhere
      s.write_generation(k, g, b, std::vector<bool>(3, false), b, evo::compute_stats(b, g), 30.0);
    }
  };
  stored(0, 3, 4.0);  // 9 evaluations with a processor time: not enough
  ExperimentProgress p = experiment_progress(dir, "RUN_DIR", 1);
  ASSERT_EQ(p.environments.size(), 1u);
  EXPECT_EQ(p.environments[0].cpu_from, 9);
  EXPECT_FALSE(p.environments[0].cpu_per_evaluation_s);
  ASSERT_TRUE(p.runs[0].remaining_s);
  EXPECT_DOUBLE_EQ(*p.runs[0].remaining_s, (33 - 9) * 10.0);  // wall: 90 s / 9
  stored(3, 4, 4.0);  // 12
  p = experiment_progress(dir, "RUN_DIR", 1);
  EXPECT_EQ(p.environments[0].cpu_from, 12);
  ASSERT_TRUE(p.environments[0].cpu_per_evaluation_s);
  EXPECT_DOUBLE_EQ(*p.environments[0].cpu_per_evaluation_s, 4.0);
  ASSERT_TRUE(p.environments[0].wall_per_evaluation_s);
  EXPECT_DOUBLE_EQ(*p.environments[0].wall_per_evaluation_s, 10.0);
  ASSERT_TRUE(p.runs[0].remaining_s);
  EXPECT_DOUBLE_EQ(*p.runs[0].remaining_s, (33 - 12) * 4.0);
  const std::string text = to_text(p, "RUN");
  EXPECT_NE(text.find("4.0 s cpu"), std::string::npos) << text;
  EXPECT_NE(text.find("cpu soil: from the processor time of its 12 computed evaluations that carry one; the wall "
                      "time of its stored generations gives 10.0 s"),
            std::string::npos)
      << text;

  // A store an older build began: the timed evaluations are the latest few, not most of
  // them, so the wall figure stays.
  RunConfig c2 = c;
  const RunDirectory old = fresh_dir("cpu_old", c2);
  {
    ExperimentStore s(old.store_path().string());
    s.set_meta("kind", "experiment");
    s.begin_run(k, 1, 10);
    for (int g = 0; g < 8; ++g) {
      auto b = batch(g, 3 * g);
      for (auto& i : b) i.record.time_cpu_s = g < 4 ? 0.0 : 4.0;  // 12 timed of 24
      s.write_generation(k, g, b, std::vector<bool>(3, false), b, evo::compute_stats(b, g), 30.0);
    }
    store_pending(s, k, 8, 1, 10.0);  // one more untimed (processor time 0): 12 of 25
  }
  p = experiment_progress(old, "RUN_DIR", 1);
  EXPECT_EQ(p.environments[0].cpu_from, 12);
  EXPECT_FALSE(p.environments[0].cpu_per_evaluation_s);
  ASSERT_TRUE(p.runs[0].remaining_s);
  EXPECT_DOUBLE_EQ(*p.runs[0].remaining_s, (33 - 24 - 1) * 10.0);
}

// Before an environment's first generation is stored, its time per evaluation is the
// mean time of the evaluations it has stored so far, marked as provisional.
TEST(Status, PendingEvaluationsEstimateAnEnvironmentBeforeItsFirstGeneration) {
  const RunConfig c = small_config();
  const RunDirectory dir = fresh_dir("provisional", c);
  {
    ExperimentStore s(dir.store_path().string());
    s.set_meta("kind", "experiment");
    for (int r = 0; r < 2; ++r) {
      s.begin_run({"soil", r}, 1, 2);
      for (int g = 0; g <= 2; ++g) store_generation(s, {"soil", r}, g, 3.0);
      s.finish_run({"soil", r});
    }
    s.begin_run({"gravel", 0}, 1, 2);
    store_pending(s, {"gravel", 0}, 0, 1, 40.0);
    s.begin_run({"gravel", 1}, 2, 2);
    store_pending(s, {"gravel", 1}, 0, 2, 55.0);
  }
  const ExperimentProgress p = experiment_progress(dir, "RUN_DIR", 8);
  ASSERT_EQ(p.environments.size(), 2u);
  EXPECT_FALSE(p.environments[0].provisional);
  const EnvironmentProgress& g = p.environments[1];
  ASSERT_TRUE(g.wall_per_evaluation_s);
  EXPECT_NEAR(*g.wall_per_evaluation_s, (40.0 + 2 * 55.0) / 3, 1e-9);
  EXPECT_TRUE(g.provisional);
  EXPECT_EQ(g.provisional_from, 3);
  ASSERT_TRUE(g.remaining_s);
  EXPECT_NEAR(*g.remaining_s, (8 + 7) * 50.0, 1e-9);  // r0: 9 − 1 left, r1: 9 − 2
  ASSERT_TRUE(p.remaining_s);
  EXPECT_NEAR(*p.remaining_s, 750.0 / 2, 1e-9);
  const std::string text = to_text(p, "RUN");
  EXPECT_NE(text.find("gravel           3/18              50.0 s*"), std::string::npos) << text;
  EXPECT_NE(text.find("* gravel: the mean of its 3 evaluations stored so far (wall time, slowed by whatever else "
                      "runs), no generation of it stored yet"),
            std::string::npos) << text;

  // With 8 threads for its 4 runs, a run has 2 evaluations in flight: each costs it half.
  RunConfig wide = c;
  wide.threads = 8;
  const RunDirectory dir8 = fresh_dir("provisional8", wide);
  std::filesystem::copy_file(dir.store_path(), dir8.store_path(),
                             std::filesystem::copy_options::overwrite_existing);
  const ExperimentProgress p8 = experiment_progress(dir8, "RUN_DIR", 8);
  EXPECT_EQ(p8.runs_at_once, 4);
  ASSERT_TRUE(p8.environments[1].wall_per_evaluation_s);
  EXPECT_NEAR(*p8.environments[1].wall_per_evaluation_s, 25.0, 1e-9);
}

// A store written before pending evaluations kept their times: opened read-write it
// gains the columns (the old rows untimed), and status reads it either way.
TEST(Status, AStoreWithoutPendingTimesIsReadAndUpgraded) {
  const RunConfig c = small_config();
  const RunDirectory dir = fresh_dir("oldpending", c);
  const auto b = batch(0, 100);
  {
    ExperimentStore s(dir.store_path().string());
    s.begin_run({"soil", 0}, 1, 2);
    s.db().exec(  // the table as it was
        "DROP TABLE pending;"
        "CREATE TABLE pending(env TEXT NOT NULL, repeat INTEGER NOT NULL, generation INTEGER NOT NULL, "
        "genome TEXT NOT NULL, record TEXT NOT NULL, PRIMARY KEY(env, repeat, generation, genome));");
    s.db().prepare("INSERT INTO pending VALUES('soil', 0, 0, ?, ?)")
        .bind(1, genome_to_json(b[0].genome, -1)).bind(2, record_to_json(b[0].record)).run();
  }
  const auto read_only = experiment_progress(dir, "RUN_DIR", 8);
  EXPECT_EQ(read_only.environments[0].pending, 1);
  EXPECT_FALSE(read_only.environments[0].wall_per_evaluation_s);
  EXPECT_NE(to_text(read_only, "RUN").find("no estimate before its first generation (its "
                                           "evaluations so far carry no times)"),
            std::string::npos)
      << to_text(read_only, "RUN");
  {
    ExperimentStore s(dir.store_path().string());
    const auto old = s.load_pending({"soil", 0}, 0);
    ASSERT_EQ(old.size(), 1u);
    EXPECT_EQ(old[0].second.fitness, b[0].record.fitness);
    EXPECT_EQ(old[0].second.time_sim_s, 0.0);
    ExperimentStore again(dir.store_path().string());  // the columns are added once
    store_pending(again, {"soil", 0}, 0, 2, 10.0);  // b[0] again, now timed, and b[1]
    const auto timed = again.load_pending({"soil", 0}, 0);
    ASSERT_EQ(timed.size(), 2u);
    for (const auto& [genome, record] : timed) EXPECT_NEAR(record.time_sim_s, 7.0, 1e-12);
  }
  const auto p = experiment_progress(dir, "RUN_DIR", 8);
  ASSERT_TRUE(p.environments[0].wall_per_evaluation_s);
  EXPECT_FALSE(p.experiment);  // one soil run: an evolve run, its 2 threads 2 evaluations at once
  EXPECT_NEAR(*p.environments[0].wall_per_evaluation_s, 10.0 / 2, 1e-9);
}

// An environment with nothing stored has no estimate yet, and the time left is a bound.
TEST(Status, AnEnvironmentWithNothingStoredHasNoEstimateYet) {
  const RunConfig c = small_config();
  const RunDirectory dir = fresh_dir("nothing", c);
  {
    ExperimentStore s(dir.store_path().string());
    s.set_meta("kind", "experiment");
    s.begin_run({"soil", 0}, 1, 2);
    store_generation(s, {"soil", 0}, 0, 6.0);
  }
  const ExperimentProgress p = experiment_progress(dir, "RUN_DIR", 2);
  ASSERT_EQ(p.environments.size(), 2u);
  EXPECT_EQ(p.environments[1].evaluations + p.environments[1].pending, 0);
  const std::string text = to_text(p, "RUN");
  EXPECT_NE(text.find("gravel           0/18              -               no estimate before "
                      "its first evaluation"),
            std::string::npos) << text;
  EXPECT_FALSE(p.remaining_s);
  {  // its first evaluation: an estimate from that one, marked
    ExperimentStore s(dir.store_path().string());
    s.begin_run({"gravel", 0}, 1, 2);
    store_pending(s, {"gravel", 0}, 0, 1, 30.0);
  }
  const std::string one = to_text(experiment_progress(dir, "RUN_DIR", 2), "RUN");
  EXPECT_NE(one.find("* gravel: the time of its one evaluation stored so far (wall time"),
            std::string::npos) << one;
}

// A finished experiment is complete, with nothing left; an evolve run lists its one run.
TEST(Status, AFinishedExperimentAndAnEvolveRun) {
  RunConfig c;
  c.environments = {"curve-a"};
  c.repeats = 2;
  c.ga.population = 4;
  c.ga.children = 4;
  c.ga.generations = 2;
  c.legs = "none";
  const RunDirectory dir = fresh_dir("finished", c);
  run_experiment(c, dir, testing::curve_executor(2));
  const ExperimentProgress p = experiment_progress(dir, "RUN_DIR", 2);
  EXPECT_TRUE(p.experiment);
  ASSERT_EQ(p.runs.size(), 2u);
  for (const auto& r : p.runs) {
    EXPECT_EQ(r.state, "done");
    EXPECT_EQ(r.evaluations, 12);
  }
  ASSERT_TRUE(p.remaining_s);
  EXPECT_EQ(*p.remaining_s, 0.0);
  EXPECT_NE(to_text(p, "RUN").find("24 of 24 evaluations (100 %); complete"), std::string::npos)
      << to_text(p, "RUN");

  RunConfig e = c;
  e.env = "curve-a";
  const RunDirectory one = fresh_dir("evolve", e);
  {
    ExperimentStore s(one.store_path().string());
    s.set_meta("kind", "evolve");
    s.begin_run({"curve-a", 0}, 1, 2);
  }
  const ExperimentProgress q = experiment_progress(one, "RUN_DIR", 2);
  EXPECT_FALSE(q.experiment);
  ASSERT_EQ(q.runs.size(), 1u);
  EXPECT_EQ(q.runs[0].state, "started");
  EXPECT_EQ(q.runs_at_once, 1);
}

TEST(Status, AFolderWithoutAStoreIsRefused) {
  const auto root = std::filesystem::temp_directory_path() / "tarsus_status_none";
  std::filesystem::create_directories(root);
  EXPECT_THROW(experiment_progress(RunDirectory{root}, "RUN_DIR"), InputError);
}

}  // namespace
}  // namespace tarsus::run
