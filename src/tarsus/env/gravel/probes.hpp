#pragma once
// Gravel probes (DESIGN §6), used by `tarsus probe --env gravel`, the validation cases and
// the benchmarks.
#include <string>
#include <vector>

#include "tarsus/env/gravel/dem_world.hpp"
#include "tarsus/env/gravel/gravel_environment.hpp"

namespace tarsus::gravel {

// The bed of shared/anchors/liggghts-gravel-bed.in: a 0.30 × 0.16 m box, ~6 300 spheres of
// 8 mm (E 5e7, ν 0.3, e 0.3, μ 0.6, no rolling resistance) packed in the region
// 0.005–0.295 × 0.005–0.155 × 0.005–0.135 m at rest, dt 2e-5, settled for simulated_s.
struct BedBenchmarkOptions {
  double simulated_s = 1.0;
  double dt_s = 2e-5;
  bool sleep = true;  // our speed lever; false = every grain integrated every step
  double skin_m = 0.0;  // Verlet skin; 0 = DemWorld default (0.4 r)
};
struct BedBenchmarkResult {
  std::size_t particles = 0;
  double simulated_s = 0.0;
  double wall_s = 0.0;
  double cpu_s = 0.0;  // processor time (the one-core cost on a shared machine)
  long steps = 0;
  double particle_steps_per_s = 0.0;  // particles × steps / wall_s
  std::size_t awake_at_end = 0;
  double kinetic_energy_j = 0.0;
  DemTimers timers;
};
BedBenchmarkResult bed_benchmark(const BedBenchmarkOptions& opts = {});

// A leg-sized box (20 × 20 × 160 mm) moved through the default bed along a stride-like
// path: the foot tip sweeps x from −0.09 to +0.09 m and z(s) = −0.03 + 0.055·(1 − sin πs)
// over T = 3 s (DESIGN §3 profile: coxa yaw sweep, femur lift 30°), 1 ms control steps.
struct StrideResult {
  int steps = 0;
  double wall_s = 0.0;
  double cpu_s = 0.0;
  double mean_abs_force_n = 0.0;  // mean |F| over the stride
  double peak_force_n = 0.0;
  double mean_awake = 0.0;        // mean awake grains per control step
  std::size_t particles = 0;
  DemTimers timers;
};
StrideResult run_stride(GravelEnvironment& env, int steps = 3000);

// Angle of repose by a pour (the funnel method, as ISO 4324 and DEM practice: Zhou et al.
// 2002, Powder Technol. 125): grains are dropped from a small funnel region a few
// diameters above the top of the growing heap, on a rough floor (a carpet of fixed
// grains) in a box wide enough that the heap never reaches the walls, at a steady rate;
// then the heap settles until every grain sleeps. The angle comes from the heap's shape
// only: the top surface h(r) (highest grain top per radial bin of d/2, per azimuthal
// quadrant) is fitted by least squares on the flank: bins beyond the outermost one still at
// ≥ 0.8·peak (the cap, flat where the funnel feeds it, and the few-grain bins at the axis)
// with 0.2·peak < h < 0.8·peak (the toe of single grains excluded); angle_deg is the mean
// of the four quadrant fits, angle_spread_deg their max − min.
struct ReposeOptions {
  GravelParams material;
  int grains = 2500;                 // poured grains (heap ≈ 14 d in radius at 35°)
  double pour_rate_per_s = 800.0;    // grains per second
  double funnel_radius_d = 2.5;      // radius of the insertion disc, in diameters
  double drop_height_d = 2.0;        // insertion starts this far above the heap top
  double insert_speed_mps = 0.5;     // downward speed of a new grain
  double settle_max_s = 1.5;         // after the pour
  bool sleep = true;                 // false: every grain integrated (cross-check)
};
struct ReposeResult {
  double angle_deg = 0.0;
  double angle_spread_deg = 0.0;  // max − min over the four quadrants
  double peak_height_m = 0.0;
  double base_radius_m = 0.0;     // outermost bin with h > 0.2·peak
  int fit_bins = 0;               // bins in the flank fit (all quadrants)
  std::size_t particles = 0;
  std::size_t awake_at_end = 0;
  double simulated_s = 0.0;
  double wall_s = 0.0;
  double cpu_s = 0.0;
  std::vector<double> profile_h_m[4];  // per quadrant: top height per radial bin of d/2
};
ReposeResult repose(const ReposeOptions& opts);

}  // namespace tarsus::gravel

