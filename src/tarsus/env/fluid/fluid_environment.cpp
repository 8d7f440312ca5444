#include "tarsus/env/fluid/fluid_environment.hpp"

#include <cmath>
#include <utility>

#include "tarsus/core/error.hpp"
#include "tarsus/env/fluid/particle_sampling.hpp"

namespace tarsus::fluid {

FluidEnvironment::FluidEnvironment(FluidParams params, TankSpec tank, std::string cache_dir)
    : params_(std::move(params)), tank_(tank), scene_(make_tank_scene(params_, tank_)),
      solver_(params_, scene_.domain_lo, scene_.domain_hi) {
  validate_fluid(params_, "fluid");
  relaxed_ = relaxed_tank(params_, tank_, cache_dir, &from_cache_);
  solver_.set_static_boundary(scene_.walls);
  reset();
}

void FluidEnvironment::set_body(const TriangleMesh& mesh) {
  solver_.set_body(sample_mesh_surface(mesh, params_.spacing_m,
                                       params_.boundary_offset * params_.spacing_m));
}

void FluidEnvironment::reset() {
  solver_.set_fluid(relaxed_);
  Vec3 j, l;
  solver_.take_body_impulse(j, l);
  solver_.reset_stage_times();
  stats_ = {};
}

StepStatus FluidEnvironment::step(const BodyState& state, double dt_s, Wrench& wrench) {
  StepStatus status;
  solver_.set_body_motion(state.pose, state.linear_velocity_mps, state.angular_velocity_radps);
  const double dt_cfl = solver_.stable_dt();
  const int n = std::max(1, static_cast<int>(std::ceil(dt_s / dt_cfl - 1e-9)));
  const double h = dt_s / n;
  for (int k = 0; k < n; ++k) {
    solver_.step(h);
    const StepStats& s = solver_.last_stats();
    stats_.density_iterations += s.density_iterations;
    stats_.divergence_iterations += s.divergence_iterations;
    stats_.escaped += s.escaped;
    if (!s.finite) {
      status.ok = false;
      status.reason = "fluid: non-finite particle state (SPH blow-up)";
      break;
    }
    if (s.max_speed_mps > 50.0) {
      status.ok = false;
      status.reason = "fluid: particle speed " + format_number(s.max_speed_mps) +
                      " m/s > 50 m/s (SPH blow-up)";
      break;
    }
  }
  ++stats_.control_steps;
  stats_.sub_steps += n;
  stats_.simulated_s += dt_s;
  Vec3 j, l;
  solver_.take_body_impulse(j, l);
  wrench.force_n = j / dt_s;
  wrench.torque_nm = l / dt_s;
  if (!wrench.force_n.allFinite() || !wrench.torque_nm.allFinite()) {
    status.ok = false;
    status.reason = "fluid: non-finite wrench";
  }
  return status;
}

}  // namespace tarsus::fluid
