#include "tarsus/env/soil/soil_probes.hpp"

#include <algorithm>
#include <cmath>

#include "tarsus/core/units.hpp"
#include "tarsus/env/soil/bekker.hpp"

namespace tarsus::soil {

namespace {
probes::PlateSinkageOptions centred(const ScmGridOptions& g) {
  probes::PlateSinkageOptions o;
  o.x_m = o.y_m = 0.5 * g.spacing_m;
  return o;
}
}  // namespace

double load_for_sinkage_n(const SoilParams& p, double side_m, double sinkage_m) {
  return bekker_pressure_pa(p, square_plate_b_m(side_m), sinkage_m) * side_m * side_m;
}

PlateSinkageCheck plate_sinkage_check(const SoilParams& p, double side_m, double load_n,
                                      const ScmGridOptions& grid) {
  ScmTerrain terrain(p, grid);
  const probes::PlateSample s = probes::plate_sinkage(terrain, side_m, load_n, centred(grid));
  PlateSinkageCheck c;
  c.load_n = load_n;
  c.pressure_pa = load_n / (side_m * side_m);
  c.sinkage_m = s.sinkage_m;
  c.b_m = square_plate_b_m(side_m);
  c.bekker_sinkage_m = bekker_sinkage_m(p, c.b_m, c.pressure_pa);
  c.patch_b_m = terrain.last_stats().last_patch_b_m;
  c.plastic_sinkage_m = terrain.max_plastic_sinkage_m();
  return c;
}

UnloadReloadCheck unload_reload_check(const SoilParams& p, double side_m, double load_n,
                                      const ScmGridOptions& grid) {
  ScmTerrain terrain(p, grid);
  const probes::PlateSinkageOptions o = centred(grid);
  const double f = load_n, lo = 0.05 * load_n;
  // Load 1 s, hold 0.5 s, unload to 5 % in 0.5 s, hold, reload 0.5 s, hold. The first three
  // knots are a prefix of the same deterministic run, so plastic_loaded is read after them.
  const std::vector<probes::LoadKnot> path = {{0.0, 0.0}, {1.0, f},  {1.5, f}, {2.0, lo},
                                              {2.5, lo},  {3.0, f},  {3.5, f}};
  UnloadReloadCheck c;
  {
    ScmTerrain first(p, grid);
    const std::vector<probes::LoadKnot> prefix(path.begin(), path.begin() + 3);
    probes::plate_load_path(first, side_m, prefix, o);
    c.plastic_loaded_m = first.max_plastic_sinkage_m();
  }
  const std::vector<probes::PlateSample> s = probes::plate_load_path(terrain, side_m, path, o);
  c.loaded_sinkage_m = s[2].sinkage_m;
  c.unloaded_sinkage_m = s[4].sinkage_m;
  c.reloaded_sinkage_m = s[6].sinkage_m;
  c.plastic_reloaded_m = terrain.max_plastic_sinkage_m();
  return c;
}

ShearCheck shear_saturation_check(const SoilParams& p, double side_m, double load_n,
                                  double slip_m, const ScmGridOptions& grid) {
  SoilParams base = p;
  base.lateral_resistance = false;  // the reference is the base shear alone
  ScmTerrain terrain(base, grid);
  const probes::PlateSinkageOptions o = centred(grid);
  const probes::PlateSample s = probes::plate_sinkage(terrain, side_m, load_n, o);
  BodyState st;
  st.pose.translation() = Vec3(o.x_m, o.y_m, -s.sinkage_m + 0.5 * o.thickness_m);
  const double speed = 0.05;
  st.linear_velocity_mps = Vec3(speed, 0.0, 0.0);
  Wrench w;
  const long n = std::lround(slip_m / (speed * o.dt_s));
  for (long k = 0; k < n; ++k) terrain.step(st, o.dt_s, w);
  ShearCheck c;
  c.normal_force_n = w.force_n.z();
  c.contact_area_m2 = terrain.last_stats().contact_area_m2;
  c.shear_force_n = std::abs(w.force_n.x());
  c.reference_n = p.cohesion_pa * c.contact_area_m2 +
                  c.normal_force_n * std::tan(units::deg_to_rad(p.friction_angle_deg));
  return c;
}

double rankine_passive_force_n(const SoilParams& p, double width_m, double depth_m) {
  const double kp = std::pow(std::tan(units::deg_to_rad(45.0 + 0.5 * p.friction_angle_deg)), 2);
  const double gamma = p.density_kg_per_m3 * units::kGravity;
  return width_m * (0.5 * gamma * depth_m * depth_m * kp + 2.0 * p.cohesion_pa * depth_m * std::sqrt(kp));
}

}  // namespace tarsus::soil
