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
