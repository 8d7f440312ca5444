#include "tarsus/evo/selection.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace tarsus::evo {
namespace {

Individual make(std::int64_t birth, double fitness, bool ok = true) {
  Individual i;
  i.birth = birth;
  i.record.fitness = fitness;
  i.record.status = ok ? EvalStatus::kOk : EvalStatus::kRejected;
  i.record.voxel_count = static_cast<int>(birth);
  return i;
}

TEST(Ranking, ValidBeforeRejectedThenFitnessThenBirth) {
  std::vector<Individual> v = {make(0, 5.0), make(1, 1.0, false), make(2, 3.0), make(3, 3.0),
                               make(4, NAN), make(5, 0.5, false), make(6, 2.0)};
  rank(v);
  const std::int64_t order[] = {6, 2, 3, 0, 1, 4, 5};
  for (std::size_t i = 0; i < v.size(); ++i) EXPECT_EQ(v[i].birth, order[i]) << i;
}

TEST(Survivors, MuPlusLambdaWithTieBreak) {
  std::vector<Individual> parents = {make(0, 2.0), make(1, 4.0)};
  std::vector<Individual> kids = {make(2, 2.0), make(3, 1.0), make(4, 9.0, false)};
  auto s = select_survivors(parents, kids, 2);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].birth, 3);
  EXPECT_EQ(s[1].birth, 0);  // ties with birth 2, older wins
}

// Tournament of 4 with replacement from 20 ranked members: P(best wins) = 1 − (19/20)^4.
TEST(Tournament, WinnerDistribution) {
  std::vector<Individual> pool;
  for (int i = 0; i < 20; ++i) pool.push_back(make(i, static_cast<double>(i)));
  Rng rng(5);
  const int n = 40000;
  int best = 0, worst = 0;
  for (int t = 0; t < n; ++t) {
    const auto w = tournament(pool, 4, rng);
    best += w == 0;
    worst += w == 19;
  }
  EXPECT_NEAR(best / static_cast<double>(n), 1.0 - std::pow(0.95, 4), 0.006);
  EXPECT_NEAR(worst / static_cast<double>(n), std::pow(0.05, 4), 0.001);
}

TEST(Stats, OverValidMembers) {
  std::vector<Individual> v = {make(0, 1.0), make(1, 3.0), make(2, 7.0, false)};
  const GenerationStats s = compute_stats(v, 4);
  EXPECT_EQ(s.generation, 4);
  EXPECT_EQ(s.n_valid, 2);
  EXPECT_EQ(s.n_rejected, 1);
  EXPECT_DOUBLE_EQ(s.best, 1.0);
  EXPECT_DOUBLE_EQ(s.worst, 3.0);
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  EXPECT_DOUBLE_EQ(s.stddev, 1.0);
  EXPECT_EQ(s.best_birth, 0);
  EXPECT_DOUBLE_EQ(s.mean_voxels, 0.5);
  EXPECT_TRUE(std::isnan(compute_stats({make(0, 1.0, false)}, 0).best));
}

}  // namespace
}  // namespace tarsus::evo
