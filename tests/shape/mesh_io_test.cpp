#include "tarsus/shape/mesh_io.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <unistd.h>

#include "tarsus/core/error.hpp"
#include "tarsus/core/file_io.hpp"
#include "tarsus/shape/mesh_topology.hpp"
#include "tarsus/shape/surface.hpp"
#include "tarsus/shape/voxelize.hpp"

namespace tarsus {
namespace {

TriangleMesh leg() {
  Rng rng(2);
  return build_surface(voxelize(random_genome(rng)).grid).mesh;
}

TEST(MeshIo, StlRoundTripInMillimetres) {
  const TriangleMesh m = leg();
  const std::string stl = mesh_to_stl(m);
  ASSERT_EQ(stl.size(), 84 + 50 * m.face_count());
  EXPECT_EQ(stl.compare(0, 24, "tarsus leg mesh, units: "), 0);
  const TriangleMesh r = mesh_from_stl(stl, "leg.stl");
  ASSERT_EQ(r.face_count(), m.face_count());
  ASSERT_EQ(r.vertices.size(), m.vertices.size());
  EXPECT_TRUE(is_closed_oriented_manifold(r));
  for (std::size_t f = 0; f < m.face_count(); ++f)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR((r.vertices[r.triangles[f][c]] - m.vertices[m.triangles[f][c]]).norm(), 0.0, 1e-7);
}

TEST(MeshIo, StlStoresMillimetresAndUnitNormals) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {0.01, 0, 0}, {0, 0.01, 0}};
  m.triangles = {{0, 1, 2}};
  const std::string stl = mesh_to_stl(m);
  float f[12];
  std::memcpy(f, stl.data() + 84, sizeof f);
  EXPECT_FLOAT_EQ(f[2], 1.0f);   // normal +z
  EXPECT_FLOAT_EQ(f[6], 10.0f);  // second vertex x in mm
  const std::string stl_m = mesh_to_stl(m, 1.0);
  std::memcpy(f, stl_m.data() + 84, sizeof f);
  EXPECT_FLOAT_EQ(f[6], 0.01f);
}

TEST(MeshIo, ObjRoundTripAndHeader) {
  const TriangleMesh m = leg();
  const std::string obj = mesh_to_obj(m);
  EXPECT_NE(obj.find("# units: millimetres"), std::string::npos);
  const TriangleMesh r = mesh_from_obj(obj, "leg.obj");
  ASSERT_EQ(r.triangles, m.triangles);
  for (std::size_t v = 0; v < m.vertices.size(); ++v)
    EXPECT_NEAR((r.vertices[v] - m.vertices[v]).norm(), 0.0, 1e-9);
}

TEST(MeshIo, ObjReaderHandlesSlashesNegativeIndicesAndPolygons) {
  const TriangleMesh m = mesh_from_obj(
      "# quad\nv 0 0 0\nv 1000 0 0\nv 1000 1000 0\nv 0 1000 0\nvn 0 0 1\nf 1//1 2//1 3//1 -1//1\n", "q.obj");
  ASSERT_EQ(m.face_count(), 2u);
  EXPECT_EQ(m.triangles[1], (std::array<int, 3>{0, 2, 3}));
  EXPECT_DOUBLE_EQ(m.vertices[2].x(), 1.0);
}

TEST(MeshIo, AsciiStl) {
  const TriangleMesh m = mesh_from_stl(
      "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
      "endloop\nendfacet\nfacet normal 0 0 1\nouter loop\nvertex 1 0 0\nvertex 1 1 0\n"
      "vertex 0 1 0\nendloop\nendfacet\nendsolid t\n",
      "t.stl", 1.0);
  EXPECT_EQ(m.face_count(), 2u);
  EXPECT_EQ(m.vertices.size(), 4u);  // shared vertices merged
}

TEST(MeshIo, BadFilesThrowInputError) {
  EXPECT_THROW(mesh_from_stl("garbage", "g.stl"), InputError);
  EXPECT_THROW(mesh_from_obj("v 0 0 0\nf 1 2 3\n", "g.obj"), InputError);
  EXPECT_THROW(mesh_from_obj("v 0 0\n", "g.obj"), InputError);
  EXPECT_THROW(mesh_from_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n", "g.obj"), InputError);
  EXPECT_THROW(mesh_from_obj("", "g.obj"), InputError);
  try {
    mesh_from_obj("v 0 0 0\nf 1 2 3\n", "bad.obj");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "bad.obj");
    EXPECT_EQ(e.field(), "line 2");
  }
}

TEST(MeshIo, WritersAreAtomicAndReadBack) {
  const auto dir = std::filesystem::temp_directory_path() / ("tarsus_mesh_io_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const TriangleMesh m = leg();
  write_stl(dir / "a.stl", m);
  write_obj(dir / "a.obj", m);
  EXPECT_EQ(read_mesh_file((dir / "a.stl").string()).face_count(), m.face_count());
  EXPECT_EQ(read_mesh_file((dir / "a.obj").string()).face_count(), m.face_count());
  EXPECT_THROW(write_stl(dir / "missing" / "a.stl", m), InputError);
  EXPECT_THROW(read_mesh_file((dir / "a.ply").string()), InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace tarsus
