// tarsus fea-loads --env E [--preset P] [--legs N] [--seed S] [--percentile Q]
//                  [--safety-factor F] [--robot F.toml] [--gait F.toml] [-o FILE] [--json]
// Regenerates the stored FEA loads of an environment preset from strides of random legs
// (sim/fea_loads.hpp, docs/fea.md): writes configs/<env>/<preset>.fea-loads.toml (or -o).
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "command.hpp"
#include "tarsus/core/error.hpp"
#include "tarsus/core/file_io.hpp"
#include "tarsus/env/registry.hpp"
#include "tarsus/robot/robot_config.hpp"
#include "tarsus/sim/fea_loads.hpp"

namespace tarsus::cli {

namespace {

namespace fs = std::filesystem;

struct FeaLoadsCliOptions {
  std::string env;
  std::string preset;
  int legs = 20;
  std::string seed = "1";
  double percentile = 95.0;
  double safety_factor = 1.5;
  std::string robot, gait, output;
  bool json = false;
};

std::uint64_t parse_seed(const std::string& s) {
  const std::string max = "9223372036854775807";
  if (s.empty() || s.size() > max.size() || s.find_first_not_of("0123456789") != std::string::npos ||
      (s.size() == max.size() && s > max))
    throw InputError("--seed", "", "value '" + s + "' is not an integer in [0, 9223372036854775807]");
  return std::stoull(s);
}

nlohmann::json vec_json(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

void run_fea_loads(const FeaLoadsCliOptions& o) {
  // 1. Everything checked before any stride runs or anything is written.
  FeaLoadsOptions opts;
  opts.legs = o.legs;
  opts.seed = parse_seed(o.seed);
  opts.percentile = o.percentile;
  opts.safety_factor = o.safety_factor;
  EvaluationConfig config;
  load_robot_and_gait(o.robot, o.gait, config.robot, config.gait);
  EnvironmentOptions env_options;
  env_options.material = o.preset;
  env_options.material_source = "--preset";
  std::unique_ptr<Environment> env = make_environment(o.env, env_options);
  const std::string preset = o.preset.empty() ? default_preset_name(o.env) : o.preset;
  const std::string out = o.output.empty() ? fea_loads_path(o.env, o.preset) : o.output;
  const fs::path parent = fs::absolute(fs::path(out)).parent_path();
  if (!fs::is_directory(parent))
    throw InputError(o.output.empty() ? "fea-loads" : "-o", "path",
                     "folder '" + parent.string() + "' of '" + out + "' does not exist");

  // 2. Strides (progress on stderr: gravel and fluid take tens of seconds per leg).
  const FeaLoadsMeasurement m = measure_fea_loads(
      o.env, preset, config, *env, opts, [](const StrideLoadSample& s, int done, int total) {
        std::fprintf(stderr, "fea-loads: leg %d/%d (draw %d, %d voxels): p %.4g Pa, |F| %.4g N, depth %.4g m, %.2f s\n",
                     done, total, s.leg, s.voxels, s.peak_contact_pressure_pa, s.peak_force_n,
                     s.immersion_depth_m, s.time_s);
      });
  fea::StoredLoads stored = m.stored;
  if (!o.robot.empty()) stored.provenance.command += " --robot " + o.robot;
  if (!o.gait.empty()) stored.provenance.command += " --gait " + o.gait;
  if (!o.output.empty()) stored.provenance.command += " -o " + o.output;
  write_file_atomic(out, fea::loads_to_toml(stored));

  // 3. Report.
  const fea::EnvironmentLoads& l = stored.loads;
  const fea::LoadsProvenance& p = stored.provenance;
  const double rejected = p.screened_legs > 0 ? static_cast<double>(p.screen_rejected) / p.screened_legs : 0.0;
  if (o.json) {
    nlohmann::json j;
    j["environment"] = l.environment;
    j["preset"] = stored.preset;
    j["file"] = out;
    j["contact_pressure_pa"] = l.contact_pressure_pa;
    j["pressure_direction"] = vec_json(l.pressure_direction);
    j["immersion_depth_m"] = l.immersion_depth_m;
    j["peak_foot_force_n"] = vec_json(l.peak_foot_force_n);
    j["legs"] = p.legs;
    j["drawn"] = m.drawn;
    j["seed"] = p.seed;
    j["percentile"] = p.percentile;
    j["safety_factor"] = p.safety_factor;
    j["contact_pressure_percentile_pa"] = p.contact_pressure_percentile_pa;
    j["peak_foot_force_percentile_n"] = p.peak_foot_force_percentile_n;
    j["pressure_source"] = p.pressure_source;
    j["screened_legs"] = p.screened_legs;
    j["screen_rejected"] = p.screen_rejected;
    j["screen_rejected_fraction"] = rejected;
    nlohmann::json samples = nlohmann::json::array();
    for (const StrideLoadSample& s : m.samples)
      samples.push_back({{"leg", s.leg},
                         {"ok", s.ok},
                         {"reject_reason", s.reject_reason},
                         {"voxels", s.voxels},
                         {"peak_contact_pressure_pa", s.peak_contact_pressure_pa},
                         {"pressure_from_model", s.pressure_from_model},
                         {"peak_force_n", s.peak_force_n},
                         {"peak_force_grid_n", vec_json(s.peak_force_grid_n)},
                         {"immersion_depth_m", s.immersion_depth_m},
                         {"time_s", s.time_s},
                         {"screen_survives", s.screen_survives},
                         {"screen_reason", s.screen_reason}});
    j["samples"] = samples;
    print(j.dump(2) + "\n");
    return;
  }
  std::ostringstream s;
  char line[256];
  s << "leg  voxels  peak p kPa  peak |F| N  depth mm  time s  screen\n";
  for (const StrideLoadSample& x : m.samples) {
    std::snprintf(line, sizeof line, "%3d  %6d  %10.2f  %10.2f  %8.1f  %6.2f  %s\n", x.leg, x.voxels,
                  1e-3 * x.peak_contact_pressure_pa, x.peak_force_n, 1e3 * x.immersion_depth_m, x.time_s,
                  x.screen_survives ? "survives" : "rejected");
    s << line;
  }
  std::snprintf(line, sizeof line,
                "%s (%s): %g th percentile over %d legs (%d drawn, seed %llu) × safety factor %g\n",
                l.environment.c_str(), stored.preset.c_str(), p.percentile, p.legs, m.drawn,
                static_cast<unsigned long long>(p.seed), p.safety_factor);
  s << line;
  std::snprintf(line, sizeof line, "contact_pressure_pa %.6g (percentile %.6g; %s)\n", l.contact_pressure_pa,
                p.contact_pressure_percentile_pa, p.pressure_source.c_str());
  s << line;
  std::snprintf(line, sizeof line, "peak_foot_force_n   [%.4g, %.4g, %.4g] (|F| percentile %.6g N)\n",
                l.peak_foot_force_n.x(), l.peak_foot_force_n.y(), l.peak_foot_force_n.z(),
                p.peak_foot_force_percentile_n);
  s << line;
  std::snprintf(line, sizeof line, "pressure_direction  [%.4f, %.4f, %.4f] (grid frame), immersion_depth_m %.4g\n",
                l.pressure_direction.x(), l.pressure_direction.y(), l.pressure_direction.z(),
                l.immersion_depth_m);
  s << line;
  std::snprintf(line, sizeof line, "screen with these loads rejects %d of %d sampled legs (%.1f %%)\n",
                p.screen_rejected, p.screened_legs, 100.0 * rejected);
  s << line << "wrote " << out << "\n";
  print(s.str());
}

void setup_fea_loads(CLI::App& app) {
  auto o = std::make_shared<FeaLoadsCliOptions>();
  CLI::App* sub = app.add_subcommand(
      "fea-loads", "Regenerate an environment preset's FEA loads from strides of random legs");
  sub->add_option("--env", o->env, "Environment (soil, gravel, fluid)")->required()->type_name("E");
  sub->add_option("--preset", o->preset, "Material preset name or preset TOML (default: the model's)")
      ->type_name("P");
  sub->add_option("--legs", o->legs, "Random legs with a stride, 1 to 100000 (gravel/fluid: ~30 s+ each)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  sub->add_option("--seed", o->seed, "Seed of the random legs, 0 to 2^63-1")->type_name("S")->capture_default_str();
  sub->add_option("--percentile", o->percentile, "Percentile of the per-stride peaks, 0 to 100")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  sub->add_option("--safety-factor", o->safety_factor, "Multiplies the percentile, 1 to 100")
      ->check(CLI::Range(1.0, 100.0))
      ->capture_default_str();
  sub->add_option("--robot", o->robot, "Robot leg TOML (default: configs/robot/flexipod.toml values)")
      ->type_name("F.toml");
  sub->add_option("--gait", o->gait, "Gait TOML (default: configs/gait/study.toml values)")->type_name("F.toml");
  sub->add_option("-o,--output", o->output,
                  "Write here instead of configs/<env>/<preset>.fea-loads.toml")
      ->type_name("FILE");
  sub->add_flag("--json", o->json, "Print a JSON object (with every leg's peaks)");
  sub->callback([o] { run_fea_loads(*o); });
}

}  // namespace

TARSUS_COMMAND(26, setup_fea_loads);

}  // namespace tarsus::cli
