// The surface of a random leg never crosses itself, also after the float32 millimetre STL
// round trip that `tarsus shape --stl` / `tarsus export` and `tarsus evaluate --mesh` make;
// without the guards (SurfaceOptions::prevent_self_intersection) most legs do.
#include <gtest/gtest.h>

#include <cstdio>
#include <ctime>
#include <string>

#include "tarsus/core/rng.hpp"
#include "tarsus/genome/genome.hpp"
#include "tarsus/shape/mass_properties.hpp"
#include "tarsus/shape/mesh_io.hpp"
#include "tarsus/shape/mesh_topology.hpp"
#include "tarsus/shape/self_intersection.hpp"
#include "tarsus/shape/surface.hpp"
#include "tarsus/shape/voxelize.hpp"

namespace tarsus {
namespace {

constexpr int kLegs = 40;

TEST(SurfaceSelfIntersection, RandomLegsDoNotCrossThemselves) {
  int crossing_without_guards = 0;
  double seconds_guarded = 0.0, seconds_unguarded = 0.0, worst_volume_error = 0.0;
  for (int seed = 0; seed < kLegs; ++seed) {
    Rng rng(seed);
    const VoxelizeResult vr = voxelize(random_genome(rng));
    ASSERT_GT(vr.grid.count(), 0);
    SurfaceOptions off;
    off.prevent_self_intersection = false;
    // Processor time (the machine may be loaded).
    const std::clock_t t0 = std::clock();
    const SurfaceResult plain = build_surface(vr.grid, off);
    const std::clock_t t1 = std::clock();
    const SurfaceResult sr = build_surface(vr.grid);
    const std::clock_t t2 = std::clock();
    seconds_unguarded += static_cast<double>(t1 - t0) / CLOCKS_PER_SEC;
    seconds_guarded += static_cast<double>(t2 - t1) / CLOCKS_PER_SEC;
    crossing_without_guards += find_self_intersection(plain.mesh).has_value();

    const TriangleMesh& m = sr.mesh;
    ASSERT_TRUE(is_closed_oriented_manifold(m)) << "seed " << seed;
    const auto hit = find_self_intersection(m);
    EXPECT_FALSE(hit.has_value()) << "seed " << seed << ": triangles " << hit->first << ", "
                                  << hit->second;
    // As written to an STL file (float32 millimetres) and read back by evaluate --mesh.
    const TriangleMesh back = mesh_from_stl(mesh_to_stl(m), "seed " + std::to_string(seed));
    EXPECT_FALSE(find_self_intersection(back).has_value())
        << "seed " << seed << " after the STL round trip";
    // The volume is still the voxels' (the frozen vertices give up a little of it).
    const double ratio = mass_properties(m).volume_m3 / mass_properties(vr.grid).volume_m3;
    worst_volume_error = std::max(worst_volume_error, std::abs(ratio - 1.0));
    EXPECT_NEAR(ratio, 1.0, 0.03) << "seed " << seed;
  }
  // The guards are what makes the difference (measured: 31 of 40 cross without them).
  EXPECT_GE(crossing_without_guards, kLegs / 2);
  std::printf(
      "without guards %d of %d cross; surface %.1f ms/leg guarded, %.1f ms unguarded (processor "
      "time); volume within %.2f %%\n",
      crossing_without_guards, kLegs, 1e3 * seconds_guarded / kLegs,
      1e3 * seconds_unguarded / kLegs, 100.0 * worst_volume_error);
}

TEST(SurfaceSelfIntersection, FindsEveryCrossingPair) {
  // Two unit squares (two triangles each) crossing at right angles, in general position:
  // both triangles of the first are cut by the second.
  TriangleMesh m;
  m.vertices = {Vec3(0, 0, 0),        Vec3(1, 0, 0),        Vec3(1, 1, 0),
                Vec3(0, 1, 0),        Vec3(0.6, 0.7, -0.5), Vec3(0.6, 0.7, 0.5),
                Vec3(0.6, -0.3, 0.5), Vec3(0.6, -0.3, -0.5)};
  m.triangles = {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}, {4, 6, 7}};
  const auto all = find_self_intersections(m);
  EXPECT_GE(all.size(), 2u);
  for (const auto& [a, b] : all) EXPECT_TRUE((a < 2) != (b < 2)) << a << " " << b;
  EXPECT_EQ(find_self_intersections(m, 1).size(), 1u);
  EXPECT_EQ(find_self_intersection(m)->first, all.front().first);
}

}  // namespace
}  // namespace tarsus
