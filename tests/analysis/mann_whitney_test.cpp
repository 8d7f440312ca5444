#include "tarsus/analysis/mann_whitney.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "tarsus/core/error.hpp"
#include "tarsus/core/rng.hpp"

namespace tarsus {
namespace {

// SciPy's docstring example (REFERENCES.md, Statistics).
const std::vector<double> kX{19, 22, 16, 29, 24};
const std::vector<double> kY{20, 11, 17, 12};

TEST(MannWhitney, ScipyDocstringExact) {
  const auto r = mann_whitney_u(kX, kY);
  EXPECT_DOUBLE_EQ(r.u, 17.0);
  EXPECT_EQ(r.method_used, MwuMethod::kExact);
  EXPECT_NEAR(r.p, 0.1111111111111111, 1e-15);
}

TEST(MannWhitney, ScipyDocstringAsymptotic) {
  const auto r = mann_whitney_u(kX, kY, Alternative::kTwoSided, MwuMethod::kAsymptotic);
  EXPECT_DOUBLE_EQ(r.u, 17.0);
  EXPECT_NEAR(r.p, 0.11134688653314041, 1e-14);
}

TEST(MannWhitney, ExactDistributionSumsToOneAndIsSymmetric) {
  for (int m = 1; m <= 8; ++m)
    for (int n = 1; n <= 8; ++n) {
      EXPECT_DOUBLE_EQ(mwu_exact_sf(0, m, n), 1.0);
      EXPECT_DOUBLE_EQ(mwu_exact_sf(m * n + 1, m, n), 0.0);
      // P(U ≥ k) = P(U ≤ mn − k) by symmetry: sf(k) + sf(mn − k + 1) = 1.
      for (int k = 0; k <= m * n; ++k)
        EXPECT_NEAR(mwu_exact_sf(k, m, n) + mwu_exact_sf(m * n - k + 1, m, n), 1.0, 1e-12);
    }
  // Smallest n: 1 vs 1, U ∈ {0, 1} equally likely.
  EXPECT_DOUBLE_EQ(mwu_exact_sf(1, 1, 1), 0.5);
}

TEST(MannWhitney, OneSidedAlternativesAddUp) {
  // For the exact, tie-free case: P(U1 ≥ u1) + P(U1 ≤ u1 − 1) = 1, and "less" uses U2.
  const auto g = mann_whitney_u(kX, kY, Alternative::kGreater);
  const auto l = mann_whitney_u(kX, kY, Alternative::kLess);
  EXPECT_NEAR(g.p, 7.0 / 126.0, 1e-15);  // 7 of C(9,4) = 126 arrangements have U ≥ 17
  EXPECT_GT(l.p, 0.9);
}

TEST(MannWhitney, TiesSwitchAutoToAsymptotic) {
  const auto r = mann_whitney_u({1, 2, 2, 3}, {2, 4, 5});
  EXPECT_TRUE(r.has_ties);
  EXPECT_EQ(r.method_used, MwuMethod::kAsymptotic);
  EXPECT_DOUBLE_EQ(r.u, 2.0);  // ranks 1, 3, 3, 5 → R1 = 12, U1 = 12 − 10 = 2
}

TEST(MannWhitney, AllEqualGivesPOne) {
  const auto r = mann_whitney_u({3, 3, 3}, {3, 3});
  EXPECT_DOUBLE_EQ(r.p, 1.0);
}

TEST(MannWhitney, RejectsEmptyAndNonFinite) {
  EXPECT_THROW(mann_whitney_u({}, {1.0}), InputError);
  EXPECT_THROW(mann_whitney_u({1.0, std::nan("")}, {1.0}), InputError);
}

// Compare with SciPy itself (Debian's python3-scipy) over random samples of several
// sizes, with and without ties, every alternative and method. Skipped when SciPy is not
// installed (scripts/install-deps.sh --test installs it).
TEST(MannWhitney, AgreesWithScipy) {
  if (std::system("/usr/bin/python3 -c 'import scipy.stats' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3-scipy not installed";
  Rng rng(2024);
  std::ostringstream script;
  script.precision(17);
  script << "import scipy.stats as s\n";
  struct Case { std::vector<double> x, y; Alternative a; MwuMethod m; };
  std::vector<Case> cases;
  const int sizes[][2] = {{3, 4}, {5, 5}, {8, 12}, {9, 9}, {10, 30}, {20, 7}};
  for (const auto& sz : sizes)
    for (int tie = 0; tie < 2; ++tie)
      for (int a = 0; a < 3; ++a)
        for (int m = 0; m < 3; ++m) {
          Case c;
          for (int i = 0; i < sz[0]; ++i)
            c.x.push_back(tie ? std::floor(rng.uniform(0, 6)) : rng.uniform(0, 10));
          for (int i = 0; i < sz[1]; ++i)
            c.y.push_back(tie ? std::floor(rng.uniform(1, 7)) : rng.uniform(1, 11));
          c.a = static_cast<Alternative>(a);
          c.m = static_cast<MwuMethod>(m);
          if (c.m == MwuMethod::kExact && tie) continue;  // SciPy's exact ignores ties
          cases.push_back(c);
        }
  for (const auto& c : cases) {
    script << "r = s.mannwhitneyu([";
    for (double v : c.x) script << v << ",";
    script << "], [";
    for (double v : c.y) script << v << ",";
    script << "], alternative='" << to_string(c.a) << "', method='" << to_string(c.m)
           << "')\nprint(repr(float(r.statistic)), repr(float(r.pvalue)))\n";
  }
  const std::string path = testing::TempDir() + "mwu_scipy.py";
  FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs(script.str().c_str(), f);
  std::fclose(f);
  FILE* pipe = popen(("/usr/bin/python3 " + path).c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  for (const auto& c : cases) {
    double su = 0, sp = 0;
    ASSERT_EQ(std::fscanf(pipe, "%lf %lf", &su, &sp), 2);
    const auto r = mann_whitney_u(c.x, c.y, c.a, c.m);
    EXPECT_DOUBLE_EQ(r.u, su);
    EXPECT_NEAR(r.p, sp, 1e-12 + 1e-10 * sp) << "n=" << c.x.size() << "," << c.y.size()
                                              << " alt=" << to_string(c.a)
                                              << " method=" << to_string(c.m);
  }
  pclose(pipe);
}

}  // namespace
}  // namespace tarsus
