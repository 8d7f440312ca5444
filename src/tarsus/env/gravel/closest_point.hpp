#pragma once
// Closest point on a triangle to a point (Ericson, Real-Time Collision Detection, 2005,
// §5.1.5): Voronoi regions of the vertices, edges and face, no square roots.
#include "tarsus/core/vec.hpp"

namespace tarsus::gravel {

// Which feature of the triangle holds the closest point.
enum class TriangleFeature { kFace, kEdge, kVertex };

inline Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                      const Vec3& c, TriangleFeature* feature = nullptr) {
  auto set = [&](TriangleFeature f) { if (feature) *feature = f; };
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) { set(TriangleFeature::kVertex); return a; }
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) { set(TriangleFeature::kVertex); return b; }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    set(TriangleFeature::kEdge);
    return a + (d1 / (d1 - d3)) * ab;
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) { set(TriangleFeature::kVertex); return c; }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    set(TriangleFeature::kEdge);
    return a + (d2 / (d2 - d6)) * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    set(TriangleFeature::kEdge);
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  set(TriangleFeature::kFace);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

}  // namespace tarsus::gravel
