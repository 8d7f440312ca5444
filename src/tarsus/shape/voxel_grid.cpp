#include "tarsus/shape/voxel_grid.hpp"

#include <numeric>

namespace tarsus {

int VoxelGrid::count() const {
  return static_cast<int>(std::accumulate(cells_.begin(), cells_.end(), std::size_t{0}));
}

}  // namespace tarsus
