#include "tarsus/env/gravel/validation.hpp"

#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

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
                              "default step t_c/24; < 3 % at half the step");
}

ValidationResult repose_case() {
  ReposeOptions o;
  o.material = gravel_preset("gravel-8mm");
  const ReposeResult r = repose(o);
  // Pass band 30–45°: reference 37.5°, tolerance 7.5/37.5 relative.
  ValidationResult v = make_relative_result("gravel/repose/gravel-8mm", "angle_deg", r.angle_deg,
                                            37.5, 7.5 / 37.5,
                                            "REFERENCES.md: loose dry gravel 30–45°");
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "band 30–45°; pour of %zu grains, heap %.0f mm high, base radius %.0f mm, "
                "quadrant spread %.1f°",
                r.particles, 1e3 * r.peak_height_m, 1e3 * r.base_radius_m, r.angle_spread_deg);
  v.note = buf;
  return v;
}

// Bed of the drag-vs-depth cases: deeper than the default (90 mm, so the deepest plate at
// 60 mm = 7.5 d stays 3 d off the floor) and longer along the drag (the failure wedge ahead
// of the plate must not reach the wall). Its own cache entry: the validation never rebuilds
// the default bed.
BedSpec deep_bed() {
  BedSpec s;
  s.material = gravel_preset("gravel-8mm");
  s.container_x_m = 0.30;
  s.container_y_m = 0.14;
  s.depth_m = 0.09;
  return s;
}

probes::PlateDragOptions drag_options(double depth_m, double width_m, double distance_m) {
  probes::PlateDragOptions o;
  o.depth_m = depth_m;
  o.width_m = width_m;
  o.distance_m = distance_m;
  return o;
}

// The drag of one run is one realisation of the packing ahead of the plate: runs whose
// plate is shifted sideways by a fraction of a grain (different grains meet its edges)
// spread by about 9 % (standard deviation; 40 mm plate at 30 mm, five runs, 2026-12-17),
// so every drag below is the mean over lanes y = ±1, ±3, … mm (2 mm = d/4 apart), with its
// standard error.
struct LaneDrag {
  double mean_n = 0.0;
  double se_n = 0.0;  // standard error of the mean over lanes
};

LaneDrag lane_drag(GravelEnvironment& env, double depth_m, double width_m, int lanes) {
  std::vector<double> f;
  for (int k = 0; k < lanes; ++k) {
    env.reset();
    probes::PlateDragOptions o = drag_options(depth_m, width_m, 0.08);
    o.offset_y_m = 1e-3 * (2.0 * k - (lanes - 1));
    f.push_back(probes::plate_drag(env, o).mean_drag_n);
  }
  LaneDrag r;
  for (double v : f) r.mean_n += v;
  r.mean_n /= double(lanes);
  if (lanes > 1) {
    double ss = 0.0;
    for (double v : f) ss += (v - r.mean_n) * (v - r.mean_n);
    r.se_n = std::sqrt(ss / double(lanes - 1) / double(lanes));
  }
  return r;
}

std::vector<ValidationResult> drag_cases() {
  std::vector<ValidationResult> out;
  GravelEnvironmentOptions eo;
  eo.bed = deep_bed();
  GravelEnvironment env(eo);
  // ζ from vertical intrusion of a horizontal plate (40 mm, to 30 mm).
  const IntrusionResult in = plate_intrusion(env);
  // Drag of a vertical plate (40 mm wide, 80 mm) at 2.5–7.5 grain diameters, 3 lanes each.
  const double width = 0.04;
  const std::vector<double> depths = {0.02, 0.03, 0.045, 0.06};
  std::vector<double> drag;
  std::string list;
  for (double d : depths) {
    const LaneDrag ld = lane_drag(env, d, width, 3);
    drag.push_back(ld.mean_n);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s%.0f mm %.2f±%.2f N", list.empty() ? "" : ", ", 1e3 * d,
                  ld.mean_n, ld.se_n);
    list += buf;
  }
  const double b = fit_power_exponent(depths, drag);
  ValidationResult e = make_relative_result("gravel/plate-drag/depth-exponent", "exponent", b,
                                            2.0, 0.15, "REFERENCES.md (RFT, Li et al. 2013)");
  e.note = "F ∝ D^b over 20–60 mm = 2.5–7.5 d (bed 0.30×0.14×0.09 m, mean of 3 lanes): " + list;
  out.push_back(e);
  const double rft = rft_vertical_plate_drag_n(in.zeta, width, 0.03);
  ValidationResult f = make_relative_result("gravel/plate-drag/rft-30mm", "drag_n", drag[1], rft,
                                            1.0, "Li, Zhang, Goldman 2013 (ζ from intrusion)");
  // Factor-2 band: error measured as |log2(measured/reference)|.
  f.error = (drag[1] > 0.0 && rft > 0.0) ? std::abs(std::log2(drag[1] / rft)) : 1e9;
  f.pass = f.error <= 1.0;
  char buf[96];
  std::snprintf(buf, sizeof buf, "zeta %.3f from intrusion; error = |log2(measured/RFT)|",
                in.zeta);
  f.note = buf;
  out.push_back(f);
  return out;
}

