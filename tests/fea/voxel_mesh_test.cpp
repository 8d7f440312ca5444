#include "tarsus/fea/voxel_mesh.hpp"

#include <gtest/gtest.h>

namespace tarsus::fea {
namespace {

TEST(VoxelMesh, SharesNodesAndFixesTheTopFace) {
  VoxelGrid g(4, 4, 4, 0.005);
  g.set(1, 0, 1, true);
  g.set(1, 1, 1, true);
  g.set(2, 1, 1, true);
  const VoxelMesh m = build_voxel_mesh(g);
  EXPECT_EQ(m.element_count(), 3);
  EXPECT_EQ(m.node_count(), 8 + 4 + 4);  // two face-sharing neighbours add 4 nodes each
  int fixed = 0;
  for (auto f : m.fixed) fixed += f;
  EXPECT_EQ(fixed, 4);  // the y = 0 face of the single top-layer voxel
  for (int n = 0; n < m.node_count(); ++n) {
    if (m.fixed[n]) {
      EXPECT_EQ(m.node_lattice[n][1], 0);
    }
  }
  // C3D8 order: node 0 at the voxel's min corner, node 6 at its max corner.
  EXPECT_EQ(m.node_position_m(m.element_nodes[0][0]), Vec3(0.005, 0.0, 0.005));
  EXPECT_EQ(m.node_position_m(m.element_nodes[0][6]), Vec3(0.010, 0.005, 0.010));
}

}  // namespace
}  // namespace tarsus::fea
