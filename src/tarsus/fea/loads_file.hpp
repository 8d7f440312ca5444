#pragma once
// The stored FEA loads of one environment preset: a small TOML file written by
// `tarsus fea-loads` next to the preset (configs/<env>/<preset>.fea-loads.toml) and read by
// `tarsus fea --env`, `evaluate` and `evolve` (docs/fea.md, "Loads per environment").
//
//   environment = "soil"
//   preset = "dry-sand"
//   contact_pressure_pa = 1.2e5          # design value: safety_factor × percentile
//   pressure_direction = [0.1, -0.9, 0.2] # grid frame, unit, the way the material pushes
//   immersion_depth_m = 0.034             # faces this far above the foot are loaded
//   peak_foot_force_n = [1.0, -20.0, 3.0] # grid frame, design value, on the bottom face
//   [provenance]                          # how the numbers were made (all optional)
//   legs = 20 ...
//
// Every key is checked: unknown keys, wrong types and values out of range throw
// InputError(file, key, value and range).
#include <cstdint>
#include <string>

#include "tarsus/fea/load_case.hpp"

namespace tarsus::fea {

struct LoadsProvenance {
  std::string preset;               // the material preset (name or file) the strides used
  int legs = 0;                     // random legs whose strides were sampled
  std::uint64_t seed = 0;           // their genomes: Rng(seed).split(leg)
  double percentile = 0.0;          // of the per-stride peaks, linear interpolation
  double safety_factor = 1.0;       // design value = factor × percentile
  double contact_pressure_percentile_pa = 0.0;  // before the factor
  double peak_foot_force_percentile_n = 0.0;    // |F|, before the factor
  std::string pressure_source;      // "environment model" or "force / immersed projected area"
  int stride_steps = 0;
  int screened_legs = 0;            // sampled legs screened with these loads …
  int screen_rejected = 0;          // … and how many of them the screen rejects
  std::string date_utc;             // ISO 8601
  std::string tool_version;         // tarsus version
  std::string command;              // the command line that regenerates the file
};

struct StoredLoads {
  EnvironmentLoads loads;
  std::string preset;
  LoadsProvenance provenance;
};

// TOML text that loads_from_toml reads back to the same values.
std::string loads_to_toml(const StoredLoads& s);

// Parses and validates (source names the file in errors).
StoredLoads loads_from_toml(const std::string& text, const std::string& source);

// Reads a file (InputError if it cannot be read or is invalid).
StoredLoads load_loads_file(const std::string& path);

}  // namespace tarsus::fea
