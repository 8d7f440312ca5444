#pragma once
// Face-adjacent (6-neighbour) connectivity of a voxel grid.
#include <vector>

#include "tarsus/shape/voxel_grid.hpp"

namespace tarsus {

struct Connectivity {
  int component_count = 0;          // face-connected components of occupied voxels
  std::vector<int> labels;          // (grid.size()) component id per voxel, −1 if empty
  std::vector<int> component_sizes; // (component_count) voxels per component
  bool top_connected_to_bottom = false;  // some component touches layer j = 0 and j = ny−1
};

Connectivity analyze_connectivity(const VoxelGrid& grid);

// The voxels that hang from the top layer (face-connected to some voxel with j = 0);
// everything else would fall off a print and is dropped (DESIGN §1).
VoxelGrid keep_top_connected(const VoxelGrid& grid);

// True when the occupied voxels connect layer j = 0 to layer j = ny − 1.
bool spans_top_to_bottom(const VoxelGrid& grid);

}  // namespace tarsus
