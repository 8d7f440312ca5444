#pragma once
// Quadric-error mesh simplification (Garland & Heckbert 1997, "Surface simplification
// using quadric error metrics") by halfedge collapse, for closed oriented 2-manifolds.
//
// The same rules as OpenMesh's DecimaterT with ModQuadricT + ModNormalFlippingT: a
// collapse u → v moves nothing (v keeps its position, so e.g. a flat mounting face stays
// flat); its cost is (Q_u + Q_v)(v), Q the sum of the fundamental quadrics of the planes
// of the faces around a vertex; a collapse is legal only if it keeps the surface a
// manifold (link condition: u and v share exactly the two vertices opposite their edge,
// and neither of those has valence 3) and no remaining face turns by more than
// max_normal_deviation_deg or degenerates. The cheapest legal collapse goes first (ties
// broken by vertex indices: deterministic).
//
// Self-intersection guard (prevent_self_intersection, not in OpenMesh): a collapse is also
// illegal when a face it moves would cross another face (self_intersection.hpp's pair
// test against the faces near it, found in a uniform grid of face boxes kept up to date as
// faces move). Without it, collapses on one side of a thin gap or a narrow fork push
// faces through the facing surface: 24 of 40 random legs self-intersected after
// decimation to 10 %, none of their undecimated smoothed surfaces did. A collapse that
// passes the other rules never needs the guard on a mesh without near-contacts, so those
// meshes come out unchanged.
//
// Written here because OpenMesh 9's DecimaterT spent ~150 ms per 4 500-face leg (its
// is_collapse_ok allocates on every call; measured with callgrind), against a 10 ms budget
// for the whole genome → STL pipeline. decimate_openmesh() keeps the library path for
// comparison.
#include <cstddef>

#include "tarsus/shape/mesh.hpp"

namespace tarsus {

struct DecimateOptions {
  std::size_t target_faces = 0;
  double max_normal_deviation_deg = 60.0;
  // Vertices with y == 0 exactly (the leg's mounting face) only collapse into vertices
  // that also have y == 0, so the face stays where the bracket and the joint axis are.
  bool lock_top_plane = true;
  // Refuse collapses that make a face cross another (see above).
  bool prevent_self_intersection = true;
};

// Returns the simplified mesh (unused vertices removed). Stops early when no legal
// collapse is left.
TriangleMesh decimate_quadric(const TriangleMesh& mesh, const DecimateOptions& opt);

// The same through OpenMesh (DecimaterT, ModQuadricT, ModNormalFlippingT).
TriangleMesh decimate_openmesh(const TriangleMesh& mesh, const DecimateOptions& opt);

}  // namespace tarsus
