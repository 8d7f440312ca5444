#pragma once
// Self-intersection test for a triangle mesh: does some triangle cut through another?
//
// Candidate pairs come from a uniform grid over the triangles' bounding boxes (each pair
// is tested once, in the first cell both boxes share). A pair that shares an edge cannot
// cross in a manifold mesh and is skipped. Otherwise the pair intersects when an edge of
// one passes through the interior of the other (segment–triangle test, Möller & Trumbore
// 1997), both ways; for a pair that shares one vertex only the edges opposite that vertex
// are tested (their intersection, if any, is a segment starting at the shared vertex, and
// the shorter of the two planar cuts ends on such an edge). Touching within a relative
// tolerance of 1e-9 counts as no intersection; coplanar overlaps are not detected (a
// closed manifold mesh that has one also has a crossing pair nearby in practice).
#include <array>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "tarsus/shape/mesh.hpp"

namespace tarsus {

// The first intersecting pair of triangle indices found, or none.
std::optional<std::pair<int, int>> find_self_intersection(const TriangleMesh& mesh);

// Every intersecting pair (each once, at most max_pairs of them), in a fixed order.
std::vector<std::pair<int, int>> find_self_intersections(
    const TriangleMesh& mesh, std::size_t max_pairs = static_cast<std::size_t>(-1));

// The pair test used above, for two triangles given by vertex indices (equal indices =
// shared vertices) and positions: sharing an edge → false; sharing one vertex → only the
// edges opposite it are tested; else all six edge–triangle tests.
bool triangles_cross(const std::array<int, 3>& ta, const std::array<Vec3, 3>& pa,
                     const std::array<int, 3>& tb, const std::array<Vec3, 3>& pb);

}  // namespace tarsus
