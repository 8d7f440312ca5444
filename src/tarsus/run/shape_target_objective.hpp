#pragma once
// "shape-target": a real, cheap objective for tests and demos — NOT an environment.
// The genome is voxelised exactly as for a stride evaluation (shape/voxelize: y-scaled,
// floating pieces dropped); a leg whose top does not reach the bottom is rejected
// ("disconnected"). The fitness is the number of voxels that differ from a target shape
// (a vertical rod of radius 2.5 voxels on the grid's centre line, top to bottom),
// i.e. the Hamming distance |grid XOR target|; 0 would be a perfect match.
#include "tarsus/run/objective.hpp"
#include "tarsus/shape/voxel_grid.hpp"

namespace tarsus::run {

class ShapeTargetObjective : public Objective {
 public:
  ShapeTargetObjective();
  explicit ShapeTargetObjective(VoxelGrid target) : target_(std::move(target)) {}
  EvaluationRecord evaluate(const Genome& genome, const EvalContext& ctx) const override;
  bool thread_safe() const override { return true; }  // no mutable state
  const VoxelGrid& target() const { return target_; }

 private:
  VoxelGrid target_;
};

// The default target: a rod of `radius_voxels` around x = nx/2, z = nz/2 over all of y.
VoxelGrid rod_target(double radius_voxels = 2.5);

}  // namespace tarsus::run
