#include "tarsus/run/experiment.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "run_dir_util.hpp"
#include "test_objectives.hpp"

namespace tarsus::run {
namespace {

RunConfig small_config() {
  RunConfig c;
  c.environments = {"curve-a", "curve-b"};
  c.repeats = 2;
  c.ga.population = 6;
  c.ga.children = 6;
  c.ga.generations = 3;
  c.legs = "none";
  return c;
}

RunDirectory fresh_dir(const std::string& name, const RunConfig& c) {
  return testing::fresh_run_dir("experiment", name, c);
}

using testing::curve_executor;

TEST(Experiment, ReportsEveryGenerationOfEveryRunOnceInOrderAndOneAtATime) {
  const RunConfig c = small_config();
  const RunDirectory dir = fresh_dir("progress", c);
  std::map<std::string, std::vector<int>> seen;
  std::atomic<int> inside{0};
  std::atomic<bool> overlapped{false};
  const RunGenerationFn on_generation = [&](const RunKey& k, const GenerationReport& r, int total) {
    if (inside.fetch_add(1) != 0) overlapped = true;
    EXPECT_EQ(total, 3);
    seen[k.env + "/" + std::to_string(k.repeat)].push_back(r.stats.generation);
    --inside;
  };
  const auto runs = run_experiment(c, dir, curve_executor(3), {}, on_generation);
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_FALSE(overlapped.load());
  ASSERT_EQ(seen.size(), 4u);
  for (const auto& [key, gens] : seen) EXPECT_EQ(gens, (std::vector<int>{0, 1, 2, 3})) << key;
  for (const auto& s : runs) {
    EXPECT_FALSE(s.skipped);
    EXPECT_EQ(s.generations, 3);
    EXPECT_EQ(s.seed, c.seed + static_cast<std::uint64_t>(s.key.repeat));
  }
  // Run again: every run is done, nothing is evaluated or reported, the results stand.
  int calls = 0;
  const auto again = run_experiment(c, dir, curve_executor(2), {},
                                    [&](const RunKey&, const GenerationReport&, int) { ++calls; });
  EXPECT_EQ(calls, 0);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    EXPECT_TRUE(again[i].skipped);
    EXPECT_EQ(again[i].best, runs[i].best);
  }
}

TEST(Experiment, EachEnvironmentRunsItsOwnNumberOfGenerations) {
  RunConfig c = small_config();
  c.env_generations = {{"curve-b", 1}};  // curve-a keeps ga.generations = 3
  const RunDirectory dir = fresh_dir("per_env_generations", c);
  std::map<std::string, std::vector<int>> seen;
  const RunGenerationFn on_generation = [&](const RunKey& k, const GenerationReport& r, int total) {
    EXPECT_EQ(total, k.env == "curve-b" ? 1 : 3) << k.env;
    seen[k.env + "/" + std::to_string(k.repeat)].push_back(r.stats.generation);
  };
  const auto runs = run_experiment(c, dir, curve_executor(2), {}, on_generation);
  for (const auto& s : runs) EXPECT_EQ(s.generations, s.key.env == "curve-b" ? 1 : 3) << s.key.env;
  EXPECT_EQ(seen["curve-a/1"], (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(seen["curve-b/1"], (std::vector<int>{0, 1}));
  // The store records each run's own target (compare's "unfinished" reads it).
  ExperimentStore store(dir.store_path().string());
  EXPECT_EQ(store.run_status({"curve-b", 0}), std::optional<std::string>("done"));
}

TEST(Experiment, ResultsDoNotDependOnHowManyRunsGoAtOnce) {
  const RunConfig c = small_config();
  const auto one = run_experiment(c, fresh_dir("one", c), curve_executor(1));
  const auto four = run_experiment(c, fresh_dir("four", c), curve_executor(4));
  ASSERT_EQ(one.size(), four.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].key, four[i].key);
    EXPECT_EQ(one[i].best, four[i].best);
  }
  // Repeats differ (each its own seed): the experiment is not one run copied.
  EXPECT_NE(one[0].best, one[1].best);
}

}  // namespace
}  // namespace tarsus::run
