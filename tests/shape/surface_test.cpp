#include "tarsus/shape/surface.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tarsus/shape/decimate.hpp"
#include "tarsus/shape/mass_properties.hpp"
#include "tarsus/shape/mesh_topology.hpp"
#include "tarsus/shape/voxelize.hpp"

namespace tarsus {
namespace {

// Decimation collapses one edge (two faces) at a time towards round(0.1·F); it stops
// at the target or one collapse below it, unless no legal collapse is left.
constexpr double kFaceTolerance = 0.02;  // |after − 0.1·before| ≤ 2 % of before + 2 faces
// Mass properties of the final mesh vs the voxels. The mesh volume is restored to the
// voxels' after decimation (first-order normal offset, four passes: measured within
// −2.4 % over 200 legs). Decimation to 10 % drops thin detail and the offset puts the
// volume back evenly over the surface rather than where it was lost, so mass moves:
// measured worst cases over 200 legs 3.7 mm for the centre of mass and 24 % for a
// principal moment (the thinnest legs); bounds set just above those.
constexpr double kVolumeTol = 0.03;      // |mesh volume / voxel volume − 1|
constexpr double kComTolM = 0.005;       // one voxel
constexpr double kInertiaTol = 0.30;     // diagonal moments about the COM, relative

TEST(Cuberille, RandomDenseBlocksGiveManifoldsWithExactVolume) {
  // Small random grids exercise every ambiguous configuration (voxels meeting along an
  // edge or at a corner, repeatedly).
  for (int seed = 0; seed < 400; ++seed) {
    Rng rng(seed, 99);
    VoxelGrid g(5, 5, 5, 1.0);
    const double p = rng.uniform(0.2, 0.8);
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5; ++k)
        for (int i = 0; i < 5; ++i) g.set(i, j, k, rng.bernoulli(p));
    if (g.count() == 0) continue;
    const TriangleMesh m = cuberille_surface(g);
    ASSERT_TRUE(is_closed_oriented_manifold(m)) << "seed " << seed;
    EXPECT_NEAR(mass_properties(m, 1.0).volume_m3, g.count(), 1e-9) << seed;
  }
}

TEST(Cuberille, TwoVoxelsTouchingAlongAnEdgeAreTwoShells) {
  VoxelGrid g(2, 2, 1, 1.0);
  g.set(0, 0, 0, true);
  g.set(1, 1, 0, true);
  const TriangleMesh m = cuberille_surface(g);
  EXPECT_TRUE(is_closed_oriented_manifold(m));
  EXPECT_EQ(shell_count(m), 2);
  EXPECT_EQ(euler_characteristic(m), 4);
}

TEST(Cuberille, VoxelsMeetingAlongAnEdgeJoinedAroundBothEndsStaySeparated) {
  // Two voxels A, B diagonal across a z-edge (middle layer), joined by an L of voxels in
  // the layer above and another below: the solid is a ring (genus 1) whose surface meets
  // itself along the shared edge, and both ends of that edge lie on one fan each.
  VoxelGrid g(2, 2, 3, 1.0);
  g.set(0, 0, 1, true);
  g.set(1, 1, 1, true);
  for (int k : {0, 2}) {
    g.set(0, 0, k, true);
    g.set(1, 0, k, true);
    g.set(1, 1, k, true);
  }
  const TriangleMesh m = cuberille_surface(g);
  EXPECT_TRUE(is_closed_oriented_manifold(m));
  EXPECT_EQ(shell_count(m), 1);
  EXPECT_EQ(euler_characteristic(m), 0);  // torus
  g.set(1, 1, 0, false);  // open the ring at the bottom: a sphere touching itself
  const TriangleMesh s = cuberille_surface(g);
  EXPECT_TRUE(is_closed_oriented_manifold(s));
  EXPECT_EQ(euler_characteristic(s), 2);
}

struct LegStats {
  int genomes = 0;
  int spanning = 0;
  double worst_face_error = 0;
  double min_volume_ratio = 1e9, max_volume_ratio = 0;
  double max_com_error_m = 0;
  double max_inertia_error = 0;
};

TEST(Surface, PropertiesOverRandomGenomes) {
  LegStats st;
  for (int seed = 0; seed < 200; ++seed) {
    Rng rng(seed);
    const VoxelizeResult vr = voxelize(random_genome(rng));
    ASSERT_GT(vr.grid.count(), 0);
    const SurfaceResult sr = build_surface(vr.grid);
    const TriangleMesh& m = sr.mesh;
    ASSERT_TRUE(is_closed_oriented_manifold(m)) << "seed " << seed;

    // Face count ≈ 10 % of the undecimated surface.
    const double target = 0.1 * static_cast<double>(sr.faces_before_decimation);
    const double err = std::abs(static_cast<double>(sr.faces_after_decimation) - target);
    EXPECT_LE(err, kFaceTolerance * sr.faces_before_decimation + 2) << "seed " << seed;
    st.worst_face_error = std::max(st.worst_face_error, err / sr.faces_before_decimation);
    EXPECT_EQ(m.face_count(), sr.faces_after_decimation);

    // 160 mm along y, ± one voxel; the top face stays on y = 0.
    double y_lo = 1e9, y_hi = -1e9;
    for (const Vec3& p : m.vertices) {
      y_lo = std::min(y_lo, p.y());
      y_hi = std::max(y_hi, p.y());
    }
    EXPECT_NEAR(y_lo, 0.0, 1e-12) << seed;
    if (vr.top_connected_to_bottom) {  // otherwise the leg is rejected downstream
      EXPECT_NEAR(y_hi - y_lo, 0.160, 0.005) << seed;
      ++st.spanning;
    }

    // Mass properties agree with the voxels' (see kVolume… below).
    const MassProperties mv = mass_properties(vr.grid), mm = mass_properties(m);
    ASSERT_GT(mm.volume_m3, 0.0);
    const double ratio = mm.volume_m3 / mv.volume_m3;
    st.min_volume_ratio = std::min(st.min_volume_ratio, ratio);
    st.max_volume_ratio = std::max(st.max_volume_ratio, ratio);
    EXPECT_NEAR(ratio, 1.0, kVolumeTol) << seed;
    const double com_err = (mm.com_m - mv.com_m).norm();
    st.max_com_error_m = std::max(st.max_com_error_m, com_err);
    EXPECT_LT(com_err, kComTolM) << seed;
    for (int a = 0; a < 3; ++a) {
      const double e = std::abs(mm.inertia_kgm2(a, a) / mv.inertia_kgm2(a, a) - 1.0);
      st.max_inertia_error = std::max(st.max_inertia_error, e);
      EXPECT_LT(e, kInertiaTol) << seed;
    }
    ++st.genomes;
  }
  RecordProperty("worst_face_error_fraction", std::to_string(st.worst_face_error));
  RecordProperty("volume_ratio_range", std::to_string(st.min_volume_ratio) + ".." +
                                           std::to_string(st.max_volume_ratio));
  RecordProperty("max_com_error_mm", std::to_string(st.max_com_error_m * 1e3));
  RecordProperty("max_inertia_error", std::to_string(st.max_inertia_error));
  std::printf("spanning %d of %d; faces worst %.4f, volume ratio %.3f..%.3f, com %.2f mm, inertia %.3f\n",
              st.spanning, st.genomes, st.worst_face_error, st.min_volume_ratio, st.max_volume_ratio,
              st.max_com_error_m * 1e3, st.max_inertia_error);
}

TEST(Surface, UndecimatedSmoothedSurfaceIsManifold) {
  SurfaceOptions o;
  o.decimate = false;
  for (int seed = 0; seed < 50; ++seed) {
    Rng rng(seed, 5);
    const SurfaceResult sr = build_surface(voxelize(random_genome(rng)).grid, o);
    ASSERT_TRUE(is_closed_oriented_manifold(sr.mesh)) << seed;
    EXPECT_EQ(sr.faces_before_decimation, sr.mesh.face_count());
  }
}

TEST(Surface, OpenMeshDecimaterAgreesOnTopology) {
  SurfaceOptions o;
  o.use_openmesh = true;
  for (int seed = 0; seed < 3; ++seed) {
    Rng rng(seed, 8);
    const VoxelGrid g = voxelize(random_genome(rng)).grid;
    const SurfaceResult a = build_surface(g, o), b = build_surface(g);
    ASSERT_TRUE(is_closed_oriented_manifold(a.mesh));
    EXPECT_NEAR(static_cast<double>(a.mesh.face_count()), static_cast<double>(b.mesh.face_count()),
                0.05 * b.mesh.face_count() + 4);
    EXPECT_EQ(euler_characteristic(a.mesh), euler_characteristic(b.mesh));
    EXPECT_NEAR(mass_properties(a.mesh).volume_m3, mass_properties(b.mesh).volume_m3,
                0.05 * mass_properties(b.mesh).volume_m3);
  }
}

TEST(Surface, EmptyGridGivesEmptyMesh) {
  const SurfaceResult sr = build_surface(VoxelGrid{});
  EXPECT_TRUE(sr.mesh.empty());
  EXPECT_EQ(sr.faces_before_decimation, 0u);
}

TEST(Surface, Deterministic) {
  Rng a(4), b(4);
  const SurfaceResult x = build_surface(voxelize(random_genome(a)).grid);
  const SurfaceResult y = build_surface(voxelize(random_genome(b)).grid);
  ASSERT_EQ(x.mesh.triangles, y.mesh.triangles);
  ASSERT_EQ(x.mesh.vertices, y.mesh.vertices);
}

TEST(Decimate, SingleBlockKeepsItsShape) {
  VoxelGrid g(3, 4, 5, 1.0);
  for (int j = 0; j < 4; ++j)
    for (int k = 0; k < 5; ++k)
      for (int i = 0; i < 3; ++i) g.set(i, j, k, true);
  const TriangleMesh m = cuberille_surface(g);
  DecimateOptions o;
  o.target_faces = 12;
  const TriangleMesh d = decimate_quadric(m, o);
  EXPECT_TRUE(is_closed_oriented_manifold(d));
  EXPECT_EQ(d.face_count(), 12u);  // a box needs exactly 12 triangles
  EXPECT_NEAR(mass_properties(d, 1.0).volume_m3, 60.0, 1e-9);
}

}  // namespace
}  // namespace tarsus
