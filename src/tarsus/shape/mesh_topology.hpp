#pragma once
// Topological checks on an indexed triangle mesh.
#include "tarsus/shape/mesh.hpp"

namespace tarsus {

// True when the mesh is a closed, consistently oriented 2-manifold: no degenerate
// triangles (repeated indices) or out-of-range indices, every vertex used, every
// undirected edge used by exactly two triangles in opposite directions, and the link of
// every vertex a single closed fan (one cycle).
bool is_closed_oriented_manifold(const TriangleMesh& mesh);

// Euler characteristic V − E + F (meaningful for a closed manifold: 2 − 2g per shell).
long euler_characteristic(const TriangleMesh& mesh);

// Number of edge-connected shells.
int shell_count(const TriangleMesh& mesh);

}  // namespace tarsus
