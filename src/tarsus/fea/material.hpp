#pragma once
// Linear elastic, isotropic material with a strength for the FEA screen (DESIGN §3: PLA).
#include <string>

namespace tarsus::fea {

struct Material {
  std::string name = "PLA";
  double youngs_modulus_pa = 3.5e9;     // E
  double poisson_ratio = 0.36;          // ν, in (−1, 0.5)
  double tensile_strength_pa = 50.0e6;  // element fails when von Mises exceeds this
  double density_kgpm3 = 1240.0;        // solid density
};

// The defaults above; equal to configs/material/pla.toml (a test checks it).
inline Material pla() { return Material{}; }

// Parses a material TOML file's text (keys as the struct fields, all required; unknown keys
// rejected). Throws InputError naming `source`, the key, the value and the allowed range.
Material material_from_toml(const std::string& text, const std::string& source);

// Reads and parses a file.
Material load_material(const std::string& path);

}  // namespace tarsus::fea
