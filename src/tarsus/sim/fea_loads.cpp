#include "tarsus/sim/fea_loads.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>

#include "tarsus/core/error.hpp"
#include "tarsus/core/version.hpp"
#include "tarsus/env/preset_toml.hpp"
#include "tarsus/fea/screen.hpp"
#include "tarsus/genome/genome.hpp"
#include "tarsus/robot/kinematics.hpp"

#ifndef TARSUS_DEFAULT_CONFIG_DIR
#define TARSUS_DEFAULT_CONFIG_DIR "configs"
#endif

namespace tarsus {

namespace {

namespace fs = std::filesystem;

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// Fills the per-stride peaks of one evaluated leg from its trace, the tibia poses per step
// and the model's per-step pressures.
void stride_peaks(const GenomeEvaluation& ev, const std::vector<Eigen::Isometry3d>& poses,
                  const std::vector<double>& model_pressure_pa, const LegModel& model,
                  StrideLoadSample& s) {
  const std::vector<StrideSample>& trace = ev.stride.trace;
  const TriangleMesh tibia_mesh = tibia_mesh_in_tibia_frame(ev.mesh, model);
  // Lowest point below the surface over the stride.
  for (const Eigen::Isometry3d& pose : poses) {
    double zmin = 0.0;
    for (const Vec3& v : tibia_mesh.vertices) zmin = std::min(zmin, (pose * v).z());
    s.immersion_depth_m = std::max(s.immersion_depth_m, -zmin);
  }
  std::size_t peak = 0;
  for (std::size_t n = 0; n < trace.size(); ++n)
    if (trace[n].force_n.norm() > trace[peak].force_n.norm()) peak = n;
  if (trace.empty() || peak >= poses.size()) return;
  const Vec3 f_world = trace[peak].force_n;
  s.peak_force_n = f_world.norm();
  // grid → tibia → world; F in the grid frame = Rᵀ F.
  const Mat3 grid_to_world = poses[peak].linear() * grid_to_tibia_rotation();
  s.peak_force_grid_n = grid_to_world.transpose() * f_world;
  const double model_peak = model_pressure_pa.empty()
                                ? 0.0
                                : *std::max_element(model_pressure_pa.begin(), model_pressure_pa.end());
  if (model_peak > 0.0) {
    s.peak_contact_pressure_pa = model_peak;
    s.pressure_from_model = true;
  } else {
    s.peak_contact_pressure_pa = contact_pressure_from_force(tibia_mesh, poses[peak], f_world);
  }
}

}  // namespace

double percentile_linear(std::vector<double> v, double q) {
  if (v.empty()) throw std::invalid_argument("percentile_linear: no values");
  std::sort(v.begin(), v.end());
  const double h = (static_cast<double>(v.size()) - 1.0) * std::clamp(q, 0.0, 100.0) / 100.0;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

double contact_pressure_from_force(const TriangleMesh& mesh, const Eigen::Isometry3d& pose,
                                   const Vec3& force_n, double surface_z_m) {
  const double f = force_n.norm();
  if (!(f > 0.0)) return 0.0;
  const Vec3 d = force_n / f;
  double area = 0.0;
  for (const auto& t : mesh.triangles) {
    const Vec3 a = pose * mesh.vertices[static_cast<std::size_t>(t[0])];
    const Vec3 b = pose * mesh.vertices[static_cast<std::size_t>(t[1])];
    const Vec3 c = pose * mesh.vertices[static_cast<std::size_t>(t[2])];
    if ((a.z() + b.z() + c.z()) / 3.0 >= surface_z_m) continue;
    const Vec3 n2 = (b - a).cross(c - a);  // 2·area·n̂
    area += 0.5 * std::max(0.0, -n2.dot(d));
  }
  return area > 0.0 ? f / area : 0.0;
}

FeaLoadsMeasurement measure_fea_loads(const std::string& environment, const std::string& preset,
                                      const EvaluationConfig& base_config, Environment& env,
                                      const FeaLoadsOptions& o, const FeaLoadsProgress& progress) {
  if (o.legs < 1 || o.legs > 100000)
    throw InputError("--legs", "", "value " + std::to_string(o.legs) + " outside [1, 100000]");
  if (!(o.percentile >= 0.0 && o.percentile <= 100.0))
    throw InputError("--percentile", "", "value " + format_number(o.percentile) + " outside [0, 100]");
  if (!(o.safety_factor >= 1.0 && o.safety_factor <= 100.0))
    throw InputError("--safety-factor", "", "value " + format_number(o.safety_factor) + " outside [1, 100]");

  EvaluationConfig config = base_config;
  config.fea_loads.reset();
  const int n_steps = config.gait.steps;
  std::vector<Eigen::Isometry3d> poses(static_cast<std::size_t>(n_steps) + 1);
  std::vector<double> pressure(static_cast<std::size_t>(n_steps) + 1);
  int frames = 0;
  config.stride.keep_trace = true;
  config.stride.frame_every = 1;
  // Called before step n's environment step: the model's pressure is that of step n − 1.
  config.stride.on_frame = [&](int step, double, const LegKinematics& k) {
    const auto i = static_cast<std::size_t>(std::min(step, n_steps));
    if (step < n_steps) poses[i] = k.tibia_pose;
    if (step > 0) pressure[i - 1] = env.max_contact_pressure_pa();
    frames = step + 1;
  };

  FeaLoadsMeasurement m;
  std::vector<GenomeEvaluation> kept;  // grids for the screen afterwards
  const int max_draws = 50 * o.legs;
  while (static_cast<int>(m.samples.size()) < o.legs) {
    if (m.drawn >= max_draws)
      throw InputError("fea-loads", "", "only " + std::to_string(m.samples.size()) + " of " +
                                            std::to_string(m.drawn) + " random genomes reached a stride");
    const int leg = m.drawn++;
    Rng rng(o.seed, kFeaLoadsStream, static_cast<std::uint64_t>(leg));
    const Genome g = random_genome(rng);
    frames = 0;
    std::fill(pressure.begin(), pressure.end(), 0.0);
    const auto t0 = std::chrono::steady_clock::now();
    GenomeEvaluation ev = evaluate_genome_detailed(g, config, env);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (ev.stride.steps_completed == 0 && !ev.record.ok()) continue;  // no stride: disconnected etc.
    StrideLoadSample s;
    s.leg = leg;
    s.ok = ev.record.ok();
    s.reject_reason = ev.record.reject_reason;
    s.voxels = ev.record.voxel_count;
    s.time_s = seconds;
    const std::vector<Eigen::Isometry3d> used(poses.begin(),
                                              poses.begin() + std::min(frames, n_steps));
    const std::vector<double> used_p(pressure.begin(), pressure.begin() + std::min(frames, n_steps));
    stride_peaks(ev, used, used_p, config.robot, s);
    m.samples.push_back(s);
    if (o.screen_legs) kept.push_back(std::move(ev));
    if (progress) progress(m.samples.back(), static_cast<int>(m.samples.size()), o.legs);
  }

  // The loads: percentile of the per-stride peaks (completed strides; an unstable stride
  // still counts up to where it stopped), direction the mean of the peak-force directions.
  std::vector<double> p, f, depth;
  Vec3 dir_sum = Vec3::Zero();
  bool all_model = true;
  for (const StrideLoadSample& s : m.samples) {
    p.push_back(s.peak_contact_pressure_pa);
    f.push_back(s.peak_force_n);
    depth.push_back(s.immersion_depth_m);
    if (s.peak_force_n > 0.0) dir_sum += s.peak_force_grid_n / s.peak_force_n;
    all_model = all_model && s.pressure_from_model;
  }
  const Vec3 dir = dir_sum.norm() > 1e-12 ? Vec3(dir_sum.normalized()) : Vec3(0.0, -1.0, 0.0);
  fea::StoredLoads& st = m.stored;
  st.preset = preset;
  st.loads.environment = environment;
  const double p_q = percentile_linear(p, o.percentile);
  const double f_q = percentile_linear(f, o.percentile);
  st.loads.contact_pressure_pa = o.safety_factor * p_q;
  st.loads.pressure_direction = dir;
  st.loads.immersion_depth_m = percentile_linear(depth, o.percentile);
  st.loads.peak_foot_force_n = o.safety_factor * f_q * dir;
  fea::LoadsProvenance& pv = st.provenance;
  pv.preset = preset;
  pv.legs = o.legs;
  pv.seed = o.seed;
  pv.percentile = o.percentile;
  pv.safety_factor = o.safety_factor;
  pv.contact_pressure_percentile_pa = p_q;
  pv.peak_foot_force_percentile_n = f_q;
  pv.pressure_source = all_model ? "environment model (Environment::max_contact_pressure_pa)"
                                 : "force / immersed projected area (contact_pressure_from_force)";
  pv.stride_steps = n_steps;
  pv.date_utc = utc_now();
  pv.tool_version = kVersion;
  pv.command = "tarsus fea-loads --env " + environment + " --preset " + preset + " --legs " +
               std::to_string(o.legs) + " --seed " + std::to_string(o.seed) + " --percentile " +
               format_number(o.percentile) + " --safety-factor " + format_number(o.safety_factor);
  st.loads.provenance = pv.command + " (" + pv.date_utc + ")";

  if (o.screen_legs) {
    for (std::size_t i = 0; i < kept.size(); ++i) {
      const fea::LoadCase lc = fea::load_case_from_environment(st.loads, kept[i].grid);
      const fea::ScreenResult r = fea::screen_leg(kept[i].grid, config.material, lc);
      m.samples[i].screen_survives = r.survives;
      m.samples[i].screen_reason = r.reason;
      ++pv.screened_legs;
      pv.screen_rejected += r.survives ? 0 : 1;
    }
  }
  return m;
}

std::string default_preset_name(const std::string& environment) {
  if (environment == "soil") return "dry-sand";
  if (environment == "gravel") return "gravel-8mm";
  if (environment == "fluid") return "water";
  return "default";
}

std::string config_dir() {
  const char* d = std::getenv("TARSUS_CONFIG_DIR");
  return d != nullptr && *d != '\0' ? std::string(d) : std::string(TARSUS_DEFAULT_CONFIG_DIR);
}

std::string fea_loads_path(const std::string& environment, const std::string& material) {
  if (!material.empty() && names_preset_file(material)) {
    std::string base = material;
    if (base.size() > 5 && base.compare(base.size() - 5, 5, ".toml") == 0) base.resize(base.size() - 5);
    return base + ".fea-loads.toml";
  }
  const std::string preset = material.empty() ? default_preset_name(environment) : material;
  return (fs::path(config_dir()) / environment / (preset + ".fea-loads.toml")).string();
}

fea::StoredLoads load_fea_loads_file(const std::string& path, const std::string& environment) {
  fea::StoredLoads s = fea::load_loads_file(path);
  if (s.loads.environment != environment)
    throw InputError(path, "environment",
                     "'" + s.loads.environment + "' but the loads are used for environment '" +
                         environment + "'");
  return s;
}

fea::StoredLoads load_stored_fea_loads(const std::string& environment, const std::string& material) {
  const std::string path = fea_loads_path(environment, material);
  if (!fs::exists(path)) {
    const std::string preset = material.empty() ? default_preset_name(environment) : material;
    throw InputError(path, "",
                     "no FEA loads for environment '" + environment + "' preset '" + preset +
                         "': make them with `tarsus fea-loads --env " + environment + " --preset " +
                         preset + "` (or switch the screen off: evaluate --no-fea, run config [fea] "
                         "screen = false)");
  }
  return load_fea_loads_file(path, environment);
}

}  // namespace tarsus
