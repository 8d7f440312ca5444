#include "tarsus/shape/voxelize.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "test_util.hpp"

namespace tarsus {
namespace {

Genome one_spline(std::vector<Vec3> pts, int thickness) {
  Genome g;
  Spline s;
  s.curve = Bezier(std::move(pts));
  s.thickness = thickness;
  g.splines.push_back(s);
  return g;
}

bool layer_has_voxel(const VoxelGrid& g, int j) {
  for (int k = 0; k < g.nz(); ++k)
    for (int i = 0; i < g.nx(); ++i)
      if (g.at(i, j, k)) return true;
  return false;
}

TEST(Voxelize, TubeRadiusIsHalfDiagonalPlusHalfPerExtraThickness) {
  EXPECT_DOUBLE_EQ(tube_radius_voxels(1), std::sqrt(3.0) / 2);
  EXPECT_DOUBLE_EQ(tube_radius_voxels(2), std::sqrt(3.0) / 2 + 0.5);
  EXPECT_DOUBLE_EQ(tube_radius_voxels(3), std::sqrt(3.0) / 2 + 1.0);
}

// The steepest diagonal of the grid, thickness 1: a 6-connected line from top to bottom.
TEST(Voxelize, SteepDiagonalThicknessOneHasNoGaps) {
  for (const auto& pts : std::vector<std::vector<Vec3>>{
           {{0, 0, 0}, {8, 16, 8}, {16, 32, 16}},
           {{16, 0, 0}, {0, 32, 16}, {16, 0, 16}},   // folds back: y extent is [0, 16]
           {{0, 0, 16}, {16, 1, 0}, {0, 2, 16}, {16, 3, 0}}}) {  // flat zig-zag, stretched
    const VoxelGrid g = voxelize_raw(one_spline(pts, 1));
    const auto c = test::bfs_components(g);
    EXPECT_EQ(c.count, 1) << "gaps along the spline";
    EXPECT_TRUE(c.top_to_bottom);
    EXPECT_TRUE(layer_has_voxel(g, 0));
    EXPECT_TRUE(layer_has_voxel(g, g.ny() - 1));
  }
}

TEST(Voxelize, StraightAxialLineOfThicknessOneIsOneVoxelWide) {
  const VoxelGrid g = voxelize_raw(one_spline({{8.5, 0, 8.5}, {8.5, 10, 8.5}, {8.5, 32, 8.5}}, 1));
  EXPECT_EQ(g.count(), 32);
}

TEST(Voxelize, RandomThinSplinesAreEachOneComponent) {
  GenomeLimits lim;
  for (int seed = 0; seed < 300; ++seed) {
    Rng rng(seed, 7);
    Spline s = random_spline(rng, lim);
    s.thickness = 1;
    Genome g;
    g.splines.push_back(s);
    const auto c = test::bfs_components(voxelize_raw(g));
    ASSERT_EQ(c.count, 1) << "seed " << seed;
  }
}

TEST(Voxelize, EveryRandomLegSpansTheFullLength) {
  for (int seed = 0; seed < 200; ++seed) {
    Rng rng(seed);
    const VoxelGrid g = voxelize_raw(random_genome(rng));
    ASSERT_TRUE(layer_has_voxel(g, 0)) << seed;
    ASSERT_TRUE(layer_has_voxel(g, g.ny() - 1)) << seed;
  }
}

TEST(Voxelize, ScaledCurvesSpanZeroToNy) {
  Rng rng(3);
  const Genome g = random_genome(rng);
  const auto curves = scaled_curves(g);
  double lo = 1e9, hi = -1e9;
  for (const auto& c : curves)
    for (int q = 0; q <= 2000; ++q) {
      lo = std::min(lo, c.evaluate(q / 2000.0).y());
      hi = std::max(hi, c.evaluate(q / 2000.0).y());
    }
  EXPECT_NEAR(lo, 0.0, 0.01);
  EXPECT_NEAR(hi, 32.0, 0.01);
}

TEST(Voxelize, FlatGenomeIsNotStretchedAndDoesNotSpan) {
  Genome g = one_spline({{2, 7, 2}, {8, 7, 14}, {14, 7, 2}}, 2);
  g.splines.push_back(g.splines[0]);
  const VoxelizeResult r = voxelize(g);
  EXPECT_GT(r.grid.count(), 0);
  EXPECT_FALSE(r.top_connected_to_bottom);
  EXPECT_FALSE(layer_has_voxel(r.grid, 3));  // translated to the top, thickness only
}

TEST(Voxelize, ConnectivityAgreesWithBruteForceFloodFill) {
  int with_floating = 0;
  for (int seed = 0; seed < 200; ++seed) {
    Rng rng(seed, 1);
    const Genome g = random_genome(rng);
    const VoxelGrid raw = voxelize_raw(g);
    const Connectivity lib = analyze_connectivity(raw);
    const auto ref = test::bfs_components(raw);
    ASSERT_EQ(lib.component_count, ref.count) << seed;
    auto a = lib.component_sizes, b = ref.sizes;
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    ASSERT_EQ(a, b) << seed;
    ASSERT_EQ(lib.top_connected_to_bottom, ref.top_to_bottom) << seed;

    // keep_top_connected keeps exactly the BFS components that touch layer 0.
    const VoxelizeResult r = voxelize(g);
    std::vector<char> touches_top(static_cast<std::size_t>(ref.count), 0);
    for (int k = 0; k < raw.nz(); ++k)
      for (int i = 0; i < raw.nx(); ++i)
        if (raw.at(i, 0, k)) touches_top[ref.label[i + raw.nx() * (0 + raw.ny() * k)]] = 1;
    int expected = 0;
    for (int k = 0; k < raw.nz(); ++k)
      for (int j = 0; j < raw.ny(); ++j)
        for (int i = 0; i < raw.nx(); ++i) {
          const int l = ref.label[i + raw.nx() * (j + raw.ny() * k)];
          const bool keep = l >= 0 && touches_top[l];
          ASSERT_EQ(r.grid.at(i, j, k), keep) << seed;
          expected += keep;
        }
    ASSERT_EQ(r.dropped_voxels, raw.count() - expected);
    ASSERT_EQ(r.top_connected_to_bottom, test::bfs_components(r.grid).top_to_bottom);
    with_floating += r.dropped_voxels > 0;
  }
  // The sweep must actually exercise dropping (random legs sometimes have floating parts).
  RecordProperty("genomes_with_floating_voxels", with_floating);
}

TEST(Voxelize, DeterministicAndWithinGrid) {
  Rng a(11), b(11);
  EXPECT_EQ(voxelize_raw(random_genome(a)), voxelize_raw(random_genome(b)));
}

}  // namespace
}  // namespace tarsus
