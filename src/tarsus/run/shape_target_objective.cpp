#include "tarsus/run/shape_target_objective.hpp"

#include <chrono>

#include "tarsus/shape/voxelize.hpp"

namespace tarsus::run {

VoxelGrid rod_target(double radius_voxels) {
  VoxelGrid g;
  const double cx = g.nx() / 2.0, cz = g.nz() / 2.0;
  for (int j = 0; j < g.ny(); ++j)
    for (int k = 0; k < g.nz(); ++k)
      for (int i = 0; i < g.nx(); ++i) {
        const double dx = i + 0.5 - cx, dz = k + 0.5 - cz;
        g.set(i, j, k, dx * dx + dz * dz <= radius_voxels * radius_voxels);
      }
  return g;
}

ShapeTargetObjective::ShapeTargetObjective() : target_(rod_target()) {}

EvaluationRecord ShapeTargetObjective::evaluate(const Genome& genome, const EvalContext&) const {
  const auto t0 = std::chrono::steady_clock::now();
  EvaluationRecord r;
  const VoxelizeResult v = voxelize(genome);
  r.voxel_count = v.grid.count();
  r.occupancy_percent = v.grid.occupancy_percent();
  r.time_shape_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!v.top_connected_to_bottom) {
    r.status = EvalStatus::kRejected;
    r.reject_kind = "disconnected";
    r.reject_reason = "the voxels hanging from the top layer do not reach the bottom layer";
    return r;
  }
  int diff = 0;
  const auto& a = v.grid.cells();
  const auto& b = target_.cells();
  for (std::size_t i = 0; i < a.size(); ++i) diff += (a[i] != 0) != (b[i] != 0);
  r.status = EvalStatus::kOk;
  r.fitness = static_cast<double>(diff);
  return r;
}

}  // namespace tarsus::run
