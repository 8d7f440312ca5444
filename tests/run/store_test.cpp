#include "tarsus/run/store.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "tarsus/run/record_json.hpp"

namespace tarsus::run {
namespace {

std::string temp_db(const char* name) {
  const auto p = std::filesystem::temp_directory_path() / (std::string("tarsus_store_") + name + ".sqlite");
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(p.string() + suffix);
  return p.string();
}

evo::Individual make(std::int64_t birth, double fitness, bool ok) {
  evo::Individual i;
  Rng r(5, static_cast<std::uint64_t>(birth));
  i.genome = random_genome(r);
  i.birth = birth;
  i.generation = birth < 3 ? 0 : 1;
  i.index = static_cast<int>(birth % 3);
  i.parent_a = birth < 3 ? -1 : 0;
  i.parent_b = birth < 3 ? -1 : 1;
  i.operators = {"crossover[0,2)", "gauss:60"};
  i.record.status = ok ? EvalStatus::kOk : EvalStatus::kRejected;
  i.record.fitness = ok ? fitness : std::numeric_limits<double>::infinity();
  i.record.reject_kind = ok ? "" : "disconnected";
  i.record.voxel_count = 100 + static_cast<int>(birth);
  i.record.joints[1].peak_abs_nm = 0.1 + fitness;
  return i;
}

TEST(RecordJson, RoundTripExact) {
  EvaluationRecord r;
  r.fitness = 0.1 + 0.2;
  r.torque_mean_nm = 1.0 / 3.0;
  r.joints[2].saturated_fraction = 1e-300;
  r.time_sim_s = 5.0;  // timings are not part of the JSON
  const EvaluationRecord b = record_from_json(record_to_json(r));
  EXPECT_EQ(b.fitness, r.fitness);
  EXPECT_EQ(b.torque_mean_nm, r.torque_mean_nm);
  EXPECT_EQ(b.joints[2].saturated_fraction, r.joints[2].saturated_fraction);
  EXPECT_EQ(b.time_sim_s, 0.0);
  EvaluationRecord rej;
  rej.status = EvalStatus::kRejected;
  EXPECT_TRUE(std::isinf(record_from_json(record_to_json(rej)).fitness));
}

TEST(Store, WritesAndReloadsAGeneration) {
  const std::string path = temp_db("roundtrip");
  const RunKey key{"shape-target", 2};
  std::vector<evo::Individual> gen0 = {make(0, 3.0, true), make(1, 1.5, true), make(2, 0, false)};
  std::vector<evo::Individual> surv = {gen0[1], gen0[0], gen0[2]};
  {
    ExperimentStore s(path);
    s.begin_run(key, 42, 10);
    s.write_generation(key, 0, gen0, {false, false, true}, surv, evo::compute_stats(surv, 0), 0.5);
    EXPECT_EQ(s.meta("store_schema").value(), "1");
    Statement m = s.db().prepare("PRAGMA journal_mode");
    ASSERT_TRUE(m.step());
    EXPECT_EQ(m.column_text(0), "wal");
  }
  ExperimentStore s(path, false);
  EXPECT_EQ(s.last_generation(key).value(), 0);
  EXPECT_FALSE(s.last_generation({"soil", 2}).has_value());
  const auto pop = s.load_population(key, 0);
  ASSERT_EQ(pop.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(pop[i].genome, surv[i].genome);
    EXPECT_EQ(pop[i].birth, surv[i].birth);
    EXPECT_EQ(pop[i].operators, surv[i].operators);
    EXPECT_EQ(pop[i].record.status, surv[i].record.status);
    EXPECT_EQ(pop[i].record.fitness, surv[i].record.fitness);
    EXPECT_EQ(pop[i].record.joints[1].peak_abs_nm, surv[i].record.joints[1].peak_abs_nm);
  }
  EXPECT_EQ(pop[0].parent_a, -1);
  const auto all = s.load_individuals(key);
  ASSERT_EQ(all.size(), 3u);
  EXPECT_TRUE(all[2].from_cache);
  const auto stats = s.load_stats(key);
  ASSERT_EQ(stats.size(), 1u);
  EXPECT_EQ(stats[0].best, 1.5);
  EXPECT_EQ(stats[0].n_rejected, 1);
  EXPECT_EQ(s.runs().size(), 1u);
  EXPECT_EQ(s.run_status(key).value(), "running");
}

// The analysis commands read a store while the experiment writes it: a read-only
// connection sees each generation the writer commits, and cannot write itself.
// The evaluations' processor times are stored with them, stored and pending. A store
// written by an older build, without the column, reads them as 0 read-only and gains the
// column when opened read-write.
TEST(Store, KeepsTheProcessorTimesAndUpgradesAStoreWithoutThem) {
  const std::string path = temp_db("cpu");
  const RunKey key{"soil", 0};
  std::vector<evo::Individual> gen0 = {make(0, 3.0, true), make(1, 1.5, true), make(2, 2.0, true)};
  for (std::size_t i = 0; i < gen0.size(); ++i) gen0[i].record.time_cpu_s = 10.0 + static_cast<double>(i);
  {
    ExperimentStore s(path);
    s.begin_run(key, 42, 2);
    s.write_generation(key, 0, gen0, {}, gen0, evo::compute_stats(gen0, 0), 0.5);
    s.write_pending(key, 1, "{}", gen0[0].record);
    const auto all = s.load_individuals(key);
    ASSERT_EQ(all.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(all[i].individual.record.time_cpu_s, 10.0 + i);
    EXPECT_EQ(s.load_population(key, 0)[0].record.time_cpu_s, 10.0);
    EXPECT_EQ(s.load_pending(key, 1).at(0).second.time_cpu_s, 10.0);
    // As an older build left it: no such column.
    s.db().exec("ALTER TABLE individuals DROP COLUMN time_cpu_s; ALTER TABLE pending DROP COLUMN time_cpu_s;");
  }
  {
    ExperimentStore old(path, Database::ReadOnly{});
    EXPECT_FALSE(old.db().has_column("individuals", "time_cpu_s"));
    EXPECT_EQ(old.load_individuals(key).at(0).individual.record.time_cpu_s, 0.0);
    EXPECT_EQ(old.load_population(key, 0).at(0).record.time_cpu_s, 0.0);
    EXPECT_EQ(old.load_pending(key, 1).at(0).second.time_cpu_s, 0.0);
  }
  ExperimentStore upgraded(path);
  EXPECT_TRUE(upgraded.db().has_column("individuals", "time_cpu_s"));
  EXPECT_TRUE(upgraded.db().has_column("pending", "time_cpu_s"));
  EXPECT_EQ(upgraded.load_individuals(key).at(1).individual.record.time_cpu_s, 0.0);  // NULL: unknown
}

TEST(Store, ReadOnlyConnectionReadsBesideTheWriterAndWritesNothing) {
  const std::string path = temp_db("readonly");
  const RunKey key{"soil", 0};
  std::vector<evo::Individual> gen0 = {make(0, 3.0, true), make(1, 1.5, true), make(2, 2.0, true)};
  ExperimentStore writer(path);
  writer.begin_run(key, 42, 2);
  writer.write_generation(key, 0, gen0, {}, gen0, evo::compute_stats(gen0, 0), 0.5);
  ExperimentStore reader(path, Database::ReadOnly{});
  EXPECT_EQ(reader.last_generation(key).value(), 0);
  EXPECT_EQ(reader.load_population(key, 0).size(), 3u);
  std::vector<evo::Individual> gen1 = {make(3, 1.0, true), make(4, 1.2, true), make(5, 0, false)};
  for (auto& i : gen1) i.generation = 1;
  writer.write_generation(key, 1, gen1, {}, gen1, evo::compute_stats(gen1, 1), 0.5);
  EXPECT_EQ(reader.last_generation(key).value(), 1);
  EXPECT_EQ(reader.load_population(key, 1)[0].birth, 3);
  EXPECT_THROW(reader.set_meta("x", "y"), std::runtime_error);
  EXPECT_THROW(reader.finish_run(key), std::runtime_error);
  EXPECT_FALSE(writer.meta("x").has_value());
  EXPECT_EQ(writer.run_status(key).value(), "running");
}

TEST(Store, FailedTransactionLeavesNothing) {
  const std::string path = temp_db("atomic");
  ExperimentStore s(path);
  const RunKey key{"x", 0};
  std::vector<evo::Individual> g = {make(0, 1.0, true), make(0, 2.0, true)};  // duplicate birth
  EXPECT_THROW(s.write_generation(key, 0, g, {}, g, evo::compute_stats(g, 0), 0.0), std::runtime_error);
  EXPECT_FALSE(s.last_generation(key).has_value());
  Statement c = s.db().prepare("SELECT COUNT(*) FROM individuals");
  ASSERT_TRUE(c.step());
  EXPECT_EQ(c.column_int(0), 0);
}

// Readers (tarsus compare, a progress poll) may open a store while a run is creating it.
// Both connections then convert the new file to WAL and create the schema at once, and
// SQLite answers one of them SQLITE_BUSY without waiting (its deadlock avoidance skips the
// busy handler): seen in CI as "database is locked in: PRAGMA journal_mode=WAL" on an
// MPI run's rank 0. Opening must wait for the other connection instead of failing.
TEST(Store, ConnectionsOpeningANewStoreAtOnceAllSucceed) {
  const std::string path = temp_db("race");
  int failures = 0;
  std::string first_error;
  for (int round = 0; round < 40; ++round) {
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
    std::atomic<int> ready{0};
    std::atomic<int> failed{0};
    std::vector<std::thread> threads;
    std::vector<std::string> errors(4);
    for (int t = 0; t < 4; ++t)
      threads.emplace_back([&, t] {
        ++ready;
        while (ready.load() < 4) std::this_thread::yield();
        try {
          ExperimentStore s(path, true);
          s.set_meta("writer_" + std::to_string(t), "x");
        } catch (const std::exception& e) {
          ++failed;
          errors[static_cast<std::size_t>(t)] = e.what();
        }
      });
    for (auto& th : threads) th.join();
    failures += failed.load();
    for (const auto& e : errors)
      if (first_error.empty() && !e.empty()) first_error = e;
    ExperimentStore check(path, false);
    for (int t = 0; t < 4 && failed.load() == 0; ++t)
      EXPECT_TRUE(check.meta("writer_" + std::to_string(t)).has_value());
  }
  EXPECT_EQ(failures, 0) << first_error;
}

}  // namespace
}  // namespace tarsus::run
