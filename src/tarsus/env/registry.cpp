#include "tarsus/env/registry.hpp"

#include <algorithm>
#include <functional>
#include <utility>

#include "tarsus/core/error.hpp"
#include "tarsus/env/soil/scm_terrain.hpp"
#include "tarsus/env/gravel/gravel_environment.hpp"
#include "tarsus/env/fluid/fluid_environment.hpp"

namespace tarsus {

namespace {

using Factory = std::function<std::unique_ptr<Environment>(const EnvironmentOptions&)>;

std::unique_ptr<Environment> make_soil(const EnvironmentOptions& o) {
  soil::SoilParams params =
      o.material.empty() ? soil::soil_preset("dry-sand")
                         : soil::resolve_soil(o.material, o.material_source);
  soil::ScmGridOptions grid;
  grid.spacing_m = o.grid_spacing_m;
  grid.size_x_m = o.container_x_m;
  grid.size_y_m = o.container_y_m;
  grid.depth_m = o.container_depth_m;
  return std::make_unique<soil::ScmTerrain>(std::move(params), grid);
}

std::unique_ptr<Environment> make_gravel(const EnvironmentOptions& o) {
  gravel::GravelEnvironmentOptions g;
  g.bed.material = o.material.empty() ? gravel::gravel_preset("gravel-8mm")
                                      : gravel::resolve_gravel(o.material, o.material_source);
  g.bed.container_x_m = o.container_x_m;
  g.bed.container_y_m = o.container_y_m;
  g.bed.depth_m = o.container_depth_m;
  g.lane_offset_m = o.lane_offset_m;
  return std::make_unique<gravel::GravelEnvironment>(g);
}

std::unique_ptr<Environment> make_fluid(const EnvironmentOptions& o) {
  fluid::FluidParams params = o.material.empty()
                                  ? fluid::fluid_preset("water")
                                  : fluid::resolve_fluid(o.material, o.material_source);
  fluid::TankSpec tank;
  tank.size_x_m = o.container_x_m;
  tank.size_y_m = o.container_y_m;
  tank.depth_m = o.container_depth_m;
  return std::make_unique<fluid::FluidEnvironment>(std::move(params), tank);
}

const std::vector<std::pair<std::string, Factory>>& factories() {
  static const std::vector<std::pair<std::string, Factory>> all = {
      {"soil", make_soil},
      {"gravel", make_gravel},
      {"fluid", make_fluid},
  };
  return all;
}

}  // namespace

std::vector<std::string> environment_names() {
  std::vector<std::string> names;
  for (const auto& [n, f] : factories()) names.push_back(n);
  std::sort(names.begin(), names.end());
  return names;
}

std::unique_ptr<Environment> make_environment(const std::string& name,
                                              const EnvironmentOptions& opts) {
  for (const auto& [n, f] : factories())
    if (n == name) return f(opts);
  std::string known;
  for (const auto& n : environment_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("--env", "env", "unknown environment '" + name + "'; known: " + known);
}

double lane_offset_m(int lane, int lanes) { return (lane - 0.5 * (lanes - 1)) * kLaneSpacingM; }

bool has_lanes(const std::string& name) { return name == "gravel"; }

void check_lanes(const std::string& name, int lanes, const std::string& source,
                 const std::string& field) {
  if (lanes < 1 || lanes > kMaxLanes)
    throw InputError(source, field,
                     "value " + std::to_string(lanes) + " out of range [1, " +
                         std::to_string(kMaxLanes) + "]");
  if (lanes > 1 && !has_lanes(name))
    throw InputError(source, field,
                     "value " + std::to_string(lanes) + ": more than one lane is for gravel only "
                     "(soil and water strides are not chaotic samples)");
}

std::vector<std::unique_ptr<Environment>> make_lane_environments(
    const std::string& name, EnvironmentOptions opts, int lanes, const std::string& source,
    const std::string& field) {
  check_lanes(name, lanes, source, field);
  std::vector<std::unique_ptr<Environment>> envs;
  for (int k = 0; k < lanes; ++k) {
    opts.lane_offset_m = lanes > 1 ? lane_offset_m(k, lanes) : 0.0;
    envs.push_back(make_environment(name, opts));
  }
  return envs;
}

}  // namespace tarsus