namespace tarsus::gravel {

// Resistive force theory (Li, Zhang, Goldman 2013), generic coefficients (N/cm³, ζ = 1).
// Stress per unit depth on a plate element with attack angle β and intrusion angle γ, both
// in [−π/2, π/2], in their convention: γ is the angle of the velocity below the horizontal
// (γ = π/2: moving straight down), α_z > 0 pushes up, α_x > 0 opposes a motion in +x.
//   α_z = A00 + A10 cos2β + B11 sin(2β+γ) + B01 sin γ + B−11 sin(−2β+γ)
//   α_x = C11 cos(2β+γ) + C01 cos γ + C−11 cos(−2β+γ) + D10 sin2β
struct RftAlpha {
  double x = 0.0;
  double z = 0.0;
};
RftAlpha rft_generic_alpha(double beta_rad, double gamma_rad);

// Vertical plate dragged horizontally (β = 90°, γ = 0): α_x = −C11 + C01 − C−11.
inline constexpr double kRftAlphaXVerticalPlate = 0.124 + 0.253 - 0.007;  // 0.370
// Horizontal plate pushed down (β = 0, γ = 90°): α_z = A00 + A10 + B11 + B01 + B−11.
// (Until 2026-12-17 this was the pull-out value, β = 0, γ = −90°: |α_z| = 0.250, which
// made every ζ from the intrusion probe 4× too large.)
inline constexpr double kRftAlphaZHorizontalPlate = 0.206 + 0.169 + 0.212 + 0.358 + 0.055;  // 1.000

// A horizontal square plate (side side_m, 5 mm thick) pushed down at speed_mps to
// depth_m; ζ from the least-squares slope k of F_z against depth (F_z = α_z·A·z):
// ζ = k / (α_z·1e6·A).
struct IntrusionResult {
  double zeta = 0.0;
  double slope_n_per_m = 0.0;
  double force_at_depth_n = 0.0;
};
IntrusionResult plate_intrusion(Environment& env, double side_m = 0.04, double depth_m = 0.03,
                                double speed_mps = 0.02);

// RFT drag of a vertical plate of width w whose lower edge is at depth D: α_x·ζ·w·D²/2.
inline double rft_vertical_plate_drag_n(double zeta, double width_m, double depth_m) {
  return kRftAlphaXVerticalPlate * 1e6 * zeta * width_m * depth_m * depth_m / 2.0;
}

// Least-squares exponent b of F = a·D^b (log–log fit).
double fit_power_exponent(const std::vector<double>& depth_m, const std::vector<double>& force_n);

}  // namespace tarsus::gravel

namespace tarsus::gravel {

// One entry point for `tarsus probe --env gravel --test NAME`: runs the named probe and
// returns its results as (name_with_unit, value) pairs, in print order.
//   settle         rebuild the default bed's cache        → particles, floor_z_m, simulated_s, wall_s
//   repose         angle of repose                        → angle_deg, peak_height_m, particles, ...
//   plate-drag     vertical plate, params depth_m (0.03), speed_mps (0.05), width_m (0.05)
//                                                          → mean_drag_n, rft_drag_n (with ζ), zeta
//   intrusion      horizontal plate ζ                     → zeta, slope_n_per_m
//   bed-benchmark  LIGGGHTS anchor bed, param sleep (1)   → particles, simulated_s, wall_s, cpu_s
//   stride         one stride of a leg-sized box          → wall_s, cpu_s, mean_force_n, ...
// material: a preset name or TOML path ("" = gravel-8mm); cache_dir "" = default.
// Unknown test or parameter → InputError("--test" / "--<param>", ...).
using ProbeValues = std::vector<std::pair<std::string, double>>;
ProbeValues run_gravel_probe(const std::string& test,
                             const std::vector<std::pair<std::string, double>>& params,
                             const std::string& material = "", const std::string& cache_dir = "");
std::vector<std::string> gravel_probe_names();

}  // namespace tarsus::gravel
