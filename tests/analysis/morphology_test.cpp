#include "tarsus/analysis/morphology.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_runs.hpp"
#include "tarsus/analysis/voxel_similarity.hpp"

namespace {

namespace fs = std::filesystem;
using namespace tarsus::analysis;

TEST(Morphology, EnvAveragesWithinAndBetween) {
  // Legs: a0 a1 b0; matrix values chosen so every average is known.
  const Matrix m{{1, 0.8, 0.2}, {0.8, 1, 0.4}, {0.2, 0.4, 1}};
  const auto av = env_averages(m, {"a", "a", "b"}, {"a", "b"});
  EXPECT_EQ(av.cell[0][0].n, 1);  // one within-pair (a0, a1); self pairs excluded
  EXPECT_DOUBLE_EQ(av.cell[0][0].mean, 0.8);
  EXPECT_EQ(av.cell[0][1].n, 2);
  EXPECT_DOUBLE_EQ(av.cell[0][1].mean, 0.3);
  EXPECT_DOUBLE_EQ(av.cell[1][0].mean, 0.3);
  EXPECT_EQ(av.cell[1][1].n, 0);  // a single leg has no within-pair
  EXPECT_TRUE(std::isnan(av.cell[1][1].mean));
}

// Claim 4's permutation test on block matrices whose exact p is known.
TEST(Morphology, WithinBetweenPermutationTest) {
  auto block = [](const std::vector<std::string>& env, double within, double between) {
    Matrix m(env.size(), std::vector<double>(env.size(), 1.0));
    for (std::size_t i = 0; i < env.size(); ++i)
      for (std::size_t j = 0; j < env.size(); ++j)
        if (i != j) m[i][j] = env[i] == env[j] ? within : between;
    return m;
  };
  // 3 + 3 legs: of the C(6,3) = 20 labellings only the true one and its mirror reach the
  // observed statistic, so p = 2/20.
  const std::vector<std::string> two = {"a", "b", "a", "b", "a", "b"};
  const WithinBetweenTest t = within_between_test(block(two, 0.9, 0.2), two);
  EXPECT_DOUBLE_EQ(t.within, 0.9);
  EXPECT_DOUBLE_EQ(t.between, 0.2);
  EXPECT_EQ(t.permutations, 9999);
  EXPECT_NEAR(t.p, 0.1, 0.01);
  EXPECT_EQ(within_between_test(block(two, 0.9, 0.2), two).p, t.p);  // deterministic
  // 5 + 5 + 5 (the study's shape): 6 of 756 756 labellings, p at its floor 1/(1 + 9999).
  std::vector<std::string> three;
  for (int k = 0; k < 15; ++k) three.push_back(std::string(1, static_cast<char>('a' + k % 3)));
  EXPECT_DOUBLE_EQ(within_between_test(block(three, 0.8, 0.5), three).p, 1.0 / 10000.0);
  // Less alike within than between: no evidence for the claim.
  EXPECT_GT(within_between_test(block(three, 0.5, 0.8), three).p, 0.99);
  // Every pair alike: every shuffle ties, p = 1.
  EXPECT_DOUBLE_EQ(within_between_test(block(three, 0.7, 0.7), three).p, 1.0);
  // One environment: no between pairs, no test.
  const std::vector<std::string> one = {"a", "a", "a"};
  EXPECT_TRUE(std::isnan(within_between_test(block(one, 0.9, 0.2), one).p));
  EXPECT_NE(within_between_line(t).find("permutation p = 0.1"), std::string::npos) << within_between_line(t);
}

TEST(Morphology, TablesFromARun) {
  const fs::path dir = fs::temp_directory_path() / "tarsus_analysis_morphology";
  toy::write_toy_run(dir, {"a", "b"}, 3);
  const ExperimentData data = load_experiment({dir.string()});
  const Morphology m = analyse_morphology(data);
  ASSERT_EQ(m.labels.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(m.voxel_counts[i], data.repeats[i].best.record.voxel_count);
    EXPECT_DOUBLE_EQ(m.reeb[i][i], 1.0);
    for (std::size_t j = 0; j < 6; ++j) {
      EXPECT_DOUBLE_EQ(m.agreement_percent[i][j], m.agreement_percent[j][i]);
      EXPECT_DOUBLE_EQ(m.reeb[i][j], m.reeb[j][i]);
      EXPECT_GE(m.reeb[i][j], 0.0);
      EXPECT_LE(m.reeb[i][j], 1.0 + 1e-12);
    }
    EXPECT_FALSE(m.meshes[i].empty());
  }
  // Environment a evolves small legs, b big ones.
  EXPECT_LT(m.voxel_count_by_env[0].mean, m.voxel_count_by_env[1].mean);
  // Claim 3's test: a's counts against b's, as the Mann–Whitney of the two samples.
  ASSERT_EQ(m.voxel_count_tests.size(), 1u);
  std::vector<double> xa, xb;
  for (std::size_t i = 0; i < 6; ++i) (m.env_of[i] == "a" ? xa : xb).push_back(m.voxel_counts[i]);
  const tarsus::MannWhitneyResult want = tarsus::mann_whitney_u(xa, xb);
  EXPECT_EQ(m.voxel_count_tests[0].env_a, "a");
  EXPECT_DOUBLE_EQ(m.voxel_count_tests[0].result.u, want.u);
  EXPECT_DOUBLE_EQ(m.voxel_count_tests[0].result.p, want.p);
  EXPECT_DOUBLE_EQ(m.voxel_count_tests[0].result.u, 0.0);  // every a leg smaller than every b leg
  const auto j = to_json(m);
  EXPECT_EQ(j["reeb"]["averages"].size(), 3u);  // a-a, a-b, b-b
  EXPECT_EQ(j["agreement_percent"]["matrix"].size(), 6u);
  EXPECT_DOUBLE_EQ(j["voxel_count_tests"][0]["p"].get<double>(), want.p);
  const std::string text = to_text(m);
  EXPECT_NE(text.find("Reeb"), std::string::npos);
  EXPECT_NE(text.find("Mann-Whitney U of the voxel counts"), std::string::npos) << text;
  std::printf("%s", text.c_str());
}

}  // namespace
