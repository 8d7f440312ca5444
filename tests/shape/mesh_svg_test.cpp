// mesh_svg: three views, only the triangles facing each viewer, envelope and axis drawn.
#include "tarsus/shape/mesh_svg.hpp"

#include <gtest/gtest.h>

#include <string>

#include "tarsus/shape/stock_legs.hpp"

namespace tarsus {
namespace {

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

TEST(MeshSvg, SquareRodShowsItsVisibleFacesInEachView) {
  for (const StockLeg& leg : stock_legs()) {
    if (leg.name != "square_rod") continue;
    MeshSvgOptions o;
    o.title = "rod <1>";
    const std::string svg = mesh_svg(leg.mesh, o);
    EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
    EXPECT_NE(svg.find("</svg>"), std::string::npos);
    EXPECT_NE(svg.find("<title>rod &lt;1&gt;</title>"), std::string::npos);
    // A box of 12 triangles: 2 facing the front viewer, 2 the side viewer, 6 (front, side
    // and top faces) the oblique viewer.
    EXPECT_EQ(count(svg, "<polygon"), 2 + 2 + 6);
    EXPECT_EQ(count(svg, "<line"), 3 * 12);  // envelope edges per view
    EXPECT_EQ(count(svg, "<circle"), 3);     // joint axis per view
  }
}

TEST(MeshSvg, EmptyMeshDrawsTheEnvelopeOnly) {
  const std::string svg = mesh_svg(TriangleMesh{});
  EXPECT_EQ(count(svg, "<polygon"), 0);
  EXPECT_EQ(count(svg, "<line"), 36);
  EXPECT_EQ(svg.find("<title>"), std::string::npos);
}

}  // namespace
}  // namespace tarsus
