#include "tarsus/analysis/compare.hpp"

#include <gtest/gtest.h>

#include "test_runs.hpp"

namespace {

namespace fs = std::filesystem;
using namespace tarsus::analysis;

TEST(Compare, CurvesConvergenceAndTests) {
  const fs::path dir = fs::temp_directory_path() / "tarsus_analysis_compare";
  toy::write_toy_run(dir, {"a", "b"}, 4, 5);
  const ExperimentData data = load_experiment({dir.string()});
  const auto curves = fitness_curves(data);
  ASSERT_EQ(curves.size(), 2u);
  for (const auto& c : curves) {
    ASSERT_EQ(c.generation.size(), 6u);
    for (std::size_t g = 0; g < c.generation.size(); ++g) {
      EXPECT_EQ(c.best[g].n, 4);
      EXPECT_LE(c.best[g].mean, c.mean[g].mean);
      EXPECT_LE(c.mean[g].mean, c.worst[g].mean);
      if (g > 0) {
        EXPECT_LE(c.best[g].mean, c.best[g - 1].mean);  // (μ+λ) never loses the best
      }
    }
    std::vector<double> mb;
    for (const auto& b : c.best) mb.push_back(b.mean);
    EXPECT_EQ(c.convergence_generation, c.generation[convergence_index(mb)]);
    EXPECT_EQ(c.repeat_convergence.size(), 4u);
  }
  const auto tests = final_fitness_tests(data);
  ASSERT_EQ(tests.size(), 3u);  // best, mean, worst for the one pair (a, b)
  EXPECT_EQ(tests[0].metric, "best");
  // a's final best (voxel counts, ~hundreds) vs b's (10000 − counts): fully separated.
  EXPECT_LT(tests[0].result.p, 0.05);

  int calls = 0;
  ObjectiveLookup lookup = [&calls](const std::string& env, const std::string&, const std::string&) {
    return tarsus::run::ObjectiveFactory([&calls, env] { return std::make_unique<toy::ToyObjective>(env, &calls); });
  };
  const Comparison c = compare(data, lookup, 1);
  const auto j = to_json(c);
  EXPECT_EQ(j["fitness"].size(), 2u);
  EXPECT_EQ(j["final_fitness_tests"].size(), 3u);
  EXPECT_EQ(j["cross"]["cells"].size(), 4u);
  EXPECT_TRUE(j["morphology"].contains("reeb"));
  const std::string text = to_text(c);
  EXPECT_NE(text.find("converged"), std::string::npos);
  EXPECT_NE(text.find("Cross-evaluation"), std::string::npos);
}

}  // namespace
