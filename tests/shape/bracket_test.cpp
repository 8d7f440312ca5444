#include "tarsus/shape/bracket.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tarsus/core/error.hpp"
#include "tarsus/core/file_io.hpp"
#include "tarsus/shape/mass_properties.hpp"
#include "tarsus/shape/mesh_topology.hpp"

namespace tarsus {
namespace {

TEST(Bracket, ConfigFileEqualsTheDefaults) {
  const std::string path = std::string(TARSUS_SOURCE_DIR) + "/configs/bracket.toml";
  const BracketParams p = bracket_params_from_toml(read_text_file(path), path);
  const BracketParams d;
  EXPECT_DOUBLE_EQ(p.width_x_m, d.width_x_m);
  EXPECT_DOUBLE_EQ(p.depth_z_m, d.depth_z_m);
  EXPECT_DOUBLE_EQ(p.thickness_m, d.thickness_m);
  EXPECT_DOUBLE_EQ(p.overlap_m, d.overlap_m);
  EXPECT_DOUBLE_EQ(p.hole_diameter_m, d.hole_diameter_m);
  EXPECT_DOUBLE_EQ(p.hole_spacing_x_m, d.hole_spacing_x_m);
  EXPECT_DOUBLE_EQ(p.hole_spacing_z_m, d.hole_spacing_z_m);
  EXPECT_EQ(p.segments_per_side, d.segments_per_side);
}

TEST(Bracket, PlateIsAClosedGenusFourManifoldWithTheRightVolume) {
  for (int m : {1, 3, 6, 16}) {
    BracketParams p;
    p.segments_per_side = m;
    const TriangleMesh b = make_bracket(p, 0.04, 0.04);
    ASSERT_TRUE(is_closed_oriented_manifold(b)) << m;
    EXPECT_EQ(shell_count(b), 1);
    EXPECT_EQ(euler_characteristic(b), 2 - 2 * 4);  // four holes
    const double height = p.thickness_m + p.overlap_m;
    const double full = p.width_x_m * p.depth_z_m * height;
    const double holes = 4 * std::numbers::pi * std::pow(0.5 * p.hole_diameter_m, 2) * height;
    const MassProperties mp = mass_properties(b);
    // Hole polygons (4m points, inscribed in the circle) remove a little less than the
    // circles.
    EXPECT_LT(mp.volume_m3, full);
    if (m >= 6) {
      EXPECT_NEAR(mp.volume_m3, full - holes, 0.06 * holes);
    }
    EXPECT_NEAR(mp.com_m.x(), 0.04, 1e-9);
    EXPECT_NEAR(mp.com_m.z(), 0.04, 1e-9);
    EXPECT_NEAR(mp.com_m.y(), 0.5 * (p.overlap_m - p.thickness_m), 1e-9);
  }
}

TEST(Bracket, MergeKeepsBothShells) {
  const TriangleMesh b = make_bracket({}, 0.04, 0.04);
  TriangleMesh shifted = b;
  for (Vec3& v : shifted.vertices) v.y() += 0.1;
  const TriangleMesh m = merge_meshes(b, shifted);
  EXPECT_TRUE(is_closed_oriented_manifold(m));
  EXPECT_EQ(shell_count(m), 2);
}

TEST(Bracket, BadConfigsNameTheKey) {
  auto field_of = [](const std::string& text) {
    try {
      bracket_params_from_toml(text, "b.toml");
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), "b.toml");
      return e.field();
    }
    return std::string("no error");
  };
  EXPECT_EQ(field_of("[bracket]\nthickness_mm = -1\n"), "bracket.thickness_mm");
  EXPECT_EQ(field_of("[bracket]\nthickness_mm = \"5\"\n"), "bracket.thickness_mm");
  EXPECT_EQ(field_of("[bracket]\ncolour = 1\n"), "bracket.colour");
  EXPECT_EQ(field_of("[bracket]\nhole_spacing_x_mm = 79\n"), "bracket.hole_spacing_x_mm");
  EXPECT_EQ(field_of("[bracket]\nhole_diameter_mm = 40\n"), "bracket.hole_spacing_x_mm");
  EXPECT_EQ(field_of("[bracket]\nsegments_per_side = 0\n"), "bracket.segments_per_side");
  EXPECT_EQ(field_of("[other]\n"), "bracket");
  EXPECT_EQ(field_of("[bracket\n").rfind("line", 0), 0u);
  EXPECT_EQ(field_of("[bracket]\n"), "no error");
}

}  // namespace
}  // namespace tarsus
