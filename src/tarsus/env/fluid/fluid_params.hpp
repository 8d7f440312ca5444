#pragma once
// Parameters of the SPH water model (material + numerics) and its named presets; see
// docs/fluid.md. All SI. User presets are TOML files (configs/fluid/*.toml) with the keys
// below; every value is range-checked.
#include <string>
#include <vector>

namespace tarsus::fluid {

struct FluidParams {
  std::string name = "water";
  std::string source;
  double density_kg_per_m3 = 1000.0;       // rest density ρ0
  double viscosity_pa_s = 1.0e-3;          // dynamic viscosity μ (laminar term, ν = μ/ρ0)
  // Extra kinematic viscosity (fluid and walls): the smallest value that brings the dam-break
  // front near Martin & Moyce at d0 = 5 mm (docs/fluid.md); physical ν of water is 1e-6.
  double artificial_viscosity_m2_per_s = 1.0e-4;
  double spacing_m = 0.005;                // particle spacing d0 (≤ 5 mm, DESIGN §3)
  double support_factor = 2.0;             // kernel support H = support_factor·d0
  double gravity_mps2 = 9.81;
  double cfl = 0.4;                        // Δt ≤ cfl·d0 / v_max (REFERENCES, DFSPH)
  double max_dt_s = 1.0e-3;                // also capped by the control step
  double density_tolerance = 1.0e-3;       // mean compression ρ/ρ0 − 1 the density solver accepts
  double divergence_tolerance = 1.0e-3;    // mean Δt·(dρ/dt)/ρ0 the divergence solver accepts
  double max_iterations = 100;             // per solver and step
  // Boundary particles sit this·d0 inside the solid; 0.35 calibrated so the submerged box's
  // buoyancy matches Archimedes (0.5, the naive value, gives −7.5 %).
  double boundary_offset = 0.35;
  // Active window (docs/fluid.md, "The active window"): fluid farther than this from the
  // body's bounding box is held at rest, as a wall of fluid at rest density (no motion, no
  // pressure of its own), and only the fluid inside is solved; it moves with the body.
  // 0: the whole tank is solved. The probes always solve the whole tank.
  double active_margin_m = 0.04;
};

std::vector<std::string> fluid_preset_names();

// A built-in preset ("water", "water-fine"); throws InputError(source, "fluid", ...).
FluidParams fluid_preset(const std::string& name, const std::string& source = "--fluid");

// Parses a user preset (TOML). Keys: every numeric FluidParams field, `name`, `source`,
// optional `base = "<preset>"` supplying the omitted keys (without it all are required).
// Unknown keys, wrong types, values out of range: InputError(source, key, ...).
FluidParams fluid_from_toml(const std::string& text, const std::string& source);
FluidParams load_fluid_file(const std::string& path);
// A preset name, or a path (contains '/' or ends in ".toml").
FluidParams resolve_fluid(const std::string& name_or_file, const std::string& source = "--fluid");
void validate_fluid(const FluidParams& p, const std::string& source);
std::string fluid_to_toml(const FluidParams& p);

}  // namespace tarsus::fluid
