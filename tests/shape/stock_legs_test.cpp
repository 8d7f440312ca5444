// The stock legs: closed manifolds in the envelope, their volumes match the analytic
// solids, and the committed baselines/*.stl are exactly what stock_legs() writes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>

#include "tarsus/shape/mass_properties.hpp"
#include "tarsus/shape/mesh_io.hpp"
#include "tarsus/shape/mesh_topology.hpp"
#include "tarsus/shape/mesh_voxelize.hpp"
#include "tarsus/shape/stock_legs.hpp"

namespace tarsus {
namespace {

TEST(StockLegs, ClosedManifoldsOfTheExpectedVolume) {
  const double pi = std::numbers::pi;
  // Analytic volumes (mm³); the lathe's 48-gon and 16-step ball profile lose about 0.3 % each.
  const double ball_cap = pi * 5.0 * 5.0 * (3 * 12.5 - 5.0) / 3.0;  // sphere cap above y = 140, h = 5
  const double expected[] = {pi * 100 * 140 + 4.0 / 3.0 * pi * std::pow(12.5, 3) - ball_cap,
                             20 * 20 * 160.0,
                             10 * (20 * 110 + 0.5 * (20 + 60) * 15 + 60 * 35.0),
                             10 * 3600.0};  // fork: shoelace area of its outline
  const auto legs = stock_legs();
  ASSERT_EQ(legs.size(), 4u);
  for (std::size_t n = 0; n < legs.size(); ++n) {
    const TriangleMesh& m = legs[n].mesh;
    EXPECT_TRUE(is_closed_oriented_manifold(m)) << legs[n].name;
    EXPECT_EQ(shell_count(m), 1) << legs[n].name;
    double y_lo = 1, y_hi = -1;
    for (const Vec3& v : m.vertices) {
      y_lo = std::min(y_lo, v.y());
      y_hi = std::max(y_hi, v.y());
      EXPECT_TRUE(v.x() >= 0 && v.x() <= 0.08 && v.z() >= 0 && v.z() <= 0.08) << legs[n].name;
    }
    EXPECT_NEAR(y_lo, 0.0, 1e-12) << legs[n].name;
    EXPECT_NEAR(y_hi, 0.160, 1e-12) << legs[n].name;
    const double v_mm3 = mass_properties(m, 1.0).volume_m3 * 1e9;
    EXPECT_NEAR(v_mm3, expected[n], 0.006 * expected[n]) << legs[n].name;
    EXPECT_GT(voxelize_mesh(m).count(), 0) << legs[n].name;
  }
}

TEST(StockLegs, CommittedStlFilesMatchTheGenerator) {
  for (const StockLeg& leg : stock_legs()) {
    const auto path = std::filesystem::path(TARSUS_SOURCE_DIR) / "baselines" / (leg.name + ".stl");
    std::ifstream in(path, std::ios::binary);
    ASSERT_TRUE(in) << path << " missing: run `tarsus baseline --write-stl baselines`";
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(bytes, mesh_to_stl(leg.mesh)) << path << " differs from stock_legs(): regenerate it";
  }
}

}  // namespace
}  // namespace tarsus
