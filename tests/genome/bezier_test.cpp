#include "tarsus/genome/bezier.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "tarsus/core/rng.hpp"

namespace tarsus {
namespace {

Bezier random_curve(Rng& rng, int n_points) {
  std::vector<Vec3> p(static_cast<std::size_t>(n_points));
  for (auto& v : p) v = Vec3(rng.uniform(0, 16), rng.uniform(0, 32), rng.uniform(0, 16));
  return Bezier(std::move(p));
}

TEST(Bezier, DegreeIsPointsMinusOne) {
  EXPECT_EQ(Bezier({Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(2, 0, 0)}).degree(), 2);
  EXPECT_EQ(Bezier(std::vector<Vec3>(8, Vec3::Zero())).degree(), 7);
}

TEST(Bezier, EndpointsInterpolate) {
  Rng rng(11);
  for (int n = 2; n <= 8; ++n)
    for (int trial = 0; trial < 20; ++trial) {
      const Bezier b = random_curve(rng, n);
      EXPECT_EQ(b.evaluate(0.0), b.control_points().front());
      EXPECT_NEAR((b.evaluate(1.0) - b.control_points().back()).norm(), 0.0, 1e-12);
    }
}

TEST(Bezier, Degree2MatchesClosedForm) {
  // B(t) = (1-t)^2 P0 + 2t(1-t) P1 + t^2 P2 (Bernstein form).
  Rng rng(12);
  for (int trial = 0; trial < 50; ++trial) {
    const Bezier b = random_curve(rng, 3);
    const auto& p = b.control_points();
    for (double t = 0.0; t <= 1.0; t += 0.0625) {
      const Vec3 expect = (1 - t) * (1 - t) * p[0] + 2 * t * (1 - t) * p[1] + t * t * p[2];
      EXPECT_NEAR((b.evaluate(t) - expect).norm(), 0.0, 1e-12) << "t=" << t;
      // B'(t) = 2(1-t)(P1-P0) + 2t(P2-P1).
      const Vec3 dexpect = 2 * (1 - t) * (p[1] - p[0]) + 2 * t * (p[2] - p[1]);
      EXPECT_NEAR((b.derivative(t) - dexpect).norm(), 0.0, 1e-12) << "t=" << t;
    }
  }
}

TEST(Bezier, StraightLineIsLinearInT) {
  // Evenly spaced collinear control points give B(t) = P0 + t (Pn - P0) for any degree.
  for (int n = 2; n <= 8; ++n) {
    std::vector<Vec3> p;
    for (int i = 0; i < n; ++i) p.push_back(Vec3(1, 2, 3) + (i / double(n - 1)) * Vec3(4, 8, -2));
    const Bezier b(p);
    for (double t = 0; t <= 1.0; t += 0.125) {
      EXPECT_NEAR((b.evaluate(t) - (Vec3(1, 2, 3) + t * Vec3(4, 8, -2))).norm(), 0.0, 1e-12);
      EXPECT_NEAR((b.derivative(t) - Vec3(4, 8, -2)).norm(), 0.0, 1e-11);
    }
  }
}

TEST(Bezier, DerivativeMatchesFiniteDifference) {
  Rng rng(13);
  const double h = 1e-6;
  for (int n = 2; n <= 8; ++n)
    for (int trial = 0; trial < 10; ++trial) {
      const Bezier b = random_curve(rng, n);
      for (double t = 0.05; t < 0.96; t += 0.1) {
        const Vec3 fd = (b.evaluate(t + h) - b.evaluate(t - h)) / (2 * h);
        const double scale = std::max(1.0, b.derivative(t).norm());
        EXPECT_NEAR((b.derivative(t) - fd).norm() / scale, 0.0, 1e-6) << "n=" << n << " t=" << t;
      }
    }
}

TEST(Bezier, SpeedBoundCoversSampledSpeed) {
  Rng rng(14);
  for (int n = 2; n <= 8; ++n)
    for (int trial = 0; trial < 50; ++trial) {
      const Bezier b = random_curve(rng, n);
      const double bound = b.speed_bound();
      double max_speed = 0;
      for (int i = 0; i <= 200; ++i) max_speed = std::max(max_speed, b.derivative(i / 200.0).norm());
      EXPECT_GE(bound * (1 + 1e-12), max_speed);
    }
}

TEST(Bezier, DegenerateCurves) {
  const Bezier point({Vec3(3, 4, 5)});
  EXPECT_EQ(point.evaluate(0.7), Vec3(3, 4, 5));
  EXPECT_EQ(point.derivative(0.7), Vec3::Zero());
  EXPECT_EQ(point.speed_bound(), 0.0);
  const Bezier empty;
  EXPECT_EQ(empty.evaluate(0.5), Vec3::Zero());
  EXPECT_EQ(empty.speed_bound(), 0.0);
}

}  // namespace
}  // namespace tarsus
