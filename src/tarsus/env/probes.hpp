#pragma once
// Standard physical probes run through the Environment interface (DESIGN §6), so the same
// experiment works in any model: a rigid plate settling under a vertical load, and a
// vertical plate dragged horizontally. `tarsus probe` and the validation cases use these.
#include <string>
#include <vector>

#include "tarsus/env/environment.hpp"

namespace tarsus::probes {

// Axis-aligned box centred on the origin, 12 triangles, CCW outward.
TriangleMesh make_box_mesh(const Vec3& half_extents_m);

// One knot of a piecewise-linear vertical load history (downward load on the plate).
struct LoadKnot {
  double t_s = 0.0;
  double load_n = 0.0;
};

struct PlateSinkageOptions {
  double ramp_s = 1.0;        // load ramped from 0 (REFERENCES: a plate released at rest overshoots)
  double hold_s = 0.5;        // then held while the plate settles
  double dt_s = 1e-3;
  double thickness_m = 0.01;
  double x_m = 0.0, y_m = 0.0;  // plate centre
  double max_step_m = 2e-4;   // largest plate displacement per step
};

// The plate's state at one knot of the load history.
struct PlateSample {
  double t_s = 0.0;
  double load_n = 0.0;
  double sinkage_m = 0.0;     // depth of the plate's lower face below z = 0
  double force_n = 0.0;       // vertical force of the material on the plate
};

// Drives a square plate (side side_m) through the load history quasi-statically: each step
// moves the plate by a relaxed Newton step ω·(load − F_z)/k̂ (k̂ the measured secant
// stiffness, ω = ½, steps ≤ max_step_m), so it creeps onto equilibrium without the
// overshoot of a plate under inertia. The plate is reported at rest each step (quasi-static:
// rate-dependent terms such as SCM damping do not act). Returns one sample per knot (the state when that
// knot's time is reached). Throws std::runtime_error if the model reports a failed step.
std::vector<PlateSample> plate_load_path(Environment& env, double side_m,
                                         const std::vector<LoadKnot>& knots,
                                         const PlateSinkageOptions& opts = {});

// Ramp to load_n over opts.ramp_s, hold opts.hold_s; the final sample.
PlateSample plate_sinkage(Environment& env, double side_m, double load_n,
                          const PlateSinkageOptions& opts = {});

struct PlateDragOptions {
  double width_m = 0.05;       // across the motion (y)
  double thickness_m = 0.005;  // along the motion (x)
  double height_m = 0.10;
  double depth_m = 0.03;       // of the lower edge below z = 0
  double speed_mps = 0.05;     // drag speed (+x)
  double distance_m = 0.10;    // drag distance, centred on the origin
  double insert_speed_mps = 0.05;  // the plate is first pushed down to depth at this speed
  double dt_s = 1e-3;
  double offset_y_m = 0.0;     // lateral lane of the plate (another realisation of the bed)
};

struct PlateDragResult {
  double mean_drag_n = 0.0;      // mean resistance −F_x over the second half of the drag
  double mean_lift_n = 0.0;      // mean F_z over the same window
  double peak_drag_n = 0.0;
  int steps = 0;
};

PlateDragResult plate_drag(Environment& env, const PlateDragOptions& opts = {});

}  // namespace tarsus::probes
