// Self-intersection: clean closed meshes pass, two crossing boxes and a folded face fail.
#include <gtest/gtest.h>

#include "tarsus/core/rng.hpp"
#include "tarsus/genome/genome.hpp"
#include "tarsus/shape/self_intersection.hpp"
#include "tarsus/shape/stock_legs.hpp"
#include "tarsus/shape/surface.hpp"
#include "tarsus/shape/voxelize.hpp"

namespace tarsus {
namespace {

TriangleMesh box_mesh(double x0, double x1, double y0, double y1, double z0, double z1) {
  return extrude_zy_polygon({{z0, y0}, {z1, y0}, {z1, y1}, {z0, y1}}, x0, x1);
}

TriangleMesh merged(const TriangleMesh& a, const TriangleMesh& b) {
  TriangleMesh m = a;
  const int off = static_cast<int>(a.vertices.size());
  m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto t : b.triangles) m.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
  return m;
}

TEST(SelfIntersection, StockLegsAndSeparateShellsAreClean) {
  for (const StockLeg& leg : stock_legs()) EXPECT_FALSE(find_self_intersection(leg.mesh)) << leg.name;
  EXPECT_FALSE(find_self_intersection(merged(box_mesh(0, 1, 0, 1, 0, 1), box_mesh(2, 3, 0, 1, 0, 1))));
}

TEST(SelfIntersection, OverlappingBoxesCross) {
  const auto hit = find_self_intersection(merged(box_mesh(0, 1, 0, 1, 0, 1), box_mesh(0.5, 1.5, 0.2, 0.8, 0.2, 0.8)));
  ASSERT_TRUE(hit);
  EXPECT_NE(hit->first, hit->second);
}

TEST(SelfIntersection, AVertexPushedThroughTheOppositeFaceCrosses) {
  // Lathe with a ring pulled across the axis to the far side: the surface folds through itself.
  TriangleMesh m = lathe_mesh({{0.010, 0.0}, {0.010, 0.05}, {0.010, 0.10}, {0.0, 0.15}}, 0.04, 0.04, 12);
  m.vertices[12].x() = 0.04 - 0.02;  // ring 1, segment 0 (at +x) moved past the far wall
  EXPECT_TRUE(find_self_intersection(m));
}

TEST(SelfIntersection, NoFalseAlarmOnDenseLegSurfaces) {
  // The cuberille and the smoothed (undecimated) surfaces of random legs are embedded, with
  // many near-touching sheets where voxels meet along an edge: none may be reported.
  // (The decimated, volume-restored export can truly self-intersect: docs/baselines.md.)
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    Rng rng(seed, 0);
    const VoxelizeResult vox = voxelize(random_genome(rng));
    if (!vox.top_connected_to_bottom) continue;
    ++checked;
    EXPECT_FALSE(find_self_intersection(cuberille_surface(vox.grid))) << "seed " << seed;
    SurfaceOptions smooth_only;
    smooth_only.decimate = false;
    EXPECT_FALSE(find_self_intersection(build_surface(vox.grid, smooth_only).mesh)) << "seed " << seed;
  }
  EXPECT_GE(checked, 5);
}

}  // namespace
}  // namespace tarsus
