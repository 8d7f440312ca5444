#pragma once
// Physical probes of the SPH water model (DESIGN §6), used by `tarsus probe --env fluid`
// and the validation cases (validation.hpp). Each builds its own small scene with the
// solver directly (a fixed or moving body as Akinci boundary particles).
#include <string>
#include <vector>

#include "tarsus/core/vec.hpp"
#include "tarsus/env/fluid/fluid_params.hpp"

namespace tarsus::fluid {

// submerged-box: an axis-aligned box fixed with its top depth_m below the surface, in a
// tank that leaves `margin_m` of water around it. After relaxation the vertical force is
// averaged over `average_s`; reference buoyancy ρ g V (Archimedes).
struct SubmergedBoxOptions {
  Vec3 box_m = Vec3(0.04, 0.04, 0.04);
  double depth_m = 0.02;
  double margin_m = 0.04;
  double settle_s = 0.4;
  double average_s = 0.1;
};

struct PressureSample {
  double depth_m = 0.0;     // below the measured free surface
  double pressure_pa = 0.0; // mean over the layer
  double reference_pa = 0.0;
};

struct SubmergedBoxResult {
  double force_z_n = 0.0;            // settled vertical force of the water on the box
  double buoyancy_reference_n = 0.0; // ρ g X Y Z
  double surface_z_m = 0.0;          // measured free surface
  std::vector<PressureSample> profile;  // layer means in the water beside the box
  double max_pressure_error = 0.0;   // max |p − ρ g d| / (ρ g H) over the profile
  double pressure_gradient_pa_per_m = 0.0;  // least-squares dp/d(depth) of the profile (ρ g)
  std::size_t particles = 0;
  double wall_s = 0.0;
};

SubmergedBoxResult submerged_box(const FluidParams& p, const SubmergedBoxOptions& o = {});

// dam-break: a column of width a and height 2a (across: `thickness_m`, free-slip walls)
// released at t = 0 in a tank of length `length_factor`·a; the surge front x (from the
// column's back wall) sampled every `sample_dt_s`. Martin & Moyce (1952): T = t√(2g/a),
// Z = x/a.
struct DamBreakOptions {
  double column_width_m = 0.1;
  double thickness_m = 0.02;
  double length_factor = 6.0;
  double end_T = 3.4;            // dimensionless time to simulate to
  double sample_dt_s = 0.01;
};

struct DamBreakSample {
  double t_s = 0.0;
  double front_m = 0.0;  // leading x of the water from the back wall
  double T = 0.0, Z = 0.0;
};

struct DamBreakResult {
  double column_width_m = 0.0;
  std::vector<DamBreakSample> samples;
  std::size_t particles = 0;
  double wall_s = 0.0;
};

DamBreakResult dam_break(const FluidParams& p, const DamBreakOptions& o = {});

// Martin & Moyce (1952) a = 2.25 in series (REFERENCES.md, Water).
struct MartinMoycePoint { double T, Z; };
const std::vector<MartinMoycePoint>& martin_moyce_series();
// Linear interpolation of the series at T (clamped to its range).
double martin_moyce_front(double T);
// Largest relative error |Z − Z_MM| / Z_MM of the samples with T_min ≤ T ≤ series end.
double dam_break_max_error(const DamBreakResult& r, double T_min = 1.0);

// plate-drag: a thin square plate (side_m, normal to x) fully submerged, centred at
// depth_m, moved at constant speed_mps along +x for distance_m. Mean drag over the second
// half of the run; C_d = 2 F / (ρ A V²), reference 1.17 (square plate, REFERENCES).
struct PlateDragOptions {
  double speed_mps = 0.3;
  double side_m = 0.04;
  double thickness_m = 0.005;
  double depth_m = 0.045;
  double distance_m = 0.15;
  double water_depth_m = 0.09;
  double tank_y_m = 0.14;
  double settle_s = 0.2;
};

struct PlateDragResult {
  double mean_drag_n = 0.0;
  double drag_coefficient = 0.0;
  double reference_cd = 1.17;
  double reynolds = 0.0;
  std::size_t particles = 0;
  double wall_s = 0.0;
};

PlateDragResult plate_drag(const FluidParams& p, const PlateDragOptions& o = {});

}  // namespace tarsus::fluid
