#include "tarsus/shape/mesh_topology.hpp"

#include <gtest/gtest.h>

namespace tarsus {
namespace {

TriangleMesh tetrahedron() {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

TEST(MeshTopology, TetrahedronIsClosedOrientedManifold) {
  EXPECT_TRUE(is_closed_oriented_manifold(tetrahedron()));
  EXPECT_EQ(euler_characteristic(tetrahedron()), 2);
  EXPECT_EQ(shell_count(tetrahedron()), 1);
}

TEST(MeshTopology, FlippedTriangleIsNotOriented) {
  TriangleMesh m = tetrahedron();
  std::swap(m.triangles[0][1], m.triangles[0][2]);
  EXPECT_FALSE(is_closed_oriented_manifold(m));
}

TEST(MeshTopology, MissingFaceIsNotClosed) {
  TriangleMesh m = tetrahedron();
  m.triangles.pop_back();
  EXPECT_FALSE(is_closed_oriented_manifold(m));
}

TEST(MeshTopology, TwoTetrahedraSharingAVertexAreNotManifold) {
  TriangleMesh m = tetrahedron();
  const TriangleMesh t = tetrahedron();
  // Second tetrahedron reflected through vertex 0 and sharing it.
  for (int v = 1; v < 4; ++v) m.vertices.push_back(-t.vertices[v]);
  auto id = [](int v) { return v == 0 ? 0 : v + 3; };
  for (const auto& tri : t.triangles) m.triangles.push_back({id(tri[0]), id(tri[1]), id(tri[2])});
  EXPECT_FALSE(is_closed_oriented_manifold(m));  // the link of vertex 0 is two fans
}

TEST(MeshTopology, DegenerateAndOutOfRangeAreRefused) {
  TriangleMesh m = tetrahedron();
  m.triangles[0] = {0, 0, 1};
  EXPECT_FALSE(is_closed_oriented_manifold(m));
  m = tetrahedron();
  m.triangles[0][0] = 7;
  EXPECT_FALSE(is_closed_oriented_manifold(m));
  m = tetrahedron();
  m.vertices.emplace_back(5, 5, 5);  // unused vertex
  EXPECT_FALSE(is_closed_oriented_manifold(m));
  EXPECT_FALSE(is_closed_oriented_manifold(TriangleMesh{}));
}

}  // namespace
}  // namespace tarsus
