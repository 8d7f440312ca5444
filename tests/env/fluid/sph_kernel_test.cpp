// Kernel properties checked generically over every kernel type (STYLE 9).
#include "tarsus/env/fluid/sph_kernel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace tarsus::fluid {
namespace {

template <typename K>
class KernelTest : public ::testing::Test {};
using Kernels = ::testing::Types<CubicSplineKernel, WendlandC2Kernel>;
TYPED_TEST_SUITE(KernelTest, Kernels);

TYPED_TEST(KernelTest, NormalisedOverItsSupport) {
  for (double h : {0.01, 0.037}) {
    const TypeParam k(h);
    // Radial quadrature ∫ 4π r² W(r) dr (midpoint, 20 000 shells).
    const int n = 20000;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
      const double r = (i + 0.5) * h / n;
      sum += 4.0 * M_PI * r * r * k.W(r) * h / n;
    }
    EXPECT_NEAR(sum, 1.0, 1e-6);
    // A lattice sum Σ V W(x_j) also gives ≈ 1 for a fine lattice.
    const double d = h / 12.0;
    double lat = 0.0;
    for (int a = -13; a <= 13; ++a)
      for (int b = -13; b <= 13; ++b)
        for (int c = -13; c <= 13; ++c)
          lat += d * d * d * k.W(d * std::sqrt(double(a * a + b * b + c * c)));
    EXPECT_NEAR(lat, 1.0, 2e-3);
  }
}

TYPED_TEST(KernelTest, PositiveDecreasingCompact) {
  const TypeParam k(0.01);
  double prev = k.W(0.0);
  EXPECT_GT(prev, 0.0);
  EXPECT_DOUBLE_EQ(prev, k.W0());
  for (int i = 1; i <= 1000; ++i) {
    const double w = k.W(0.01 * i / 1000.0);
    EXPECT_GE(w, 0.0);
    EXPECT_LE(w, prev + 1e-12);
    prev = w;
  }
  EXPECT_EQ(k.W(0.0100001), 0.0);
  EXPECT_EQ(k.grad_factor(0.0100001), 0.0);
}

TYPED_TEST(KernelTest, GradientMatchesFiniteDifference) {
  const TypeParam k(0.01);
  for (int i = 1; i < 100; ++i) {
    const double r = 0.01 * i / 100.0, e = 1e-8;
    const double dwdr = (k.W(r + e) - k.W(r - e)) / (2 * e);
    EXPECT_NEAR(k.grad_factor(r) * r, dwdr, 1e-5 * std::abs(k.W0()) / 0.01 + 1e-6);
  }
}

// The branch-free W and ∇W/r of the neighbour sweep (find_neighbours) give the same bits as
// W and grad_factor: the solver's results must not change with it. Includes r = 0 (the
// particle itself), the seam at H/2, H and beyond, and r that are not exact multiples.
TEST(CubicSplineKernel, BranchFreeValuesAreBitIdentical) {
  const CubicSplineKernel k(0.01);
  std::vector<double> rs = {0.0, 1e-15, 0.005, std::nextafter(0.005, 0.0), std::nextafter(0.005, 1.0),
                            0.01, std::nextafter(0.01, 0.0), 0.0100001, 0.02};
  for (int i = 0; i < 2000; ++i) rs.push_back(1.05e-2 * std::sqrt(i / 2000.0));
  for (const double r : rs) {
    double w = -1, g = -1;
    k.w_and_grad(r, w, g);
    EXPECT_EQ(w, k.W(r)) << r;
    EXPECT_EQ(g, k.grad_factor(r)) << r;
  }
}

}  // namespace
}  // namespace tarsus::fluid
