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
  double surface_z_m = 0.0;          // level of the water volume at ρ0 (see resting_column)
  std::vector<PressureSample> profile;  // layer means in the water beside the box
  double max_pressure_error = 0.0;   // max |p − ρ g d| / (ρ g H), layers below the top one
  double pressure_gradient_pa_per_m = 0.0;  // least-squares dp/d(depth) of the profile (ρ g)
  std::size_t particles = 0;
  double wall_s = 0.0;
};

SubmergedBoxResult submerged_box(const FluidParams& p, const SubmergedBoxOptions& o = {});

// resting-column: water of height_m in a square box of width_m at rest, relaxed for
// settle_s, then each particle's pressure averaged over average_s (one DFSPH step's
// pressures are noisy: the solvers stop at a tolerance and start cold each step) and
// binned in layers of d0 below the surface. The surface is the level the same volume of
// incompressible water takes (N·d0³ over the floor area: the fill height), not the noisy
// top particle; `top_layer_z_m` reports where the top layer's particles are. Only particles
// at least 2 d0 (the kernel support) from walls and floor are binned, and each layer's
// reference is the weight of the water above its mean height per unit floor area.
struct RestingColumnOptions {
  double width_m = 0.08;
  double height_m = 0.06;
  double settle_s = 0.3;
  double average_s = 0.2;
};

struct RestingColumnResult {
  std::vector<PressureSample> profile;  // every layer, top first
  double surface_z_m = 0.0;             // above the floor
  double top_layer_z_m = 0.0;           // mean z of the top layer's particles + ½ d0
  // max |p − ρ g d| / (ρ g H) over the layers below the top one (the top layer's particles
  // lack neighbours above: their pressure is clamped to 0 by the free-surface condition).
  double max_pressure_error = 0.0;
  double rms_pressure_error = 0.0;      // same layers, root mean square
  double pressure_gradient_pa_per_m = 0.0;
  double max_speed_mps = 0.0;           // at the end
  int truncated_neighbours = 0;
  std::size_t particles = 0;
  double wall_s = 0.0;
};

RestingColumnResult resting_column(const FluidParams& p, const RestingColumnOptions& o = {});

// dam-break: a column of width a and height 2a (across: `thickness_m`, between walls)
// released at t = 0 in a tank of length `length_factor`·a; the surge front x (from the
// column's back wall) sampled every `sample_dt_s`. Martin & Moyce (1952): T = t√(2g/a),
// Z = x/a. The default column is the one of the reference series, a = 2.25 in: with the
// model's viscosity (artificial included) the dimensionless front is not scale-free
// (Re = a√(ga)/ν is 420 at a = 57 mm, 980 at 0.1 m), so the comparison is made at the
// reference's own scale.
inline constexpr double kMartinMoyceColumnM = 2.25 * 0.0254;
struct DamBreakOptions {
  double column_width_m = kMartinMoyceColumnM;
  double thickness_m = 0.02;
  double length_factor = 6.0;
  double end_T = 3.4;            // dimensionless time to simulate to
  double sample_dt_s = 0.01;
  // The front is the furthest particle with at least this many fluid neighbours within
  // the kernel support (a particle in a one-layer sheet on the floor has about 12).
  int front_neighbours = 6;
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
// depth_m, started impulsively at speed_mps along +x and moved for distance_m. The drag is
// averaged over the steady part of the run (after `skip_distance_m` of travel, which holds
// the start-up transient: added mass and the growing wake); C_d = 2 F / (ρ A V²),
// reference 1.17 (square plate, REFERENCES). The tank (tank_y_m across, water_depth_m
// deep) confines the flow: `blockage` = A / (tank cross-section) is reported, and the
// Maskell (1963) correction C_d,free = C_d / (1 + θ C_d,free · A/C), θ = 2.5 for a normal
// plate, gives `drag_coefficient_free`, the unconfined value compared with the reference.
struct PlateDragOptions {
  double speed_mps = 0.3;
  double side_m = 0.04;
  double thickness_m = 0.005;
  double depth_m = 0.045;
  double distance_m = 0.15;
  double skip_distance_m = 0.075;
  double water_depth_m = 0.09;
  double tank_y_m = 0.14;
  double settle_s = 0.2;
  double sample_dt_s = 0.01;
  // Closed channel: a rigid lid (boundary particles) at the fill height instead of a free
  // surface, so no waves and no hydrostatic front/rear asymmetry from a raised bow
  // (Froude number), and the blockage is that of a closed tunnel (what Maskell corrects).
  bool lid = false;
};

struct PlateDragSample {
  double t_s = 0.0;      // since the start of the motion
  double drag_n = 0.0;   // mean −F_x over the sample interval
};

struct PlateDragResult {
  double mean_drag_n = 0.0;
  double drag_coefficient = 0.0;       // as measured in the tank
  double drag_coefficient_free = 0.0;  // Maskell-corrected for blockage
  double blockage = 0.0;               // plate area / tank cross-section
  double reference_cd = 1.17;
  double reynolds = 0.0;               // V·side/ν with water's ν
  double reynolds_model = 0.0;         // with the model's ν (physical + artificial)
  double front_pressure_pa = 0.0;      // mean p − ρ g d of the fluid touching the front face
  double back_pressure_pa = 0.0;       // same, rear face
  // The mean drag split by where it comes from (same window): the pressure part the fluid
  // ahead of the plate puts on it (Akinci: Σ m V_b κ_i ∇W_ib over particles i ahead,
  // κ_i summed over the step's solver iterations), the pressure part from the fluid
  // behind (negative: it pushes the plate on), and the rest (viscous terms). Both pressure
  // parts hold the hydrostatic push ρ g d A, which cancels between them.
  double front_force_n = 0.0, rear_force_n = 0.0, viscous_force_n = 0.0;
  std::vector<PlateDragSample> samples;
  std::size_t particles = 0;
  double wall_s = 0.0;
};

PlateDragResult plate_drag(const FluidParams& p, const PlateDragOptions& o = {});

}  // namespace tarsus::fluid
