// Mesh → voxels: exact on grid-aligned boxes, the inverse of the cuberille surface, right
// for nested shells, and close to the genome voxels for a smoothed, decimated leg.
#include <gtest/gtest.h>

#include "tarsus/core/rng.hpp"
#include "tarsus/genome/genome.hpp"
#include "tarsus/shape/mesh_voxelize.hpp"
#include "tarsus/shape/stock_legs.hpp"
#include "tarsus/shape/surface.hpp"
#include "tarsus/shape/voxelize.hpp"

namespace tarsus {
namespace {

TriangleMesh box_mesh(double x0, double x1, double y0, double y1, double z0, double z1) {
  return extrude_zy_polygon({{z0, y0}, {z1, y0}, {z1, y1}, {z0, y1}}, x0, x1);
}

TEST(MeshVoxelize, GridAlignedBoxFillsExactlyItsVoxels) {
  const TriangleMesh box = box_mesh(0.010, 0.030, 0.0, 0.160, 0.020, 0.035);
  const VoxelGrid g = voxelize_mesh(box);
  for (int j = 0; j < g.ny(); ++j)
    for (int k = 0; k < g.nz(); ++k)
      for (int i = 0; i < g.nx(); ++i)
        EXPECT_EQ(g.at(i, j, k), i >= 2 && i < 6 && k >= 4 && k < 7) << i << " " << j << " " << k;
  EXPECT_EQ(g.count(), 4 * 3 * 32);
}

TEST(MeshVoxelize, InvertsTheCuberilleSurface) {
  // Random blobs: the cuberille surface (voxel units, scaled to metres) voxelises back to
  // the same grid, also where voxels touch only along an edge.
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    VoxelGrid g;
    Rng rng(seed, 7);
    for (std::size_t c = 0; c < g.size(); ++c) {
      const int i = static_cast<int>(c % 16), k = static_cast<int>((c / 16) % 16), j = static_cast<int>(c / 256);
      g.set(i, j, k, rng.uniform01() < 0.3);
    }
    TriangleMesh m = cuberille_surface(g);
    for (Vec3& v : m.vertices) v *= g.voxel_size_m();
    EXPECT_EQ(voxelize_mesh(m), g) << "seed " << seed;
  }
}

TEST(MeshVoxelize, NestedShellLeavesACavity) {
  TriangleMesh outer = box_mesh(0.0, 0.040, 0.0, 0.040, 0.0, 0.040);
  TriangleMesh inner = box_mesh(0.010, 0.030, 0.010, 0.030, 0.010, 0.030);
  for (auto& t : inner.triangles) std::swap(t[1], t[2]);  // a cavity faces inwards
  const int off = static_cast<int>(outer.vertices.size());
  outer.vertices.insert(outer.vertices.end(), inner.vertices.begin(), inner.vertices.end());
  for (auto t : inner.triangles) outer.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
  const VoxelGrid g = voxelize_mesh(outer);
  EXPECT_EQ(g.count(), 8 * 8 * 8 - 4 * 4 * 4);
  EXPECT_FALSE(g.at(3, 3, 3));
  EXPECT_TRUE(g.at(1, 1, 1));
}

TEST(MeshVoxelize, SmoothedLegIsCloseToItsGenomeVoxels) {
  // The exported (smoothed, decimated, volume-restored) surface of random genomes
  // voxelises to within a few per cent of the genome's own voxels.
  int compared = 0;
  for (std::uint64_t seed = 1; seed <= 20 && compared < 8; ++seed) {
    Rng rng(seed, 0);
    const Genome genome = random_genome(rng);
    const VoxelizeResult vox = voxelize(genome);
    if (!vox.top_connected_to_bottom) continue;
    ++compared;
    const VoxelGrid back = voxelize_mesh(build_surface(vox.grid).mesh);
    int same = 0;
    for (std::size_t c = 0; c < back.size(); ++c) same += back.cells()[c] == vox.grid.cells()[c] ? 0 : 1;
    EXPECT_LT(std::abs(back.count() - vox.grid.count()), 0.08 * vox.grid.count() + 4) << "seed " << seed;
    EXPECT_LT(same, 0.25 * vox.grid.count() + 4) << "seed " << seed << ": voxels that differ";
  }
  EXPECT_GE(compared, 4);
}

}  // namespace
}  // namespace tarsus
