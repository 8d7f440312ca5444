#pragma once
// Voxel-level similarity of two legs on the same grid (the study's "percentage of
// similarly occupied voxels", DESIGN §2):
//   agreement = 100 · |{cells c : A(c) = B(c)}| / N      (N = all cells, 8192 for 16×32×16;
//                                                         both full or both empty)
//   jaccard   = |A ∩ B| / |A ∪ B|                         (full cells only; 1 when both empty)
// Agreement counts shared empty space, so two small legs agree highly; Jaccard does not.
#include "tarsus/shape/voxel_grid.hpp"

namespace tarsus::analysis {

struct VoxelSimilarity {
  double agreement_percent = 0.0;  // 0–100
  double jaccard = 0.0;            // 0–1
  int both = 0, either = 0;        // |A ∩ B|, |A ∪ B|
};

// Throws InputError when the grids have different dimensions.
VoxelSimilarity voxel_similarity(const VoxelGrid& a, const VoxelGrid& b);

}  // namespace tarsus::analysis
