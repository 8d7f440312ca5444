#include "tarsus/evo/operators.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace tarsus::evo {
namespace {

Genome centred_genome(int splines, int points) {
  Genome g;
  for (int s = 0; s < splines; ++s) {
    Spline sp;
    sp.thickness = 2;
    sp.curve = Bezier(std::vector<Vec3>(static_cast<std::size_t>(points), Vec3(8.0, 16.0, 8.0)));
    g.splines.push_back(sp);
  }
  return g;
}

// σ = 10 % of each coordinate's range: x, z range 16 → σ 1.6; y range 32 → σ 3.2.
TEST(MutateCoordinates, SigmaIsTenPercentOfRange) {
  const GenomeLimits lim;
  double sum[3] = {0, 0, 0}, sq[3] = {0, 0, 0};
  int n = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Genome g = centred_genome(5, 4);
    Rng rng(7, static_cast<std::uint64_t>(trial));
    EXPECT_EQ(mutate_coordinates(g, 0.1, 1.0, lim, rng), 60);
    for (const auto& s : g.splines)
      for (const auto& p : s.curve.control_points()) {
        const Vec3 d = p - Vec3(8.0, 16.0, 8.0);
        for (int a = 0; a < 3; ++a) {
          sum[a] += d[a];
          sq[a] += d[a] * d[a];
        }
        ++n;
      }
  }
  const double expected[3] = {1.6, 3.2, 1.6};
  for (int a = 0; a < 3; ++a) {
    const double mean = sum[a] / n;
    const double sd = std::sqrt(sq[a] / n - mean * mean);
    EXPECT_NEAR(mean, 0.0, 0.03 * expected[a]) << "axis " << a;
    EXPECT_NEAR(sd, expected[a], 0.02 * expected[a]) << "axis " << a;  // n = 40 000
  }
}

TEST(MutateCoordinates, ClampedToRange) {
  const GenomeLimits lim;
  Genome g = centred_genome(5, 8);
  for (auto& s : g.splines)
    for (auto& p : s.curve.control_points()) p = Vec3(0.0, 32.0, 16.0);
  Rng rng(3);
  for (int i = 0; i < 200; ++i) mutate_coordinates(g, 0.5, 1.0, lim, rng);
  EXPECT_NO_THROW(tarsus::validate(g, lim));
}

TEST(MutateCoordinates, ProbabilityPerCoordinate) {
  const GenomeLimits lim;
  Rng rng(11);
  long changed = 0;
  for (int i = 0; i < 1000; ++i) {
    Genome g = centred_genome(5, 4);
    changed += mutate_coordinates(g, 0.1, 0.25, lim, rng);
  }
  EXPECT_NEAR(changed / 60000.0, 0.25, 0.01);
}

TEST(Crossover, PointsWithinShorterParentAndCountsKept) {
  const GenomeLimits lim;
  Rng init(5);
  std::set<std::pair<int, int>> seen;
  for (int trial = 0; trial < 3000; ++trial) {
    Genome a = random_genome(init, lim), b = random_genome(init, lim);
    Rng rng(9, static_cast<std::uint64_t>(trial));
    const CrossoverResult r = two_point_crossover(a, b, rng);
    const int n_short = static_cast<int>(std::min(a.splines.size(), b.splines.size()));
    ASSERT_LE(0, r.point_a);
    ASSERT_LE(r.point_a, r.point_b);
    ASSERT_LE(r.point_b, n_short);
    ASSERT_EQ(r.first.splines.size(), a.splines.size());
    ASSERT_EQ(r.second.splines.size(), b.splines.size());
    for (int i = 0; i < static_cast<int>(a.splines.size()); ++i) {
      const bool inside = i >= r.point_a && i < r.point_b;
      EXPECT_EQ(r.first.splines[i], inside ? b.splines[i] : a.splines[i]);
    }
    for (int i = 0; i < static_cast<int>(b.splines.size()); ++i) {
      const bool inside = i >= r.point_a && i < r.point_b;
      EXPECT_EQ(r.second.splines[i], inside ? a.splines[i] : b.splines[i]);
    }
    EXPECT_NO_THROW(tarsus::validate(r.first, lim));
    EXPECT_NO_THROW(tarsus::validate(r.second, lim));
    if (n_short == 5) seen.insert({r.point_a, r.point_b});
  }
  EXPECT_EQ(seen.size(), 21u);  // every pair 0 ≤ a ≤ b ≤ 5 occurs
}

