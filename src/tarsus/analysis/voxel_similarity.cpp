#include "tarsus/analysis/voxel_similarity.hpp"

#include "tarsus/core/error.hpp"

namespace tarsus::analysis {

VoxelSimilarity voxel_similarity(const VoxelGrid& a, const VoxelGrid& b) {
  if (a.nx() != b.nx() || a.ny() != b.ny() || a.nz() != b.nz())
    throw InputError("voxel similarity", "grid", "grids of different dimensions cannot be compared");
  VoxelSimilarity s;
  const auto& ca = a.cells();
  const auto& cb = b.cells();
  std::size_t agree = 0;
  for (std::size_t i = 0; i < ca.size(); ++i) {
    const bool x = ca[i] != 0, y = cb[i] != 0;
    agree += x == y ? 1 : 0;
    s.both += x && y ? 1 : 0;
    s.either += x || y ? 1 : 0;
  }
  s.agreement_percent = ca.empty() ? 100.0 : 100.0 * static_cast<double>(agree) / static_cast<double>(ca.size());
  s.jaccard = s.either == 0 ? 1.0 : static_cast<double>(s.both) / s.either;
  return s;
}

}  // namespace tarsus::analysis