// Mean drag of the 40 mm plate at 30 mm in the deep bed (the RFT case) over 8 lanes;
// contact: another material for the run (the same packing, re-settled with it); dt_s > 0:
// contact step. (Until 2026-12-12 a small bed, 0.16 × 0.10 × 0.05 m with the plate at
// 25 mm: its floor 3 d under the plate and walls 4 d beside it jam the flow, and a jammed
// drag is elastic, set by E: with the time-step defect fixed it moved 29 % when E was
// halved. Until 2026-12-17 one lane: its realisation spread, ~9 %, was most of the 10 %.)
constexpr int kSensitivityLanes = 8;

LaneDrag sensitivity_drag(const std::optional<GravelParams>& contact, double dt_s) {
  GravelEnvironmentOptions eo;
  eo.bed = deep_bed();
  eo.contact_material = contact;
  eo.contact_dt_s = dt_s;
  GravelEnvironment env(eo);
  return lane_drag(env, 0.03, 0.04, kSensitivityLanes);
}

std::vector<ValidationResult> sensitivity_cases() {
  const GravelParams base = gravel_preset("gravel-8mm");
  GravelEnvironmentOptions eo;
  eo.bed = deep_bed();
  const double dt = GravelEnvironment(eo).contact_dt_s();
  GravelParams half_e = base;
  half_e.youngs_modulus_pa = 0.5 * base.youngs_modulus_pa;
  const LaneDrag f0 = sensitivity_drag(std::nullopt, 0.0);
  const LaneDrag f_dt = sensitivity_drag(std::nullopt, 0.5 * dt);
  const LaneDrag f_e = sensitivity_drag(half_e, 0.0);
  const char* src = "REFERENCES.md (Gravel): results must not change materially when E or dt "
                    "is changed by 2×";
  char buf[260];
  ValidationResult a = make_relative_result("gravel/sensitivity/half-dt", "drag_n", f_dt.mean_n,
                                            f0.mean_n, 0.10, src);
  std::snprintf(buf, sizeof buf,
                "40 mm plate at 30 mm, bed 0.30×0.14×0.09 m, mean of %d lanes; dt %.3g s: "
                "%.2f±%.2f N, dt %.3g s: %.2f±%.2f N (± standard errors)",
                kSensitivityLanes, dt, f0.mean_n, f0.se_n, 0.5 * dt, f_dt.mean_n, f_dt.se_n);
  a.note = buf;
  ValidationResult b = make_relative_result("gravel/sensitivity/half-E", "drag_n", f_e.mean_n,
                                            f0.mean_n, 0.10, src);
  std::snprintf(buf, sizeof buf,
                "same packing re-settled with E 2.5e7 Pa (step from its stiffness), mean of "
                "%d lanes: %.2f±%.2f N (base %.2f±%.2f N)",
                kSensitivityLanes, f_e.mean_n, f_e.se_n, f0.mean_n, f0.se_n);
  b.note = buf;
  return {a, b};
}

}  // namespace

std::vector<ValidationCase> gravel_validation_cases() {
  return {
      {"gravel/hertz", "gravel", true, [] { return std::vector<ValidationResult>{resting_overlap()}; }},
      {"gravel/restitution", "gravel", true, [] { return std::vector<ValidationResult>{restitution()}; }},
      {"gravel/repose", "gravel", false, [] { return std::vector<ValidationResult>{repose_case()}; }},
      {"gravel/plate-drag", "gravel", false, [] { return drag_cases(); }},
      {"gravel/sensitivity", "gravel", false, [] { return sensitivity_cases(); }},
  };
}

}  // namespace tarsus::gravel
