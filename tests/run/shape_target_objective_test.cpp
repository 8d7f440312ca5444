#include "tarsus/run/shape_target_objective.hpp"

#include <gtest/gtest.h>

namespace tarsus::run {
namespace {

Spline rod(double x, double z, int thickness) {
  Spline s;
  s.thickness = thickness;
  s.curve = Bezier({Vec3(x, 0, z), Vec3(x, 16, z), Vec3(x, 32, z)});
  return s;
}

TEST(ShapeTarget, CentredRodBeatsOffsetRod) {
  const ShapeTargetObjective obj;
  EXPECT_GT(obj.target().count(), 0);
  Genome centred, offset;
  for (int i = 0; i < 5; ++i) {
    centred.splines.push_back(rod(8, 8, 3));
    offset.splines.push_back(rod(3, 3, 3));
  }
  const auto a = obj.evaluate(centred, {});
  const auto b = obj.evaluate(offset, {});
  ASSERT_TRUE(a.ok());
  ASSERT_TRUE(b.ok());
  EXPECT_LT(a.fitness, b.fitness);
  EXPECT_GT(a.voxel_count, 0);
  EXPECT_LT(a.fitness, 0.5 * obj.target().count());
}

TEST(ShapeTarget, RejectsALegThatDoesNotReachTheBottom) {
  const ShapeTargetObjective obj;
  Genome g;
  for (int i = 0; i < 4; ++i) g.splines.push_back(rod(8, 8, 1));
  Spline stub;  // a separate short piece far from the rod
  stub.thickness = 1;
  stub.curve = Bezier({Vec3(1, 31, 1), Vec3(1.5, 31.5, 1), Vec3(2, 32, 1)});
  g.splines.push_back(stub);
  // y scaling stretches the union to [0, 32]; the rod reaches the bottom so it is valid:
  EXPECT_TRUE(obj.evaluate(g, {}).ok());
  Genome top_only;
  for (int i = 0; i < 5; ++i) {
    Spline s;
    s.thickness = 1;
    s.curve = Bezier({Vec3(8, 0, 8), Vec3(8, 1, 8), Vec3(8, 2, 8)});
    top_only.splines.push_back(s);
  }
  top_only.splines.push_back(stub);
  const auto r = obj.evaluate(top_only, {});
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.reject_kind, "disconnected");
}

}  // namespace
}  // namespace tarsus::run
