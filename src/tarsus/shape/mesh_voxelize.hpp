#pragma once
// Closed triangle mesh → VoxelGrid, the inverse direction of surface.hpp, for legs that
// come as meshes (tarsus evaluate --mesh, the stock legs of baselines/).
//
// Voxel (i, j, k) is full when its centre lies inside the mesh. Inside is decided by the
// winding number along the ray through the centre parallel to +y: each triangle that the
// ray crosses adds sign(n_y) with n the outward normal (−1 entering, +1 leaving, counted
// from −∞), and the centre is inside when the sum below it is non-zero. This is exact for
// a closed, consistently oriented mesh and also right for nested or touching shells, where
// plain crossing parity is not. The ray is offset from the voxel centre by ~10⁻⁹ m so it
// never passes exactly through an edge or vertex of a mesh built on round coordinates.
#include "tarsus/shape/mesh.hpp"
#include "tarsus/shape/voxel_grid.hpp"
#include "tarsus/shape/voxelize.hpp"

namespace tarsus {

// mesh: metres, grid frame (voxel_grid.hpp). Uses opt.nx, ny, nz and voxel_size_m.
VoxelGrid voxelize_mesh(const TriangleMesh& mesh, const VoxelizeOptions& opt = {});

}  // namespace tarsus
