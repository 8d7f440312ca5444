#include "tarsus/sim/evaluate.hpp"

#include <chrono>

#include "tarsus/fea/screen.hpp"
#include "tarsus/robot/dynamics.hpp"
#include "tarsus/shape/mass_properties.hpp"

namespace tarsus {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void reject(EvaluationRecord& r, const char* kind, std::string reason) {
  r.status = EvalStatus::kRejected;
  r.reject_kind = kind;
  r.reject_reason = std::move(reason);
  r.fitness = std::numeric_limits<double>::infinity();
}

// The pipeline after the voxels: out.grid holds what hangs from the top. leg_mesh: the
// leg's own surface for the stride (a user's mesh), or null to build it from the voxels.
void evaluate_from_grid(GenomeEvaluation& out, bool top_connected_to_bottom,
                        const TriangleMesh* leg_mesh, Clock::time_point t0,
                        const EvaluationConfig& config, Environment& env) {
  EvaluationRecord& r = out.record;
  r.voxel_count = out.grid.count();
  r.occupancy_percent = out.grid.occupancy_percent();
  if (r.voxel_count == 0) {
    r.time_shape_s = since(t0);
    reject(r, "empty", "no voxel hangs from the top layer");
    return;
  }
  if (!top_connected_to_bottom) {
    r.time_shape_s = since(t0);
    reject(r, "disconnected", "the voxels that hang from the top layer do not reach the bottom layer");
    return;
  }
  out.mesh = leg_mesh != nullptr ? *leg_mesh : build_surface(out.grid, config.surface).mesh;
  r.time_shape_s = since(t0);
  if (out.mesh.empty()) {
    reject(r, "empty", "the surface mesh has no faces");
    return;
  }

  // FEA screen.
  t0 = Clock::now();
  if (config.fea_loads) {
    const fea::LoadCase loads = fea::load_case_from_environment(*config.fea_loads, out.grid);
    const fea::ScreenResult screen = fea::screen_leg(out.grid, config.material, loads);
    out.fea_screened = true;
    r.time_fea_s = since(t0);
    if (!screen.survives) {
      reject(r, "structure",
             "FEA screen (" + config.fea_loads->environment + " loads): " + screen.reason);
      return;
    }
  }

  // Stride.
  t0 = Clock::now();
  const LegModel& model = config.robot;
  // A user's own mesh is the leg itself: its mass comes from the mesh, not the 5 mm voxels.
  const MassProperties mp = model.tibia_mass_from_mesh || leg_mesh != nullptr
                                ? mass_properties(out.mesh, model.tibia_density_kg_m3)
                                : mass_properties(out.grid, model.tibia_density_kg_m3);
  out.tibia = tibia_link_inertia(mp.mass_kg, mp.com_m, mp.inertia_kgm2, model);
  out.stride = evaluate_stride(out.mesh, out.tibia, model, config.gait, env, config.stride);
  r.time_sim_s = since(t0);
  const StrideResult& s = out.stride;
  r.torque_mean_nm = s.torque_mean_nm;
  r.env_torque_mean_nm = s.env_torque_mean_nm;
  r.joints = s.joints;
  if (!s.ok) {
    reject(r, "unstable", s.reject_reason);
    return;
  }
  r.status = EvalStatus::kOk;
  r.fitness = study_fitness(r.torque_mean_nm, r.occupancy_percent);
}

}  // namespace

GenomeEvaluation evaluate_genome_detailed(const Genome& genome, const EvaluationConfig& config,
                                          Environment& env) {
  GenomeEvaluation out;
  // Shape: voxels that hang from the top, then the printable surface.
  const auto t0 = Clock::now();
  VoxelizeResult vox = voxelize(genome, config.voxelize);
  out.grid = std::move(vox.grid);
  evaluate_from_grid(out, vox.top_connected_to_bottom, nullptr, t0, config, env);
  return out;
}

GenomeEvaluation evaluate_leg_detailed(const VoxelGrid& grid, const TriangleMesh* leg_mesh,
                                       const EvaluationConfig& config, Environment& env) {
  GenomeEvaluation out;
  const auto t0 = Clock::now();
  out.grid = keep_top_connected(grid);
  out.dropped_voxels = grid.count() - out.grid.count();
  evaluate_from_grid(out, spans_top_to_bottom(out.grid), leg_mesh, t0, config, env);
  return out;
}

EvaluationRecord evaluate_genome(const Genome& genome, const EvaluationConfig& config,
                                 Environment& env) {
  return evaluate_genome_detailed(genome, config, env).record;
}

}  // namespace tarsus
