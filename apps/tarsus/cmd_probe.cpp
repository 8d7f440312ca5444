// tarsus probe --env soil|gravel|fluid --test NAME [params] [--json]
// Standard physical probes (DESIGN §6) run through the environment registry; in soil the
// closed-form references (Bekker sinkage, Rankine passive force) are printed beside them.
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "command.hpp"
#include "tarsus/core/error.hpp"
#include "tarsus/env/fluid/fluid_params.hpp"
#include "tarsus/env/fluid/probes.hpp"
#include "tarsus/env/gravel/probes.hpp"
#include "tarsus/env/probes.hpp"
#include "tarsus/env/registry.hpp"
#include "tarsus/env/soil/bekker.hpp"
#include "tarsus/env/soil/scm_terrain.hpp"
#include "tarsus/env/soil/soil_probes.hpp"

namespace tarsus::cli {
namespace {

struct ProbeOptions {
  std::string env, soil = "dry-sand", test;
  double plate_size_m = 0.10, load_n = 100.0;
  double depth_m = 0.03, speed_mps = 0.05, width_m = 0.05, distance_m = 0.10;
  double grid_spacing_m = 0.0025;
  std::string material;  // gravel: preset name or .toml ("" = gravel-8mm)
  std::string fluid = "water";  // fluid: preset name or .toml
  std::string box = "0.04,0.04,0.04";  // fluid submerged-box: X,Y,Z in m
  double column_width_m = fluid::kMartinMoyceColumnM;  // fluid dam-break (the reference's 2.25 in)
  bool depth_given = false, speed_given = false;
  bool json = false;
};

void check_range(const std::string& flag, double v, double lo, double hi, const char* unit) {
  if (!(std::isfinite(v) && v > lo && v <= hi))
    throw InputError(flag, flag.substr(2),
                     "value " + format_number(v) + " outside (" + format_number(lo) + ", " +
                         format_number(hi) + "] " + unit);
}

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

// Gravel probes (env/gravel/probes.hpp): settle, repose, plate-drag, intrusion,
// bed-benchmark, stride.
void run_gravel(const ProbeOptions& o) {
  std::vector<std::pair<std::string, double>> params;
  if (o.test == "plate-drag")
    params = {{"depth_m", o.depth_m}, {"speed_mps", o.speed_mps}, {"width_m", o.width_m}};
  const auto values = gravel::run_gravel_probe(o.test, params, o.material);
  nlohmann::json j;
  j["env"] = o.env;
  j["test"] = o.test;
  std::ostringstream human;
  human << "probe " << o.test << " in gravel\n";
  for (const auto& [k, v] : values) {
    j[k] = v;
    human << "  " << k << std::string(k.size() < 22 ? 22 - k.size() : 1, ' ') << fmt(v) << "\n";
  }
  print(o.json ? j.dump(2) + "\n" : human.str());
}

Vec3 parse_box(const std::string& text) {
  const auto v = parse_number_list(text);
  if (!v || v->size() != 3)
    throw InputError("--box", "box", "'" + text + "' must be three sizes X,Y,Z in metres");
  for (double x : *v)
    if (x <= 0.0 || x > 0.2)
      throw InputError("--box", "box",
                       "'" + text + "' must be three sizes X,Y,Z in metres, each in (0, 0.2]");
  return Vec3((*v)[0], (*v)[1], (*v)[2]);
}

void print_values(const ProbeOptions& o, const std::vector<std::pair<std::string, double>>& values,
                  nlohmann::json j) {
  std::ostringstream human;
  human << "probe " << o.test << " in " << o.env << "\n";
  for (const auto& [k, v] : values) {
    j[k] = v;
    human << "  " << k << std::string(k.size() < 22 ? 22 - k.size() : 1, ' ') << fmt(v) << "\n";
  }
  print(o.json ? j.dump(2) + "\n" : human.str());
}

// Water probes (env/fluid/probes.hpp): submerged-box, dam-break, plate-drag.
void run_fluid(const ProbeOptions& o) {
  if (o.test != "submerged-box" && o.test != "dam-break" && o.test != "plate-drag")
    throw InputError("--test", "test", "unknown fluid probe '" + o.test +
                                           "'; known: submerged-box, dam-break, plate-drag");
  const fluid::FluidParams params = fluid::resolve_fluid(o.fluid, "--fluid");
  nlohmann::json j{{"env", o.env}, {"test", o.test}, {"fluid", o.fluid}};
  std::vector<std::pair<std::string, double>> values;
  if (o.test == "submerged-box") {
    fluid::SubmergedBoxOptions so;
    so.box_m = parse_box(o.box);
    if (o.depth_given) {
      check_range("--depth", o.depth_m, 0.0, 0.2, "m (top of the box below the surface)");
      so.depth_m = o.depth_m;
    }
    const auto r = fluid::submerged_box(params, so);
    j["box_m"] = {so.box_m.x(), so.box_m.y(), so.box_m.z()};
    values = {{"depth_m", so.depth_m},
              {"force_z_n", r.force_z_n},
              {"buoyancy_reference_n", r.buoyancy_reference_n},
              {"relative_error", std::abs(r.force_z_n - r.buoyancy_reference_n) /
                                     r.buoyancy_reference_n},
              {"pressure_gradient_pa_per_m", r.pressure_gradient_pa_per_m},
              {"max_pressure_error", r.max_pressure_error},
              {"particles", static_cast<double>(r.particles)},
              {"wall_s", r.wall_s}};
  } else if (o.test == "dam-break") {
    check_range("--column-width", o.column_width_m, 0.0, 0.3, "m");
    fluid::DamBreakOptions dopt;
    dopt.column_width_m = o.column_width_m;
    const auto r = fluid::dam_break(params, dopt);
    nlohmann::json samples = nlohmann::json::array();
    for (const auto& s : r.samples)
      samples.push_back({{"t_s", s.t_s}, {"front_m", s.front_m}, {"T", s.T}, {"Z", s.Z},
                         {"martin_moyce_Z", fluid::martin_moyce_front(s.T)}});
    j["samples"] = samples;
    values = {{"column_width_m", r.column_width_m},
              {"samples", static_cast<double>(r.samples.size())},
              {"max_error_vs_martin_moyce", fluid::dam_break_max_error(r, 1.0)},
              {"particles", static_cast<double>(r.particles)},
              {"wall_s", r.wall_s}};
    if (!r.samples.empty()) {
      values.emplace_back("t_s", r.samples.back().t_s);
      values.emplace_back("front_m", r.samples.back().front_m);
    }
  } else {
    fluid::PlateDragOptions po;
    if (o.speed_given) {
      check_range("--speed", o.speed_mps, 0.0, 2.0, "m/s");
      po.speed_mps = o.speed_mps;
    }
    const auto r = fluid::plate_drag(params, po);
    values = {{"speed_mps", po.speed_mps},
              {"mean_drag_n", r.mean_drag_n},
              {"drag_coefficient", r.drag_coefficient},
              {"drag_coefficient_free", r.drag_coefficient_free},
              {"blockage", r.blockage},
              {"reference_cd", r.reference_cd},
              {"reynolds", r.reynolds},
              {"reynolds_model", r.reynolds_model},
              {"drag_from_front_n", r.front_force_n},
              {"drag_from_rear_n", r.rear_force_n},
              {"drag_viscous_n", r.viscous_force_n},
              {"particles", static_cast<double>(r.particles)},
              {"wall_s", r.wall_s}};
  }
  print_values(o, values, j);
}

void run_probe(const ProbeOptions& o) {
  if (o.env == "gravel") return run_gravel(o);
  if (o.env == "fluid") return run_fluid(o);
  if (o.test != "plate-sinkage" && o.test != "plate-drag")
    throw InputError("--test", "test", "unknown probe '" + o.test +
                                           "'; known: plate-sinkage, plate-drag");
  check_range("--grid-spacing", o.grid_spacing_m, 0.0, 0.02, "m");
  EnvironmentOptions eo;
  eo.material = o.soil;
  eo.grid_spacing_m = o.grid_spacing_m;
  const double fit = std::min(eo.container_x_m, eo.container_y_m) - 0.02;
  nlohmann::json j;
  j["env"] = o.env;
  j["test"] = o.test;
  std::ostringstream human;
  if (o.test == "plate-sinkage") {
    check_range("--plate-size", o.plate_size_m, 0.0, fit, "m (must fit the container)");
    check_range("--load", o.load_n, 0.0, 1e5, "N");
    auto env = make_environment(o.env, eo);
    probes::PlateSinkageOptions po;
    po.x_m = po.y_m = 0.5 * o.grid_spacing_m;  // edges between nodes (soil_probes.hpp)
    const probes::PlateSample s = probes::plate_sinkage(*env, o.plate_size_m, o.load_n, po);
    const double pressure = o.load_n / (o.plate_size_m * o.plate_size_m);
    j["plate_size_m"] = o.plate_size_m;
    j["load_n"] = o.load_n;
    j["sinkage_m"] = s.sinkage_m;
    j["pressure_pa"] = pressure;
    j["force_n"] = s.force_n;
    human << "probe " << o.test << " in " << o.env << "\n"
          << "  plate " << fmt(o.plate_size_m) << " m square, load " << fmt(o.load_n)
          << " N (ramped over " << fmt(po.ramp_s) << " s, held " << fmt(po.hold_s) << " s)\n"
          << "  sinkage_m          " << fmt(s.sinkage_m) << "\n"
          << "  pressure_pa        " << fmt(pressure) << "\n";
    if (const auto* soil = dynamic_cast<const soil::ScmTerrain*>(env.get())) {
      const double b = soil::square_plate_b_m(o.plate_size_m);
      const double ref = soil::bekker_sinkage_m(soil->params(), b, pressure);
      j["soil"] = soil->params().name;
      j["bekker_sinkage_m"] = ref;
      j["bekker_b_m"] = b;
      j["patch_b_m"] = soil->last_stats().last_patch_b_m;
      j["relative_error"] = std::abs(s.sinkage_m - ref) / ref;
      human << "  bekker_sinkage_m   " << fmt(ref) << "  (b = " << fmt(b) << " m; model patch b = "
            << fmt(soil->last_stats().last_patch_b_m) << " m)\n"
            << "  relative_error     " << fmt(std::abs(s.sinkage_m - ref) / ref) << "\n"
            << "  soil               " << soil->params().name << "\n";
    }
  } else {
    check_range("--depth", o.depth_m, 0.0, eo.container_depth_m, "m");
    check_range("--speed", o.speed_mps, 0.0, 2.0, "m/s");
    check_range("--width", o.width_m, 0.0, std::min(eo.container_y_m - 0.02, 0.2), "m");
    check_range("--distance", o.distance_m, 0.0, eo.container_x_m - 0.04, "m");
    auto env = make_environment(o.env, eo);
    probes::PlateDragOptions po;
    po.depth_m = o.depth_m;
    po.speed_mps = o.speed_mps;
    po.width_m = o.width_m;
    po.distance_m = o.distance_m;
    po.height_m = o.depth_m + 0.05;
    const probes::PlateDragResult r = probes::plate_drag(*env, po);
    j["depth_m"] = o.depth_m;
    j["speed_mps"] = o.speed_mps;
    j["width_m"] = o.width_m;
    j["thickness_m"] = po.thickness_m;
    j["distance_m"] = o.distance_m;
    j["mean_drag_n"] = r.mean_drag_n;
    j["mean_lift_n"] = r.mean_lift_n;
    j["peak_drag_n"] = r.peak_drag_n;
    human << "probe " << o.test << " in " << o.env << "\n"
          << "  vertical plate " << fmt(o.width_m) << " m wide, " << fmt(po.thickness_m)
          << " m thick, lower edge at " << fmt(o.depth_m) << " m, " << fmt(o.speed_mps)
          << " m/s over " << fmt(o.distance_m) << " m\n"
          << "  mean_drag_n        " << fmt(r.mean_drag_n) << "  (second half of the drag)\n"
          << "  mean_lift_n        " << fmt(r.mean_lift_n) << "\n"
          << "  peak_drag_n        " << fmt(r.peak_drag_n) << "\n";
    if (const auto* soil = dynamic_cast<const soil::ScmTerrain*>(env.get())) {
      const double rankine = soil::rankine_passive_force_n(soil->params(), o.width_m, o.depth_m);
      j["soil"] = soil->params().name;
      j["lateral_resistance"] = soil->params().lateral_resistance;
      j["rankine_passive_n"] = rankine;
      human << "  rankine_passive_n  " << fmt(rankine) << "  (lateral term "
            << (soil->params().lateral_resistance ? "on" : "off") << ")\n"
            << "  soil               " << soil->params().name << "\n";
    }
  }
  print(o.json ? j.dump(2) + "\n" : human.str());
}

void setup(CLI::App& app) {
  auto* cmd = app.add_subcommand("probe", "Standard physical probes in an environment");
  auto o = std::make_shared<ProbeOptions>();
  cmd->add_option("--env", o->env, "environment: soil, gravel or fluid")->required();
  cmd->add_option("--test", o->test,
                  "soil: plate-sinkage | plate-drag; gravel and fluid: see --material, --fluid")
      ->required();
  cmd->add_option("--soil", o->soil, "soil preset name or user preset .toml file");
  cmd->add_option("--plate-size", o->plate_size_m, "plate side W, m (plate-sinkage)");
  cmd->add_option("--load", o->load_n, "vertical load, N (plate-sinkage)");
  auto* depth = cmd->add_option("--depth", o->depth_m,
                                "lower edge depth, m (plate-drag); box top depth (fluid submerged-box)");
  auto* speed = cmd->add_option("--speed", o->speed_mps, "drag speed, m/s (plate-drag)");
  cmd->add_option("--width", o->width_m, "plate width across the motion, m (plate-drag)");
  cmd->add_option("--distance", o->distance_m, "drag distance, m (plate-drag)");
  cmd->add_option("--grid-spacing", o->grid_spacing_m, "terrain grid spacing, m (soil)");
  cmd->add_option("--material", o->material,
                  "gravel preset or .toml (gravel; tests: settle, repose, plate-drag, intrusion, "
                  "bed-benchmark, stride)");
  cmd->add_option("--fluid", o->fluid, "water preset or .toml (fluid; tests: submerged-box, "
                  "dam-break, plate-drag)");
  cmd->add_option("--box", o->box, "box size X,Y,Z in m (fluid submerged-box)");
  cmd->add_option("--column-width", o->column_width_m, "water column width A, m (fluid dam-break)");
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->callback([o, depth, speed] {
    o->depth_given = depth->count() > 0;
    o->speed_given = speed->count() > 0;
    run_probe(*o);
  });
}

}  // namespace

TARSUS_COMMAND(100, setup);

}  // namespace tarsus::cli
