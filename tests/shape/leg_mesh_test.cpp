// Reading a user's leg mesh: what is accepted, what is repaired (with a warning) and what
// is refused with a one-line InputError naming the file and the problem.
#include <gtest/gtest.h>

#include <filesystem>

#include "tarsus/core/error.hpp"
#include "tarsus/shape/bracket.hpp"
#include "tarsus/shape/leg_mesh.hpp"
#include "tarsus/shape/mass_properties.hpp"
#include "tarsus/shape/mesh_io.hpp"
#include "tarsus/shape/mesh_topology.hpp"
#include "tarsus/shape/stock_legs.hpp"

namespace tarsus {
namespace {

TriangleMesh rod(double y0_mm, double y1_mm) {
  return extrude_zy_polygon({{0.030, y0_mm * 1e-3}, {0.050, y0_mm * 1e-3}, {0.050, y1_mm * 1e-3}, {0.030, y1_mm * 1e-3}},
                            0.030, 0.050);
}

// The InputError's message, or "" when the mesh is accepted.
std::string refusal(const TriangleMesh& m, const LegMeshOptions& opt = {}) {
  try {
    check_leg_mesh(m, "leg.stl", opt);
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    EXPECT_EQ(e.source(), "leg.stl");
    return e.what();
  }
  return "";
}

TEST(LegMesh, StockLegsAreAcceptedUnchanged) {
  for (const StockLeg& leg : stock_legs()) {
    const LegMesh m = check_leg_mesh(leg.mesh, leg.name);
    EXPECT_TRUE(m.warnings.empty()) << leg.name << ": " << m.warnings.front();
    EXPECT_EQ(m.mesh.vertices, leg.mesh.vertices) << leg.name;
    EXPECT_EQ(m.mesh.triangles, leg.mesh.triangles) << leg.name;
  }
}

TEST(LegMesh, EmptyOpenAndSelfIntersectingMeshesAreRefused) {
  EXPECT_NE(refusal(TriangleMesh{}).find("empty"), std::string::npos);
  TriangleMesh open = rod(0, 160);
  open.triangles.pop_back();
  const std::string why = refusal(open);
  EXPECT_NE(why.find("not a closed, oriented 2-manifold"), std::string::npos) << why;
  EXPECT_NE(why.find("3 boundary (open) edges"), std::string::npos) << why;
  TriangleMesh flipped_one = rod(0, 160);
  std::swap(flipped_one.triangles[0][1], flipped_one.triangles[0][2]);
  EXPECT_NE(refusal(flipped_one).find("disagree in orientation"), std::string::npos);
  // Two overlapping bars.
  TriangleMesh two = rod(0, 160);
  const TriangleMesh other = extrude_zy_polygon({{0.035, 0.05}, {0.045, 0.05}, {0.045, 0.09}, {0.035, 0.09}}, 0.02, 0.06);
  const int off = static_cast<int>(two.vertices.size());
  two.vertices.insert(two.vertices.end(), other.vertices.begin(), other.vertices.end());
  for (auto t : other.triangles) two.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
  EXPECT_NE(refusal(two).find("self-intersecting"), std::string::npos) << refusal(two);
  LegMeshOptions allow;
  allow.allow_self_intersection = true;
  const LegMesh allowed = check_leg_mesh(two, "leg.stl", allow);
  ASSERT_EQ(allowed.warnings.size(), 1u);
  EXPECT_NE(allowed.warnings[0].find("self-intersecting"), std::string::npos);
}

TEST(LegMesh, WrongScaleNamesTheUnit) {
  TriangleMesh big = rod(0, 160), small = rod(0, 160);
  for (Vec3& v : big.vertices) v *= 1000.0;   // a millimetre file read with --unit m
  for (Vec3& v : small.vertices) v /= 1000.0; // a metre file read as millimetres
  LegMeshOptions metres;
  metres.unit_per_m = 1.0;
  EXPECT_NE(refusal(big, metres).find("looks like millimetres: use --unit mm"), std::string::npos)
      << refusal(big, metres);
  EXPECT_NE(refusal(small).find("looks like metres: use --unit m"), std::string::npos) << refusal(small);
}

TEST(LegMesh, EnvelopeMountingFaceAndLengthAreChecked) {
  TriangleMesh shifted = rod(0, 160);
  for (Vec3& v : shifted.vertices) v.x() += 0.040;  // x up to 90 mm
  const std::string why = refusal(shifted);
  EXPECT_NE(why.find("field 'envelope': bounding box x [70, 90]"), std::string::npos) << why;
  EXPECT_NE(refusal(rod(5, 160)).find("field 'mounting_face': lowest y is 5 mm"), std::string::npos)
      << refusal(rod(5, 160));
  EXPECT_NE(refusal(rod(0, 150)).find("field 'length': the leg reaches y = 150 mm"), std::string::npos)
      << refusal(rod(0, 150));
  EXPECT_NE(refusal(rod(0, 150)).find("give its voxels too"), std::string::npos) << refusal(rod(0, 150));
  // With the leg's voxels given, their own top-to-bottom check decides, not the mesh's tip.
  LegMeshOptions with_voxels;
  with_voxels.check_length = false;
  EXPECT_NO_THROW(check_leg_mesh(rod(0, 155), "leg.stl", with_voxels));
  // --align translates (and says so).
  LegMeshOptions align;
  align.align = true;
  TriangleMesh centred = rod(0, 160);
  for (Vec3& v : centred.vertices) v -= Vec3(0.040, -0.002, 0.040);
  const LegMesh m = check_leg_mesh(centred, "leg.stl", align);
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_NE(m.warnings[0].find("translated by (40, -2, 40) mm"), std::string::npos) << m.warnings[0];
  EXPECT_NEAR(m.mesh.vertices[0].x(), rod(0, 160).vertices[0].x(), 1e-12);
}

TEST(LegMesh, BracketInvertedAndDenseMeshesAreRepairedWithWarnings) {
  const TriangleMesh leg = stock_legs().front().mesh;
  const LegMesh with_bracket = check_leg_mesh(merge_meshes(leg, make_bracket({}, 0.04, 0.04)), "leg.stl");
  ASSERT_EQ(with_bracket.warnings.size(), 1u);
  EXPECT_NE(with_bracket.warnings[0].find("print-only bracket"), std::string::npos);
  EXPECT_EQ(with_bracket.mesh.face_count(), leg.face_count());
  EXPECT_NEAR(mass_properties(with_bracket.mesh).volume_m3, mass_properties(leg).volume_m3, 1e-12);

  TriangleMesh inverted = leg;
  for (auto& t : inverted.triangles) std::swap(t[1], t[2]);
  const LegMesh fixed = check_leg_mesh(inverted, "leg.stl");
  ASSERT_EQ(fixed.warnings.size(), 1u);
  EXPECT_NE(fixed.warnings[0].find("flipped"), std::string::npos);
  EXPECT_EQ(fixed.mesh.triangles, leg.triangles);

  LegMeshOptions few;
  few.max_faces = 600;
  const LegMesh coarse = check_leg_mesh(leg, "leg.stl", few);
  ASSERT_EQ(coarse.warnings.size(), 1u);
  EXPECT_NE(coarse.warnings[0].find("decimated"), std::string::npos);
  EXPECT_LE(coarse.mesh.face_count(), 600u);
  EXPECT_TRUE(is_closed_oriented_manifold(coarse.mesh));
}

TEST(LegMesh, ReadsStlAndObjFiles) {
  const auto d = std::filesystem::temp_directory_path() / "tarsus_leg_mesh_test";
  std::filesystem::create_directories(d);
  const TriangleMesh leg = stock_legs()[1].mesh;
  write_stl(d / "leg.stl", leg);
  write_obj(d / "leg.obj", leg, 1.0);  // metres
  const LegMesh a = load_leg_mesh((d / "leg.stl").string());
  LegMeshOptions metres;
  metres.unit_per_m = 1.0;
  const LegMesh b = load_leg_mesh((d / "leg.obj").string(), metres);
  ASSERT_EQ(a.mesh.triangles.size(), leg.triangles.size());
  ASSERT_EQ(b.mesh.triangles.size(), leg.triangles.size());
  // The readers merge vertices in order of first use; compare the solids.
  const double v = mass_properties(leg).volume_m3;
  EXPECT_NEAR(mass_properties(a.mesh).volume_m3, v, 1e-6 * v);  // float32 millimetres
  EXPECT_NEAR(mass_properties(b.mesh).volume_m3, v, 1e-9 * v);
}

}  // namespace
}  // namespace tarsus
