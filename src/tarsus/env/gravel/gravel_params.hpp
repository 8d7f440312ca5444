#pragma once
// Gravel material presets and user presets (TOML), fully validated. SI units; see
// docs/gravel.md for the sources and the choice of rolling resistance.
#include <cstdint>
#include <string>
#include <vector>

#include "tarsus/env/gravel/dem_world.hpp"

namespace tarsus::gravel {

struct GravelParams {
  std::string name = "gravel-8mm";
  std::string source;                  // free text: where the numbers come from
  double diameter_m = 0.008;           // mean sphere diameter
  double diameter_spread = 0.0;        // diameters uniform in d·(1 ± spread); 0: one size
  double density_kg_per_m3 = 2650.0;   // solid density of a grain
  double youngs_modulus_pa = 5e7;      // softened (REFERENCES: 1e7–1e8 Pa in DEM practice)
  double poisson_ratio = 0.3;
  double restitution = 0.3;
  double friction = 0.6;               // grain–grain Coulomb μ
  double rolling_friction = 0.5;       // EPSD2 μ_r: angle of repose 39.6° (docs/gravel.md)
  double wall_friction = 0.6;          // grain–wall and grain–leg μ
  double time_step_s = 0.0;            // contact step; 0: t_c/24 (DemWorld::default_time_step_s)
  std::uint64_t seed = 1;              // of the poured bed
};

// The numeric fields of the cache key (every physical value, in a fixed order).
std::string gravel_key_text(const GravelParams& p);

std::vector<std::string> gravel_preset_names();
GravelParams gravel_preset(const std::string& name, const std::string& source = "--material");
// TOML user preset: every key of GravelParams by name; `base = "<preset>"` fills missing
// keys (without it every numeric key is required). Unknown keys, wrong types and values
// out of range throw InputError(source, key, value and allowed range).
GravelParams gravel_from_toml(const std::string& text, const std::string& source);
GravelParams load_gravel_file(const std::string& path);
// A preset name or a path to a .toml file (ending in ".toml" or containing '/').
GravelParams resolve_gravel(const std::string& name_or_file,
                            const std::string& source = "--material");
void validate_gravel(const GravelParams& p, const std::string& source);
std::string gravel_to_toml(const GravelParams& p);

DemMaterial dem_material(const GravelParams& p);

}  // namespace tarsus::gravel
