#include "tarsus/genome/genome.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>

#include "tarsus/core/error.hpp"

namespace tarsus {
namespace {

void expect_within(const Genome& g, const GenomeLimits& lim) {
  ASSERT_GE(static_cast<int>(g.splines.size()), lim.min_splines);
  ASSERT_LE(static_cast<int>(g.splines.size()), lim.max_splines);
  for (const Spline& s : g.splines) {
    EXPECT_GE(s.thickness, lim.min_thickness);
    EXPECT_LE(s.thickness, lim.max_thickness);
    const int m = static_cast<int>(s.curve.control_points().size());
    EXPECT_GE(m, lim.min_control_points);
    EXPECT_LE(m, lim.max_control_points);
    for (const Vec3& p : s.curve.control_points())
      for (int a = 0; a < 3; ++a) {
        EXPECT_GE(p[a], 0.0);
        EXPECT_LE(p[a], lim.coordinate_max(a));
      }
  }
}

TEST(RandomGenome, WithinLimitsForManySeeds) {
  const GenomeLimits lim;
  for (std::uint64_t seed = 0; seed < 2000; ++seed) {
    Rng rng(seed);
    const Genome g = random_genome(rng, lim);
    expect_within(g, lim);
    EXPECT_NO_THROW(validate(g, lim)) << "seed " << seed;
  }
}

TEST(RandomGenome, RespectsCustomLimits) {
  GenomeLimits lim;
  lim.min_splines = 2;
  lim.max_splines = 3;
  lim.min_control_points = 4;
  lim.max_control_points = 4;
  lim.max_thickness = 1;
  lim.x_max = 1.0;
  lim.y_max = 2.0;
  lim.z_max = 3.0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    Rng rng(seed);
    const Genome g = random_genome(rng, lim);
    expect_within(g, lim);
    EXPECT_NO_THROW(validate(g, lim));
  }
}

TEST(RandomGenome, DistributionCoversAllCountsAndRanges) {
  const GenomeLimits lim;
  std::map<int, int> splines, points, thickness;
  double lo[3] = {1e9, 1e9, 1e9}, hi[3] = {-1, -1, -1}, sum[3] = {0, 0, 0};
  long n_coords = 0;
  const int n_genomes = 3000;
  for (int seed = 0; seed < n_genomes; ++seed) {
    Rng rng(static_cast<std::uint64_t>(seed), 77);
    const Genome g = random_genome(rng, lim);
    ++splines[static_cast<int>(g.splines.size())];
    for (const Spline& s : g.splines) {
      ++thickness[s.thickness];
      ++points[static_cast<int>(s.curve.control_points().size())];
      for (const Vec3& p : s.curve.control_points()) {
        for (int a = 0; a < 3; ++a) {
          lo[a] = std::min(lo[a], p[a]);
          hi[a] = std::max(hi[a], p[a]);
          sum[a] += p[a];
        }
        ++n_coords;
      }
    }
  }
  // Each spline count 5..10 should get about 1/6 of the genomes (500 of 3000).
  ASSERT_EQ(splines.size(), 6u);
  for (int n = 5; n <= 10; ++n) {
    EXPECT_GT(splines[n], 400) << n;
    EXPECT_LT(splines[n], 600) << n;
  }
  ASSERT_EQ(points.size(), 6u);
  EXPECT_EQ(points.begin()->first, 3);
  EXPECT_EQ(points.rbegin()->first, 8);
  ASSERT_EQ(thickness.size(), 3u);
  EXPECT_EQ(thickness.begin()->first, 1);
  EXPECT_EQ(thickness.rbegin()->first, 3);
  // Uniform coordinates: the sample fills the range and its mean is the midpoint.
  for (int a = 0; a < 3; ++a) {
    const double m = lim.coordinate_max(a);
    EXPECT_LT(lo[a], 0.01 * m);
    EXPECT_GT(hi[a], 0.99 * m);
    EXPECT_NEAR(sum[a] / static_cast<double>(n_coords), m / 2, 0.01 * m);
  }
}

TEST(RandomGenome, DeterministicForASeed) {
  for (std::uint64_t seed : {0ULL, 1ULL, 42ULL, 123456789ULL}) {
    Rng a(seed), b(seed);
    EXPECT_EQ(random_genome(a), random_genome(b));
  }
  Rng a(1), b(2);
  EXPECT_FALSE(random_genome(a) == random_genome(b));
}

TEST(RandomGenome, KnownValuesForSeedOne) {
  // Pins the draw order (thickness, point count, x, y, z per point): changing it would
  // silently change every stored experiment.
  Rng rng(1);
  const Genome g = random_genome(rng);
  Rng replay(1);
  const auto n = replay.uniform_int(5, 10);
  ASSERT_EQ(static_cast<std::int64_t>(g.splines.size()), n);
  const auto t = replay.uniform_int(1, 3);
  const auto m = replay.uniform_int(3, 8);
  EXPECT_EQ(g.splines[0].thickness, t);
  ASSERT_EQ(static_cast<std::int64_t>(g.splines[0].curve.control_points().size()), m);
  const double x = replay.uniform(0, 16), y = replay.uniform(0, 32), z = replay.uniform(0, 16);
  EXPECT_EQ(g.splines[0].curve.control_points()[0], Vec3(x, y, z));
}

Genome valid_genome() {
  Rng rng(5);
  return random_genome(rng);
}

// validate() throws an InputError whose field is `field`.
void expect_invalid(const Genome& g, const std::string& field) {
  try {
    validate(g, GenomeLimits{}, "test.json");
    ADD_FAILURE() << "no error for " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_EQ(e.source(), "test.json");
    EXPECT_NE(std::string(e.what()).find("test.json"), std::string::npos);
  }
}

TEST(Validate, AcceptsBoundaryValues) {
  Genome g = valid_genome();
  g.splines[0].curve.control_points()[0] = Vec3(0, 0, 0);
  g.splines[0].curve.control_points()[1] = Vec3(16, 32, 16);
  g.splines[0].thickness = 3;
  g.splines[1].thickness = 1;
  EXPECT_NO_THROW(validate(g, GenomeLimits{}));
}

TEST(Validate, CatchesSplineCount) {
  Genome g = valid_genome();
  g.splines.resize(4);
  expect_invalid(g, "splines");
  Genome h = valid_genome();
  while (h.splines.size() < 11) h.splines.push_back(h.splines[0]);
  expect_invalid(h, "splines");
}

TEST(Validate, CatchesThickness) {
  for (int t : {0, 4, -1}) {
    Genome g = valid_genome();
    g.splines[2].thickness = t;
    expect_invalid(g, "splines[2].thickness");
  }
}

TEST(Validate, CatchesControlPointCount) {
  Genome g = valid_genome();
  g.splines[1].curve.control_points().resize(2);
  expect_invalid(g, "splines[1].control_points");
  Genome h = valid_genome();
  h.splines[1].curve.control_points().resize(9, Vec3(1, 1, 1));
  expect_invalid(h, "splines[1].control_points");
}

TEST(Validate, CatchesEachCoordinateRange) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const double bad[3][4] = {{-0.001, 16.001, nan, inf}, {-1, 32.5, nan, -inf}, {-1e-9, 17, nan, inf}};
  for (int a = 0; a < 3; ++a)
    for (double v : bad[a]) {
      Genome g = valid_genome();
      g.splines[0].curve.control_points()[1][a] = v;
      expect_invalid(g, "splines[0].control_points[1][" + std::to_string(a) + "]");
    }
}

TEST(Validate, MessageNamesValueAndRange) {
  Genome g = valid_genome();
  g.splines[0].curve.control_points()[0].y() = 40;
  try {
    validate(g, GenomeLimits{}, "leg.json");
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("40"), std::string::npos) << m;
    EXPECT_NE(m.find("[0, 32]"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace tarsus
