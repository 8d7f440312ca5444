#pragma once
// Soil Contact Model (SCM) terrain: a height field over the container whose nodes carry
// Bekker–Wong pressure with elastic unloading and Janosi–Hanamoto shear (REFERENCES.md,
// Soil; Krenn & Hirzinger 2009 as implemented by Project Chrono's SCMTerrain).
//
// One step is a list of stages (STYLE 3):
//   transform   mesh vertices → world, per-triangle normal and z range
//   rasterize   downward-facing, submerged triangles into a z-buffer over the grid
//               (exact: per node the lowest body surface above it, barycentric in x,y)
//   classify    contact nodes: the body's lower surface below the plastic surface
//   patches     flood fill of contact nodes; 1/b = perimeter / (2·area) per patch
//   forces      SCM per node: elastic trial, Bekker yield, damping, shear; wrench sum
//   lateral     optional passive earth pressure on leading submerged faces (not in SCM)
// Grid nodes sit at x_i = −L_x/2 + i·δ, y_j = −L_y/2 + j·δ; node area δ².
// Hot per-node state is structure-of-arrays; scratch arrays are sized in the constructor
// and set_body, so step() allocates nothing.
#include <cstdint>
#include <vector>

#include "tarsus/env/environment.hpp"
#include "tarsus/env/soil/soil_params.hpp"

namespace tarsus::soil {

struct ScmGridOptions {
  double spacing_m = 0.0025;      // δ, ≤ 2.5 mm for 5 mm voxel legs (DESIGN §3)
  double size_x_m = 0.36;         // container, centred on the origin
  double size_y_m = 0.24;
  double depth_m = 0.07;          // material depth (reported; SCM has no floor)
};

// Per-step diagnostics (cheap; filled by step()).
struct ScmStepStats {
  int touched_nodes = 0;     // nodes under a submerged downward-facing triangle
  int contact_nodes = 0;     // nodes carrying load
  int patches = 0;
  int triangles_rasterized = 0;
  double max_pressure_pa = 0.0;
  double max_sinkage_m = 0.0;
  double last_patch_b_m = 0.0;  // b of the largest patch (m)
  double contact_area_m2 = 0.0;
};

// Accumulated wall time per stage (seconds), when profiling is on.
struct ScmStageTimes {
  double transform_s = 0, rasterize_s = 0, classify_s = 0, patches_s = 0, forces_s = 0,
         lateral_s = 0;
  long steps = 0;
};

class ScmTerrain final : public Environment {
 public:
  ScmTerrain(SoilParams params, ScmGridOptions grid = {});

  std::string name() const override { return "soil"; }
  void set_body(const TriangleMesh& mesh) override;
  void reset() override;
  StepStatus step(const BodyState& state, double dt_s, Wrench& wrench) override;
  bool height_field(HeightField& out) const override;
  double max_contact_pressure_pa() const override { return stats_.max_pressure_pa; }

  const SoilParams& params() const { return params_; }
  const ScmGridOptions& grid() const { return grid_; }
  const ScmStepStats& last_stats() const { return stats_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  double node_x(int i) const { return x0_ + i * grid_.spacing_m; }
  double node_y(int j) const { return y0_ + j * grid_.spacing_m; }
  // Node state by flat index k = j·nx + i.
  double plastic_sinkage_m(int k) const { return s_plastic_[static_cast<std::size_t>(k)]; }
  double height_m(int k) const { return -s_plastic_[static_cast<std::size_t>(k)]; }
  double max_plastic_sinkage_m() const;
  double total_plastic_volume_m3() const;
  // Stage timing (steady_clock around each stage); off by default.
  void set_profiling(bool on) { profiling_ = on; }
  const ScmStageTimes& stage_times() const { return times_; }

 private:
  void transform(const BodyState& state);
  void rasterize();
  void classify();
  void patches();
  void forces(const BodyState& state, double dt_s, Wrench& wrench);
  void lateral(const BodyState& state, Wrench& wrench);

  SoilParams params_;
  ScmGridOptions grid_;
  int nx_ = 0, ny_ = 0;
  double x0_ = 0.0, y0_ = 0.0, inv_spacing_ = 0.0, node_area_ = 0.0;
  double tan_phi_ = 0.0;

  // Persistent node state (nx·ny), SoA.
  std::vector<double> s_plastic_;     // plastic sinkage below z = 0 (node height = −s_plastic)
  std::vector<double> sigma_yield_;   // Pa, highest pressure reached (yield memory)
  std::vector<double> slip_;          // accumulated shear displacement j (m)
  std::vector<double> sigma_;         // last contact pressure (Pa), for export
  std::vector<std::uint32_t> last_contact_step_;  // step index of the last contact (slip reset)

  // Per-step scratch (nx·ny), valid where stamp_ == epoch_.
  std::vector<std::uint32_t> stamp_;
  std::vector<double> zbody_;         // lowest body surface above the node (world z)
  std::vector<std::int32_t> patch_;   // patch id of contact nodes, −1 otherwise
  std::vector<std::int32_t> touched_; // indices of stamped nodes (first touched_count_)
  std::vector<std::int32_t> stack_;   // flood-fill stack
  std::vector<double> patch_inv_b_;   // per patch 1/b (1/m)
  int touched_count_ = 0;
  std::uint32_t epoch_ = 0;
  std::uint32_t step_index_ = 0;

  // Body (mesh frame) and its world transform, SoA.
  std::vector<double> mx_, my_, mz_;  // mesh vertices
  std::vector<double> wx_, wy_, wz_;  // world vertices
  std::vector<std::int32_t> ta_, tb_, tc_;
  std::vector<double> tnx_, tny_, tnz_, tarea_;  // world unit normal and area per triangle
  std::vector<double> tzmin_;
  Vec3 origin_ = Vec3::Zero();

  ScmStepStats stats_;
  bool profiling_ = false;
  ScmStageTimes times_;
};

}  // namespace tarsus::soil
