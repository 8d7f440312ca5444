#pragma once
// The voxel file of `tarsus shape --voxels` (read by `tarsus fea --voxels` and
// `tarsus evaluate --voxels`):
//   {"dims": [nx, ny, nz], "voxel_size_m": h, "occupied": [[i, j, k], ...]}
// (i along x, j along the leg, k along z; voxel_grid.hpp), occupied voxels listed by j,
// then k, then i.
#include <string>

#include "tarsus/shape/voxel_grid.hpp"

namespace tarsus {

std::string voxel_grid_to_json(const VoxelGrid& grid);

// Validated fully (unknown or missing fields, dims in [1, 256], h in (0, 1] m, indices
// in range, no duplicates); problems throw InputError(source, field, problem).
VoxelGrid voxel_grid_from_json(const std::string& text, const std::string& source);

}  // namespace tarsus
