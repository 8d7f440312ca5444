#include "tarsus/fea/screen.hpp"

#include <gtest/gtest.h>

#include "tarsus/core/rng.hpp"
#include "tarsus/fea/validation.hpp"
#include "tarsus/genome/genome.hpp"
#include "tarsus/shape/voxelize.hpp"

namespace tarsus::fea {
namespace {

constexpr double kH = 0.005;

// A 4×4-section leg, 20 layers, with a 1×1 neck at layers [neck_lo, neck_hi].
VoxelGrid necked_leg(int neck_lo, int neck_hi) {
  VoxelGrid g = cantilever_grid(4, 20, kH);
  for (int j = neck_lo; j <= neck_hi; ++j)
    for (int k = 0; k < 4; ++k)
      for (int i = 0; i < 4; ++i)
        if (!(i == 1 && k == 1)) g.set(i, j, k, false);
  return g;
}

LoadCase pull(double fy) {
  LoadCase lc;
  lc.bottom_force_n = Vec3(0, fy, 0);
  return lc;
}

TEST(Screen, SturdyLegSurvives) {
  const ScreenResult r = screen_leg(cantilever_grid(4, 20, kH), pla(), pull(200.0));
  EXPECT_TRUE(r.survives) << r.reason;
  EXPECT_EQ(r.failed_elements, 0);
  EXPECT_EQ(r.rounds, 1);
  EXPECT_EQ(r.elements, 320);
  EXPECT_GT(r.max_displacement_m, 0.0);
  const double nominal = 200.0 / (16 * kH * kH);  // F/A; the clamped corners concentrate it
  EXPECT_GT(r.max_von_mises_pa, nominal);
  EXPECT_LT(r.max_von_mises_pa, 2.0 * nominal);
}

TEST(Screen, ThinNeckFailsAtTheNeck) {
  // σ_neck = F / h² = 3 × strength, σ_elsewhere ≈ F / (16 h²) < strength / 5.
  const double force = 3.0 * pla().tensile_strength_pa * kH * kH;
  const ScreenResult r = screen_leg(necked_leg(9, 10), pla(), pull(force));
  EXPECT_FALSE(r.survives);
  EXPECT_GE(r.failed_elements, 1);
  EXPECT_GE(r.failed_layer_min, 8);
  EXPECT_LE(r.failed_layer_max, 11);
  EXPECT_NE(r.reason.find("disconnect"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("j = "), std::string::npos) << r.reason;
}

TEST(Screen, DisconnectedLegIsRejectedBeforeAnySolve) {
  VoxelGrid g = cantilever_grid(3, 12, kH);
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 3; ++i) g.set(i, 6, k, false);  // a gap: the lower part floats
  const ScreenResult r = screen_leg(g, pla(), pull(1.0));
  EXPECT_FALSE(r.survives);
  EXPECT_EQ(r.rounds, 0);
  EXPECT_EQ(r.floating_voxels_removed, 5 * 9);
  EXPECT_NE(r.reason.find("before solving"), std::string::npos) << r.reason;
}

TEST(Screen, FloatingPiecesAreRemovedAndReported) {
  VoxelGrid g = cantilever_grid(2, 12, kH);
  VoxelGrid big(6, 12, 6, kH);
  for (int j = 0; j < 12; ++j)
    for (int k = 0; k < 2; ++k)
      for (int i = 0; i < 2; ++i) big.set(i, j, k, g.at(i, j, k));
  big.set(5, 4, 5, true);  // a floating voxel
  big.set(4, 4, 5, true);
  const ScreenResult r = screen_leg(big, pla(), pull(10.0));
  EXPECT_TRUE(r.survives) << r.reason;
  EXPECT_EQ(r.floating_voxels_removed, 2);
  EXPECT_EQ(r.elements, 48);
}

TEST(Screen, LocalFailureThatKeepsTheLegConnectedSurvives) {
  // A thin side spur pulled at its tip breaks off (σ ≈ F/h² = 1.5× strength); the 6×6 leg
  // carries the rest easily. The force goes with the broken piece.
  VoxelGrid g = cantilever_grid(6, 12, kH);
  VoxelGrid wide(9, 12, 6, kH);
  for (int j = 0; j < 12; ++j)
    for (int k = 0; k < 6; ++k)
      for (int i = 0; i < 6; ++i) wide.set(i, j, k, g.at(i, j, k));
  for (int i = 6; i < 8; ++i) wide.set(i, 4, 2, true);  // spur along +x at layer 4
  LoadCase lc;
  const double force = 1.5 * pla().tensile_strength_pa * kH * kH;
  lc.point_forces.push_back(PointForce{Vec3(8 * kH, 5 * kH, 3 * kH), Vec3(force, 0, 0)});
  const ScreenResult r = screen_leg(wide, pla(), lc);
  EXPECT_TRUE(r.survives) << r.reason;
  EXPECT_GE(r.failed_elements, 1);
  EXPECT_EQ(r.failed_layer_min, 4);
  EXPECT_EQ(r.failed_layer_max, 4);
  EXPECT_FALSE(r.final_grid.at(7, 4, 2));
  EXPECT_EQ(r.final_grid.count(), 6 * 6 * 12 + 2 - r.failed_elements - r.detached_voxels);
}

TEST(Screen, EmptyGridIsRejected) {
  const ScreenResult r = screen_leg(VoxelGrid(), pla(), pull(1.0));
  EXPECT_FALSE(r.survives);
  EXPECT_EQ(r.rounds, 0);
}

// The screen's default PCG tolerance (relative residual 1e-6, chosen for speed) gives the
// same verdicts, failed elements and peak stress (within 1e-4) as a near-exact solve
// (1e-10) on random legs of the benchmark's kind, under a side load that fails some of them.
TEST(Screen, DefaultToleranceMatchesTightSolveOnRandomLegs) {
  LoadCase lc;
  lc.bottom_force_n = Vec3(0.0, 100.0, 300.0);
  ScreenOptions tight;
  tight.solver.relative_tolerance = 1e-10;
  int legs = 0, failed_some = 0;
  for (std::uint64_t seed = 1; legs < 6 && seed < 500; ++seed) {
    Rng rng(seed);
    const VoxelizeResult v = voxelize(random_genome(rng));
    const int n = v.grid.count();
    if (!v.top_connected_to_bottom || n < 400 || n > 2500) continue;
    ++legs;
    const ScreenResult a = screen_leg(v.grid, pla(), lc);
    const ScreenResult b = screen_leg(v.grid, pla(), lc, tight);
    EXPECT_EQ(a.survives, b.survives) << "seed " << seed;
    EXPECT_EQ(a.failed_elements, b.failed_elements) << "seed " << seed;
    EXPECT_NEAR(a.max_von_mises_pa, b.max_von_mises_pa, 1e-4 * b.max_von_mises_pa)
        << "seed " << seed;
    if (b.failed_elements > 0) ++failed_some;
  }
  EXPECT_EQ(legs, 6);
  EXPECT_GT(failed_some, 0) << "no leg failed: the comparison must cover the failure loop";
}

}  // namespace
}  // namespace tarsus::fea
