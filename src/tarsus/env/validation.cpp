#include "tarsus/env/validation.hpp"

#include <cmath>
#include <string>

#include "tarsus/core/error.hpp"
#include "tarsus/env/probes.hpp"
#include "tarsus/env/soil/soil_probes.hpp"

namespace tarsus {

namespace {

constexpr const char* kBekker = "Bekker 1969, p = (k_c/b + k_phi) z^n, b = W/2 (REFERENCES.md, Soil)";

std::string size_tag(double m) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3gm", m);
  return buf;
}

// Plate sinkage vs Bekker at a target Bekker sinkage of 15 mm.
ValidationCase plate_case(const std::string& preset, double side_m, bool quick) {
  ValidationCase c;
  c.name = "soil/plate-sinkage/" + preset + "/" + size_tag(side_m);
  c.module = "env";
  c.quick = quick;
  c.run = [preset, side_m, name = c.name] {
    const soil::SoilParams p = soil::soil_preset(preset);
    const double load = soil::load_for_sinkage_n(p, side_m, 0.015);
    const soil::PlateSinkageCheck r = soil::plate_sinkage_check(p, side_m, load);
    return std::vector<ValidationResult>{make_relative_result(
        name, "sinkage_m", r.sinkage_m, r.bekker_sinkage_m, 0.02, kBekker,
        "load " + format_number(load) + " N, quasi-static ramp 1 s; model patch b = " +
            format_number(r.patch_b_m) + " m vs b = " + format_number(r.b_m) + " m")};
  };
  return c;
}

ValidationCase grid_convergence_case(const std::string& preset) {
  ValidationCase c;
  c.name = "soil/grid-convergence/" + preset + "/0.1m";
  c.module = "env";
  c.quick = false;
  c.run = [preset, name = c.name] {
    const soil::SoilParams p = soil::soil_preset(preset);
    const double load = soil::load_for_sinkage_n(p, 0.1, 0.015);
    soil::ScmGridOptions coarse, fine;
    fine.spacing_m = 0.5 * coarse.spacing_m;
    const double a = soil::plate_sinkage_check(p, 0.1, load, coarse).sinkage_m;
    const double b = soil::plate_sinkage_check(p, 0.1, load, fine).sinkage_m;
    return std::vector<ValidationResult>{make_relative_result(
        name, "sinkage_m (2.5 mm grid vs 1.25 mm)", a, b, 0.02,
        "the same model on a grid twice as fine")};
  };
  return c;
}

ValidationCase unload_case(const std::string& preset) {
  ValidationCase c;
  c.name = "soil/unload-reload/" + preset + "/0.1m";
  c.module = "env";
  c.run = [preset, name = c.name] {
    const soil::SoilParams p = soil::soil_preset(preset);
    const double load = soil::load_for_sinkage_n(p, 0.1, 0.015);
    const soil::UnloadReloadCheck r = soil::unload_reload_check(p, 0.1, load);
    std::vector<ValidationResult> out;
    out.push_back(make_relative_result(name, "reload sinkage_m", r.reloaded_sinkage_m,
                                       r.loaded_sinkage_m, 0.002,
                                       "elastic reloading: same sinkage as first loading"));
    out.push_back(make_relative_result(name, "plastic sinkage_m after reload",
                                       r.plastic_reloaded_m, r.plastic_loaded_m, 0.002,
                                       "no new plastic deformation on reloading",
                                       "unloaded to 5 %: sinkage " +
                                           format_number(r.unloaded_sinkage_m) + " m"));
    return out;
  };
  return c;
}

ValidationCase shear_case(const std::string& preset) {
  ValidationCase c;
  c.name = "soil/shear-saturation/" + preset + "/0.1m";
  c.module = "env";
  c.run = [preset, name = c.name] {
    const soil::SoilParams p = soil::soil_preset(preset);
    const double load = soil::load_for_sinkage_n(p, 0.1, 0.015);
    const soil::ShearCheck r = soil::shear_saturation_check(p, 0.1, load, 20.0 * p.shear_modulus_m);
    return std::vector<ValidationResult>{make_relative_result(
        name, "shear_force_n", r.shear_force_n, r.reference_n, 0.01,
        "Mohr-Coulomb c*A + F_n tan(phi), Janosi-Hanamoto at j = 20 K",
        "F_n " + format_number(r.normal_force_n) + " N, A " + format_number(r.contact_area_m2) +
            " m^2")};
  };
  return c;
}

ValidationCase lateral_case(const std::string& preset) {
  ValidationCase c;
  c.name = "soil/plate-drag/" + preset + "/lateral";
  c.module = "env";
  c.run = [preset, name = c.name] {
    soil::SoilParams p = soil::soil_preset(preset);
    probes::PlateDragOptions o;
    // Drag force with the lateral term minus the same drag without it (SCM's base-face
    // shear) is the lateral resistance alone, to compare with Rankine's passive force.
    soil::ScmTerrain with(p);
    const double total = probes::plate_drag(with, o).mean_drag_n;
    p.lateral_resistance = false;
    soil::ScmTerrain without(p);
    const double base = probes::plate_drag(without, o).mean_drag_n;
    return std::vector<ValidationResult>{make_relative_result(
        name, "lateral_drag_n", total - base,
        soil::rankine_passive_force_n(p, o.width_m, o.depth_m), 0.02,
        "Rankine passive earth pressure (Terzaghi 1943), W = 0.05 m, d = 0.03 m",
        "consistency of the lateral term's integration (not an experiment); SCM base "
        "shear " + format_number(base) + " N")};
  };
  return c;
}

}  // namespace

std::vector<ValidationCase> env_validation_cases() {
  std::vector<ValidationCase> cases;
  for (const std::string& preset : soil::soil_preset_names()) {
    cases.push_back(plate_case(preset, 0.05, true));
    cases.push_back(plate_case(preset, 0.10, true));
    cases.push_back(plate_case(preset, 0.20, false));
  }
  cases.push_back(grid_convergence_case("dry-sand"));
  cases.push_back(grid_convergence_case("clay"));
  cases.push_back(unload_case("dry-sand"));
  cases.push_back(unload_case("clay"));
  cases.push_back(shear_case("dry-sand"));
  cases.push_back(shear_case("sandy-loam"));
  cases.push_back(lateral_case("dry-sand"));
  return cases;
}

}  // namespace tarsus
