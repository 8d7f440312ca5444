#include "tarsus/env/gravel/validation.hpp"

#include <cmath>

#include "tarsus/env/gravel/probes.hpp"
#include "tarsus/env/probes.hpp"

namespace tarsus::gravel {
namespace {

const char* kRefDem = "Hertz 1882 / REFERENCES.md (Gravel)";

ValidationResult resting_overlap() {
  DemWorld w(DemMaterial{}, DemBox{-0.05, 0.05, -0.05, 0.05, 0.0, 0.1}, DemSettings{});
  const double r = 0.004;
  w.add_particle(Vec3(0, 0, r), r);
  const double dt = w.default_time_step_s();
  for (int k = 0; k < int(0.3 / dt); ++k) w.step(dt);
  const double delta_ref =
      std::pow(w.mass(0) * 9.81 / (4.0 / 3.0 * w.wall_law().e_star_pa * std::sqrt(r)), 2.0 / 3.0);
  return make_relative_result("gravel/hertz/resting-overlap", "overlap_m", r - w.position(0).z(),
                              delta_ref, 0.005, kRefDem);
}

ValidationResult restitution() {
  DemSettings s;
  s.gravity_mps2 = Vec3::Zero();
  DemWorld w(DemMaterial{}, DemBox{-0.05, 0.05, -0.05, 0.05, 0.0, 0.1}, s);
  const double r = 0.004;
  w.add_particle(Vec3(0, 0, r + 1e-4), r, Vec3(0, 0, -0.5));
  const double dt = w.default_time_step_s();
  for (int k = 0; k < 20000 && (w.velocity(0).z() < 0 || w.position(0).z() < r); ++k) w.step(dt);
  return make_relative_result("gravel/restitution/floor-0.5mps", "restitution",
                              w.velocity(0).z() / 0.5, 0.3, 0.07, "DESIGN §3 (e = 0.3)",
                              "default step t_c/12; < 3 % at half the step");
}

ValidationResult repose_case() {
  ReposeOptions o;
  o.material = gravel_preset("gravel-8mm");
  const ReposeResult r = repose(o);
  ValidationResult v = make_relative_result("gravel/repose/gravel-8mm", "angle_deg", r.angle_deg,
                                            37.5, 7.5 / 37.5,
                                            "REFERENCES.md: loose dry gravel 30–45°");
  v.note = "pass band 30–45°; column of " + std::to_string(r.particles) + " grains";
  return v;
}

GravelEnvironmentOptions default_env() { return GravelEnvironmentOptions{}; }

std::vector<ValidationResult> drag_cases() {
  std::vector<ValidationResult> out;
  GravelEnvironment env(default_env());
  // ζ from vertical intrusion of a horizontal plate.
  env.reset();
  const IntrusionResult in = plate_intrusion(env);
  // Drag of a vertical plate (50 mm wide) at several depths.
  const std::vector<double> depths = {0.015, 0.02, 0.03, 0.04};
  std::vector<double> drag;
  for (double d : depths) {
    env.reset();
    probes::PlateDragOptions o;
    o.depth_m = d;
    drag.push_back(probes::plate_drag(env, o).mean_drag_n);
  }
  const double b = fit_power_exponent(depths, drag);
  ValidationResult e = make_relative_result("gravel/plate-drag/depth-exponent", "exponent", b,
                                            2.0, 0.15, "REFERENCES.md (RFT, Li et al. 2013)");
  e.note = "depths 15–40 mm = 1.9–5 grain diameters: a smaller exponent is expected here";
  out.push_back(e);
  const double rft = rft_vertical_plate_drag_n(in.zeta, 0.05, 0.03);
  ValidationResult f = make_relative_result("gravel/plate-drag/rft-30mm", "drag_n", drag[2], rft,
                                            1.0, "Li, Zhang, Goldman 2013 (ζ from intrusion)");
  // Factor-2 band: error measured as |log2(measured/reference)|.
  f.error = (drag[2] > 0.0 && rft > 0.0) ? std::abs(std::log2(drag[2] / rft)) : 1e9;
  f.pass = f.error <= 1.0;
  f.note = "zeta " + std::to_string(in.zeta) + "; error = |log2(measured/RFT)|";
  out.push_back(f);
  return out;
}

}  // namespace

std::vector<ValidationCase> gravel_validation_cases() {
  return {
      {"gravel/hertz", "gravel", true, [] { return std::vector<ValidationResult>{resting_overlap()}; }},
      {"gravel/restitution", "gravel", true, [] { return std::vector<ValidationResult>{restitution()}; }},
      {"gravel/repose", "gravel", false, [] { return std::vector<ValidationResult>{repose_case()}; }},
      {"gravel/plate-drag", "gravel", false, [] { return drag_cases(); }},
  };
}

}  // namespace tarsus::gravel
