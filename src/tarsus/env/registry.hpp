#pragma once
// Environments by name (STYLE 6): make_environment("soil", opts) → std::unique_ptr.
// Only real models are registered; unknown names throw InputError listing the known ones.
#include <memory>
#include <string>
#include <vector>

#include "tarsus/env/environment.hpp"

namespace tarsus {

struct EnvironmentOptions {
  // Material: a preset name ("dry-sand", see `tarsus probe --help`) or a path to a user
  // preset TOML file (configs/soil/<name>.toml format). Empty: the model's default preset.
  std::string material;
  std::string material_source = "--soil";  // names the flag/file field in error messages
  double grid_spacing_m = 0.0025;          // terrain grid δ (soil), ≤ 2.5 mm by default
  double container_x_m = 0.36;             // container, centred on the origin (DESIGN §3)
  double container_y_m = 0.24;
  double container_depth_m = 0.07;
  // Gravel: the leg's path shifted sideways (+y) through the bed, another realisation of
  // the grains it meets (one DEM stride is one chaotic sample, docs/gravel.md). Ignored by
  // soil and water.
  double lane_offset_m = 0.0;
};

// Known environment names, sorted ("soil"; gravel and fluid when they exist).
std::vector<std::string> environment_names();

// Makes a fresh environment; throws InputError("--env", "env", ...) for an unknown name and
// InputError for bad options (material file field, value and range).
std::unique_ptr<Environment> make_environment(const std::string& name,
                                              const EnvironmentOptions& opts = {});

// Lanes (gravel): lane k of n shifts the leg's path sideways by (k − (n−1)/2) × 3 mm
// (n = 5: −6 … +6 mm); a leg's fitness is then the mean over the lanes (sim/evaluate.hpp).
inline constexpr double kLaneSpacingM = 0.003;
inline constexpr int kMaxLanes = 15;
double lane_offset_m(int lane, int lanes);

// Whether an environment's stride is one chaotic sample that more lanes average (gravel;
// soil and water strides are deterministic).
bool has_lanes(const std::string& name);

// Throws InputError(source, field, ...) for lanes outside [1, kMaxLanes] or more than one
// for an environment without lanes (has_lanes).
void check_lanes(const std::string& name, int lanes, const std::string& source,
                 const std::string& field);
// One environment per lane (lanes = 1: the plain path, offset 0), after check_lanes.
std::vector<std::unique_ptr<Environment>> make_lane_environments(
    const std::string& name, EnvironmentOptions opts, int lanes, const std::string& source,
    const std::string& field);

}  // namespace tarsus
