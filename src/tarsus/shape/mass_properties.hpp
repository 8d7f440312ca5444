#pragma once
// Mass properties of a solid: volume, mass, centre of mass and inertia tensor about the
// centre of mass (axes of the grid frame), for a homogeneous material.
#include "tarsus/core/vec.hpp"
#include "tarsus/shape/mesh.hpp"
#include "tarsus/shape/voxel_grid.hpp"

namespace tarsus {

inline constexpr double kPlaDensityKgM3 = 1240.0;  // DESIGN §3

struct MassProperties {
  double volume_m3 = 0.0;
  double mass_kg = 0.0;
  Vec3 com_m = Vec3::Zero();
  Mat3 inertia_kgm2 = Mat3::Zero();  // about com_m, grid-frame axes
};

// From a closed, outward-oriented triangle surface in metres (divergence theorem: a sum
// of signed tetrahedra from a reference point; tetrahedron moments as in Tonon 2004,
// "Explicit exact formulas for the 3-D tetrahedron inertia tensor").
MassProperties mass_properties(const TriangleMesh& mesh, double density_kg_m3 = kPlaDensityKgM3);

// From the voxels: each full voxel a solid cube of side h.
MassProperties mass_properties(const VoxelGrid& grid, double density_kg_m3 = kPlaDensityKgM3);

}  // namespace tarsus
