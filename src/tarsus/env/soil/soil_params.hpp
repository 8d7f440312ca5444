#pragma once
// Soil parameters of the Soil Contact Model (Bekker–Wong pressure–sinkage, Janosi–Hanamoto
// shear, elastic unloading) and the named presets. All SI; see docs/soil.md for sources.
//
// Units of the Bekker moduli follow p = (k_c/b + k_φ)·zⁿ with p in Pa, b and z in m:
//   k_c in N/m^(n+1), k_φ in N/m^(n+2) (Wong's tables give kN/m^(n+1), kN/m^(n+2): ×1000).
#include <string>
#include <vector>

namespace tarsus::soil {

struct SoilParams {
  std::string name = "dry-sand";
  std::string source;                   // where the numbers come from (free text)
  double n = 1.1;                       // sinkage exponent (–)
  double k_c = 0.99e3;                  // cohesive modulus, N/m^(n+1)
  double k_phi = 1528.43e3;             // frictional modulus, N/m^(n+2)
  double cohesion_pa = 1.04e3;          // Mohr–Coulomb c
  double friction_angle_deg = 28.0;     // Mohr–Coulomb φ
  double shear_modulus_m = 0.01;        // Janosi–Hanamoto K (shear deformation modulus)
  double elastic_modulus_pa_per_m = 2e8;  // K_e, elastic unloading/reloading stiffness
  double damping_pa_s_per_m = 3e4;      // R, vertical damping of the contact pressure
  double density_kg_per_m3 = 1600.0;    // bulk density, for the lateral (passive) term
  bool lateral_resistance = true;       // passive earth pressure on leading faces (not SCM)
};

// Names of the built-in presets, in documentation order.
std::vector<std::string> soil_preset_names();

// A built-in preset by name; throws InputError(source, "soil", ...) listing the known names.
SoilParams soil_preset(const std::string& name, const std::string& source = "--soil");

// Parses a user preset (TOML text). Keys: every SoilParams field by its name above, plus
// optional `base = "<preset>"` whose values fill the keys that are left out. Without
// `base`, every numeric key is required. Unknown keys, wrong types and values outside the
// allowed ranges throw InputError(source, key, value and range).
SoilParams soil_from_toml(const std::string& text, const std::string& source);

// Reads a TOML file (see soil_from_toml).
SoilParams load_soil_file(const std::string& path);

// A preset name or a path to a .toml file (anything ending in ".toml" or containing '/').
SoilParams resolve_soil(const std::string& name_or_file, const std::string& source = "--soil");

// Checks every field against its allowed range; throws InputError(source, field, ...).
void validate_soil(const SoilParams& p, const std::string& source);

// TOML text that soil_from_toml reads back to the same parameters.
std::string soil_to_toml(const SoilParams& p);

}  // namespace tarsus::soil
