#include "tarsus/shape/mass_properties.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "tarsus/shape/surface.hpp"

namespace tarsus {
namespace {

VoxelGrid block(int a, int b, int c, double h) {
  VoxelGrid g(a + 2, b + 1, c + 3, h);
  for (int j = 0; j < b; ++j)
    for (int k = 0; k < c; ++k)
      for (int i = 0; i < a; ++i) g.set(i + 1, j, k + 2, true);
  return g;
}

// Solid box a×b×c (lengths in metres): I_xx = m(b² + c²)/12 etc.
TEST(MassProperties, VoxelBlockMatchesTheBoxFormula) {
  const double h = 0.005, rho = 1240.0;
  const VoxelGrid g = block(2, 3, 4, h);
  const MassProperties mp = mass_properties(g, rho);
  const double lx = 2 * h, ly = 3 * h, lz = 4 * h, m = rho * lx * ly * lz;
  EXPECT_NEAR(mp.volume_m3, lx * ly * lz, 1e-15);
  EXPECT_NEAR(mp.mass_kg, m, 1e-12);
  EXPECT_NEAR(mp.com_m.x(), 2 * h, 1e-12);
  EXPECT_NEAR(mp.com_m.y(), 1.5 * h, 1e-12);
  EXPECT_NEAR(mp.com_m.z(), 4 * h, 1e-12);
  EXPECT_NEAR(mp.inertia_kgm2(0, 0), m * (ly * ly + lz * lz) / 12, 1e-15);
  EXPECT_NEAR(mp.inertia_kgm2(1, 1), m * (lx * lx + lz * lz) / 12, 1e-15);
  EXPECT_NEAR(mp.inertia_kgm2(2, 2), m * (lx * lx + ly * ly) / 12, 1e-15);
  EXPECT_NEAR(mp.inertia_kgm2(0, 1), 0.0, 1e-18);
}

TEST(MassProperties, MeshOfABlockEqualsItsVoxels) {
  const VoxelGrid g = block(3, 2, 5, 0.005);
  TriangleMesh m = cuberille_surface(g);
  for (Vec3& p : m.vertices) p *= g.voxel_size_m();
  const MassProperties a = mass_properties(m), b = mass_properties(g);
  EXPECT_NEAR(a.volume_m3, b.volume_m3, 1e-15);
  EXPECT_NEAR((a.com_m - b.com_m).norm(), 0.0, 1e-12);
  EXPECT_NEAR((a.inertia_kgm2 - b.inertia_kgm2).norm(), 0.0, 1e-14);
}

TEST(MassProperties, InsideOutMeshHasNegativeVolume) {
  TriangleMesh m = cuberille_surface(block(1, 1, 1, 1.0));
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  EXPECT_NEAR(mass_properties(m, 1.0).volume_m3, -1.0, 1e-12);
}

TEST(MassProperties, InertiaIsSymmetricPositiveDefinite) {
  VoxelGrid g(4, 4, 4, 0.005);
  g.set(0, 0, 0, true);
  g.set(1, 0, 0, true);
  g.set(1, 1, 0, true);
  g.set(1, 1, 3, true);
  const MassProperties mp = mass_properties(g);
  EXPECT_NEAR((mp.inertia_kgm2 - mp.inertia_kgm2.transpose()).norm(), 0.0, 1e-18);
  Eigen::SelfAdjointEigenSolver<Mat3> es(mp.inertia_kgm2);
  EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
  // Triangle inequality of principal moments.
  const auto e = es.eigenvalues();
  EXPECT_LE(e(2), e(0) + e(1) + 1e-18);
}

}  // namespace
}  // namespace tarsus
