#pragma once
// The water environment (DESIGN §3): a relaxed DFSPH tank (tank.hpp, cached) with the leg
// as kinematic Akinci boundary particles sampled from its mesh surface. One control step
// of dt is split into equal sub-steps no longer than the CFL step (dt itself when the CFL
// allows); the wrench is the fluid's impulse on the leg over the control step divided by dt.
// On the first step after reset() the fluid inside the leg at its starting pose, and any
// closer than d0 to its boundary particles, is removed (carved): left in place it is expelled
// at up to ~20 m/s, which cut the CFL step to ~0.1 ms and put a spurious impulse on the leg.
#include <string>
#include <vector>

#include "tarsus/env/environment.hpp"
#include "tarsus/env/fluid/dfsph_solver.hpp"
#include "tarsus/env/fluid/fluid_params.hpp"
#include "tarsus/env/fluid/tank.hpp"

namespace tarsus::fluid {

struct FluidEnvStats {
  long long control_steps = 0;
  long long sub_steps = 0;
  long long density_iterations = 0;
  long long divergence_iterations = 0;
  long long solved_particle_steps = 0;  // Σ over sub-steps of the fluid solved (active window)
  double simulated_s = 0.0;
  int escaped = 0;
  double mean_dt_s() const { return sub_steps ? simulated_s / static_cast<double>(sub_steps) : 0; }
  double mean_solved() const {
    return sub_steps ? static_cast<double>(solved_particle_steps) / static_cast<double>(sub_steps) : 0;
  }
};

class FluidEnvironment final : public Environment {
 public:
  // cache_dir: see relaxed_tank() (empty: default, "-": no cache).
  FluidEnvironment(FluidParams params, TankSpec tank = {}, std::string cache_dir = {});

  std::string name() const override { return "fluid"; }
  void set_body(const TriangleMesh& mesh) override;
  void reset() override;
  StepStatus step(const BodyState& state, double dt_s, Wrench& wrench) override;
  // The fluid particles (radius half the spacing; boundary particles left out).
  bool particles(ParticleSet& out) const override;

  const DfsphSolver& solver() const { return solver_; }
  const FluidEnvStats& stats() const { return stats_; }
  bool tank_from_cache() const { return from_cache_; }
  // Fluid particles removed by the carve of the current evaluation.
  std::size_t carved() const { return carved_; }
  const FluidParams& params() const { return params_; }
  const TankSpec& tank() const { return tank_; }

 private:
  FluidParams params_;
  TankSpec tank_;
  TankScene scene_;
  std::vector<Vec3> relaxed_;
  DfsphSolver solver_;
  FluidEnvStats stats_;
  bool from_cache_ = false;
  TriangleMesh mesh_;           // body frame
  std::vector<Vec3> body_pts_;  // boundary particles, body frame
  bool carve_pending_ = false;
  std::size_t carved_ = 0;
  void carve(const Eigen::Isometry3d& pose);
};

}  // namespace tarsus::fluid