TEST(StructuralMutations, NoopAtLimits) {
  const GenomeLimits lim;
  Rng rng(1);
  for (int i = 0; i < 200; ++i) {
    Genome g = centred_genome(lim.min_splines, lim.min_control_points);
    const std::string op = mutate_spline_count(g, lim, rng);
    if (op == "spline-:noop") {
      EXPECT_EQ(static_cast<int>(g.splines.size()), lim.min_splines);
    } else {
      EXPECT_EQ(op, "spline+");
      EXPECT_EQ(static_cast<int>(g.splines.size()), lim.min_splines + 1);
    }
    Genome g2 = centred_genome(lim.min_splines, lim.min_control_points);
    const std::string pop = mutate_control_point(g2, lim, rng);
    EXPECT_TRUE(pop == "point+" || pop == "point-:noop") << pop;
    Genome h = centred_genome(lim.max_splines, lim.max_control_points);
    const std::string op2 = mutate_spline_count(h, lim, rng);
    EXPECT_TRUE(op2 == "spline-" || op2 == "spline+:noop") << op2;
    EXPECT_LE(static_cast<int>(h.splines.size()), lim.max_splines);
    Genome h2 = centred_genome(lim.max_splines, lim.max_control_points);
    const std::string pop2 = mutate_control_point(h2, lim, rng);
    EXPECT_TRUE(pop2 == "point-" || pop2 == "point+:noop") << pop2;
  }
}

TEST(StructuralMutations, AddRemoveHalfEach) {
  const GenomeLimits lim;
  Rng rng(2);
  int add = 0, n = 20000;
  for (int i = 0; i < n; ++i) {
    Genome g = centred_genome(7, 5);
    const std::string op = mutate_spline_count(g, lim, rng);
    add += op == "spline+";
    Genome h = centred_genome(7, 5);
    const std::string pop = mutate_control_point(h, lim, rng);
    add += pop == "point+";
  }
  EXPECT_NEAR(add / (2.0 * n), 0.5, 0.01);
}

TEST(StructuralMutations, ThicknessUniformInLimits) {
  const GenomeLimits lim;
  Rng rng(4);
  int counts[4] = {0, 0, 0, 0};
  for (int i = 0; i < 30000; ++i) {
    Genome g = centred_genome(1, 3);
    mutate_thickness(g, lim, rng);
    ASSERT_GE(g.splines[0].thickness, 1);
    ASSERT_LE(g.splines[0].thickness, 3);
    ++counts[g.splines[0].thickness];
  }
  for (int t = 1; t <= 3; ++t) EXPECT_NEAR(counts[t] / 30000.0, 1.0 / 3.0, 0.01);
}

TEST(StructuralMutations, RandomSequencesStayWithinLimits) {
  const GenomeLimits lim;
  Rng rng(8);
  Genome g = random_genome(rng, lim);
  for (int i = 0; i < 5000; ++i) {
    switch (rng.uniform_int(0, 3)) {
      case 0: mutate_thickness(g, lim, rng); break;
      case 1: mutate_control_point(g, lim, rng); break;
      case 2: mutate_spline_count(g, lim, rng); break;
      default: mutate_coordinates(g, 0.1, 1.0, lim, rng);
    }
    ASSERT_NO_THROW(tarsus::validate(g, lim)) << "step " << i;
  }
}

TEST(EnforceSplineCount, RepairsOutOfRange) {
  const GenomeLimits lim;
  Rng rng(1);
  Genome big = centred_genome(12, 3), small = centred_genome(2, 3);
  EXPECT_TRUE(enforce_spline_count(big, lim, rng));
  EXPECT_TRUE(enforce_spline_count(small, lim, rng));
  EXPECT_EQ(static_cast<int>(big.splines.size()), lim.max_splines);
  EXPECT_EQ(static_cast<int>(small.splines.size()), lim.min_splines);
  EXPECT_NO_THROW(tarsus::validate(small, lim));
  Genome ok = centred_genome(6, 3);
  EXPECT_FALSE(enforce_spline_count(ok, lim, rng));
}

}  // namespace
}  // namespace tarsus::evo
