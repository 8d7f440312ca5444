#pragma once
// Soil-specific probe runs with their closed-form references, shared by `tarsus probe`,
// `tarsus validate` and the tests. Plates are centred half a grid cell off the origin so
// that, when the side is a multiple of the spacing, its edges fall midway between nodes
// and exactly (W/δ)² nodes carry the load.
#include "tarsus/env/probes.hpp"
#include "tarsus/env/soil/scm_terrain.hpp"

namespace tarsus::soil {

struct PlateSinkageCheck {
  double load_n = 0.0;
  double pressure_pa = 0.0;        // load / W²
  double sinkage_m = 0.0;          // SCM, quasi-static
  double bekker_sinkage_m = 0.0;   // Bekker with b = W/2
  double b_m = 0.0;                // W/2, the b the reference uses
  double patch_b_m = 0.0;          // b the model measured for the plate's patch
  double plastic_sinkage_m = 0.0;  // deepest plastic sinkage after the test
};

// The load that gives a Bekker sinkage of sinkage_m under a square plate of side W.
double load_for_sinkage_n(const SoilParams& p, double side_m, double sinkage_m);

PlateSinkageCheck plate_sinkage_check(const SoilParams& p, double side_m, double load_n,
                                      const ScmGridOptions& grid = {});

struct UnloadReloadCheck {
  double loaded_sinkage_m = 0.0;      // after the first loading to F
  double unloaded_sinkage_m = 0.0;    // after unloading to 5 % of F
  double reloaded_sinkage_m = 0.0;    // after reloading to F
  double plastic_loaded_m = 0.0;      // deepest plastic sinkage after the first loading
  double plastic_reloaded_m = 0.0;    // ... after reloading (equal if reloading is elastic)
};

UnloadReloadCheck unload_reload_check(const SoilParams& p, double side_m, double load_n,
                                      const ScmGridOptions& grid = {});

struct ShearCheck {
  double normal_force_n = 0.0;
  double contact_area_m2 = 0.0;
  double shear_force_n = 0.0;      // |F_x| after slip ≫ K
  double reference_n = 0.0;        // c·A + F_n·tan φ (Mohr–Coulomb)
};

// Settles a plate under load_n, then slides it in place (velocity +x, pose fixed, as in a
// shear box) until the accumulated slip is slip_m; reports the saturated shear force.
// The lateral term is switched off: the plate's sides would add passive pressure.
ShearCheck shear_saturation_check(const SoilParams& p, double side_m, double load_n,
                                  double slip_m, const ScmGridOptions& grid = {});

// Rankine passive force on a vertical wall of width W to depth d (Terzaghi 1943):
// F = W·(½·γ·d²·K_p + 2·c·d·√K_p), K_p = tan²(45° + φ/2).
double rankine_passive_force_n(const SoilParams& p, double width_m, double depth_m);

}  // namespace tarsus::soil
