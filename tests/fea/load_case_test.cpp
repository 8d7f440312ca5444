#include "tarsus/fea/load_case.hpp"

#include <gtest/gtest.h>

#include "tarsus/fea/validation.hpp"

namespace tarsus::fea {
namespace {

Vec3 total(const Eigen::VectorXd& f) {
  Vec3 t = Vec3::Zero();
  for (Eigen::Index n = 0; n < f.size() / 3; ++n) t += f.segment<3>(3 * n);
  return t;
}

TEST(LoadCase, PressureActsOnTheProjectedAreaBelowTheLine) {
  const double h = 0.005;
  const VoxelGrid g = cantilever_grid(2, 10, h);  // 10 mm × 50 mm × 10 mm
  const VoxelMesh m = build_voxel_mesh(g);
  LoadCase lc;
  lc.pressures.push_back(FacePressure{1e5, Vec3(1, 0, 0), 6 * h});  // faces with centre y ≥ 30 mm
  const Vec3 f = total(assemble_loads(lc, m, g));
  // Loaded: the −x faces of layers 6..9 (4 layers × 2 voxels), area 8 h².
  EXPECT_NEAR(f.x(), 1e5 * 8 * h * h, 1e-9);
  EXPECT_NEAR(f.y(), 0.0, 1e-12);
  EXPECT_NEAR(f.z(), 0.0, 1e-12);
  // Oblique direction: projected areas of the −x and −y... faces that face the material.
  lc.pressures[0].direction = Vec3(1, 0, 1).normalized();
  const Vec3 f2 = total(assemble_loads(lc, m, g));
  const double projected = 2 * 8 * h * h / std::sqrt(2.0);  // −x and −z sides, each ⋅ cos 45°
  EXPECT_NEAR(f2.norm(), 1e5 * projected, 1e-9);
}

TEST(LoadCase, BottomForceIsSplitEquallyOverBottomFaceNodes) {
  VoxelGrid g(4, 6, 4, 0.005);
  for (int j = 0; j < 6; ++j) g.set(1, j, 1, true);
  g.set(2, 5, 1, true);  // the foot layer j = 5 has two voxels: 6 bottom-face nodes
  const VoxelMesh m = build_voxel_mesh(g);
  EXPECT_EQ(bottom_layer(g), 5);
  const auto nodes = bottom_face_nodes(m, g);
  EXPECT_EQ(nodes.size(), 6u);
  for (int n : nodes) EXPECT_EQ(m.node_lattice[n][1], 6);
  LoadCase lc;
  lc.bottom_force_n = Vec3(6, -12, 3);
  const Eigen::VectorXd f = assemble_loads(lc, m, g);
  for (int n : nodes) EXPECT_TRUE(f.segment<3>(3 * n).isApprox(Vec3(1, -2, 0.5)));
  EXPECT_TRUE(total(f).isApprox(Vec3(6, -12, 3)));
}

TEST(LoadCase, PointForceGoesToTheNearestNode) {
  const VoxelGrid g = cantilever_grid(1, 3, 0.01);
  const VoxelMesh m = build_voxel_mesh(g);
  LoadCase lc;
  lc.point_forces.push_back(PointForce{Vec3(0.011, 0.029, 0.0), Vec3(0, 0, 5)});
  const Eigen::VectorXd f = assemble_loads(lc, m, g);
  EXPECT_EQ(f(3 * m.node_at(1, 3, 0) + 2), 5.0);
  EXPECT_EQ(total(f), Vec3(0, 0, 5));
}

TEST(LoadCase, EnvironmentHookLoadsTheImmersedPartAndTheFoot) {
  const double h = 0.005;
  const VoxelGrid g = cantilever_grid(2, 10, h);
  EnvironmentLoads env;  // values a test invents; real ones come from the env presets
  env.environment = "test";
  env.contact_pressure_pa = 1e4;
  env.pressure_direction = Vec3(-1, 0, 0);
  env.immersion_depth_m = 3 * h;
  env.peak_foot_force_n = Vec3(0, -5, 0);
  const LoadCase lc = load_case_from_environment(env, g);
  ASSERT_EQ(lc.pressures.size(), 1u);
  EXPECT_DOUBLE_EQ(lc.pressures[0].min_y_m, 7 * h);
  const Vec3 f = total(assemble_loads(lc, build_voxel_mesh(g), g));
  EXPECT_NEAR(f.x(), -1e4 * 6 * h * h, 1e-9);  // +x faces of layers 7..9
  EXPECT_NEAR(f.y(), -5.0, 1e-12);
}

}  // namespace
}  // namespace tarsus::fea
