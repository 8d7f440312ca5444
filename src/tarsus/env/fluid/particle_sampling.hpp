#pragma once
// Placing particles: fluid blocks on a cubic lattice, boundary particles on box walls and
// on triangle-mesh surfaces (the leg). Boundary particles are offset `offset_m` into the
// solid so that the fluid's effective surface (half a spacing in front of the first fluid
// layer) coincides with the solid's real surface.
#include <vector>

#include "tarsus/core/vec.hpp"
#include "tarsus/shape/mesh.hpp"

namespace tarsus::fluid {

// Lattice points lo + spacing·(½ + i, ½ + j, ½ + k) inside [lo, hi] (cell centres).
std::vector<Vec3> fill_block(const Vec3& lo, const Vec3& hi, double spacing_m);

// Points on the surface of the box [lo, hi] on a regular lattice of about spacing_m
// (edges and corners once); open_top leaves the z = hi face out.
std::vector<Vec3> sample_box_surface(const Vec3& lo, const Vec3& hi, double spacing_m,
                                     bool open_top);

// Points covering the mesh surface at about spacing_m (barycentric lattice per triangle,
// then a greedy thinning that keeps points at least 0.75·spacing apart, in triangle order),
// each moved offset_m against its triangle's outward normal.
std::vector<Vec3> sample_mesh_surface(const TriangleMesh& mesh, double spacing_m,
                                      double offset_m);

}  // namespace tarsus::fluid
