// tarsus evaluate (GENOME.json | --mesh LEG.stl|LEG.obj [--unit mm|m] [--align]
//                  [--allow-self-intersection] [--voxels V.json]
//                  | --voxels V.json) --env soil [--soil PRESET] [--robot F.toml] [--gait F.toml]
//                 [--lanes N] [--trace F.csv] [--frames DIR] [--frame-every N] [--json]
// One evaluation (DESIGN §1): shape, FEA screen, one stride in the environment; prints the
// fitness, τ̄, the environment's part of it, δ and per-joint torque statistics. Gravel with
// --lanes N: N strides, the leg's path shifted 3 mm sideways each (one DEM stride is one
// chaotic sample), fitness and torques their means (sim/evaluate.hpp).
// A leg given as a mesh (shape/leg_mesh.hpp: checked, in the grid frame of `tarsus shape`)
// is voxelised (shape/mesh_voxelize.hpp, or the voxels of --voxels) for δ and the FEA
// screen and simulated as the mesh itself; a leg given as voxels alone gets its surface
// built as a genome's would. Repairs of the mesh are printed as warnings on stderr.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "command.hpp"
#include "tarsus/analysis/summary_stats.hpp"
#include "tarsus/core/error.hpp"
#include "tarsus/core/file_io.hpp"
#include "tarsus/core/units.hpp"
#include "tarsus/env/registry.hpp"
#include "tarsus/genome/genome_json.hpp"
#include "tarsus/robot/kinematics.hpp"
#include "tarsus/robot/robot_config.hpp"
#include "tarsus/shape/leg_mesh.hpp"
#include "tarsus/shape/mesh_io.hpp"
#include "tarsus/shape/mesh_voxelize.hpp"
#include "tarsus/shape/voxel_json.hpp"
#include "tarsus/sim/evaluate.hpp"
#include "tarsus/sim/fea_loads.hpp"
#include "tarsus/sim/vtk.hpp"

namespace tarsus::cli {

namespace {

namespace fs = std::filesystem;

struct EvaluateOptions {
  std::string genome;
  std::string mesh;
  std::string unit = "mm";
  bool align = false;
  bool allow_self_intersection = false;
  std::string voxels;
  std::string env = "soil";
  std::string soil;
  std::string robot;
  std::string gait;
  std::string trace;
  std::string frames;
  int frame_every = 100;
  int lanes = 1;  // gravel: mean over this many lanes 3 mm apart
  bool no_fea = false;
  bool json = false;
};

// The folder a file will be written into must exist (checked before any work).
void check_output_folder(const std::string& path, const std::string& flag) {
  const fs::path parent = fs::absolute(fs::path(path)).parent_path();
  if (!fs::is_directory(parent)) {
    throw InputError(flag, "path", "folder '" + parent.string() + "' of '" + path + "' does not exist");
  }
}

std::string trace_csv(const StrideResult& s) {
  std::string out =
      "t_s,coxa_cmd_rad,femur_cmd_rad,tibia_cmd_rad,coxa_rad,femur_rad,tibia_rad,"
      "coxa_torque_nm,femur_torque_nm,tibia_torque_nm,force_x_n,force_y_n,force_z_n\n";
  char buf[512];
  for (const StrideSample& r : s.trace) {
    std::snprintf(buf, sizeof buf, "%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n",
                  r.t_s, r.q_cmd_rad[0], r.q_cmd_rad[1], r.q_cmd_rad[2], r.q_rad[0], r.q_rad[1],
                  r.q_rad[2], r.torque_nm[0], r.torque_nm[1], r.torque_nm[2], r.force_n.x(),
                  r.force_n.y(), r.force_n.z());
    out += buf;
  }
  return out;
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

// The leg when it is not a genome: a checked mesh and/or voxels on the study's grid.
struct LegInput {
  std::optional<TriangleMesh> mesh;
  VoxelGrid grid;
  std::vector<std::string> warnings;
};

LegInput read_leg_input(const EvaluateOptions& opt, const EvaluationConfig& config) {
  LegInput in;
  if (opt.unit != "mm" && opt.unit != "m")
    throw InputError("--unit", "", "value '" + opt.unit + "' not allowed (mm or m)");
  if (opt.mesh.empty() && (opt.align || opt.unit != "mm"))
    throw InputError(opt.align ? "--align" : "--unit", "", "given without --mesh");
  if (!opt.mesh.empty()) {
    LegMeshOptions mo;
    mo.unit_per_m = opt.unit == "m" ? 1.0 : kMillimetresPerMetre;
    mo.align = opt.align;
    mo.allow_self_intersection = opt.allow_self_intersection;
    mo.check_length = opt.voxels.empty();  // with the leg's voxels, their own check decides
    mo.grid = config.voxelize;
    LegMesh leg = load_leg_mesh(opt.mesh, mo);
    in.mesh = std::move(leg.mesh);
    in.warnings = std::move(leg.warnings);
  }
  if (!opt.voxels.empty()) {
    in.grid = voxel_grid_from_json(read_text_file(opt.voxels), opt.voxels);
    const VoxelizeOptions& v = config.voxelize;
    if (in.grid.nx() != v.nx || in.grid.ny() != v.ny || in.grid.nz() != v.nz ||
        std::abs(in.grid.voxel_size_m() - v.voxel_size_m) > 1e-12)
      throw InputError(opt.voxels, "dims",
                       "grid " + std::to_string(in.grid.nx()) + "×" + std::to_string(in.grid.ny()) + "×" +
                           std::to_string(in.grid.nz()) + " of " + format_number(in.grid.voxel_size_m()) +
                           " m voxels; evaluation needs the study's " + std::to_string(v.nx) + "×" +
                           std::to_string(v.ny) + "×" + std::to_string(v.nz) + " grid of " +
                           format_number(v.voxel_size_m) + " m");
  } else {
    in.grid = voxelize_mesh(*in.mesh, config.voxelize);
  }
  return in;
}

void run_evaluate(const EvaluateOptions& opt) {
  // Everything is read and checked before anything is computed or written.
  const bool from_genome = !opt.genome.empty();
  if (from_genome == (!opt.mesh.empty() || !opt.voxels.empty()))
    throw InputError("evaluate", "", "give exactly one leg: GENOME.json, or --mesh LEG.stl (with or without --voxels), or --voxels V.json");
  const std::string leg_name = from_genome ? opt.genome : !opt.mesh.empty() ? opt.mesh : opt.voxels;
  Genome genome;
  if (from_genome) genome = genome_from_json(read_text_file(opt.genome), opt.genome);
  EvaluationConfig config;
  LegInput leg;
  if (!from_genome) {
    leg = read_leg_input(opt, config);
    for (const std::string& w : leg.warnings) std::fprintf(stderr, "warning: %s: %s\n", opt.mesh.c_str(), w.c_str());
  }
  load_robot_and_gait(opt.robot, opt.gait, config.robot, config.gait);
  EnvironmentOptions env_options;
  env_options.material = opt.soil;
  env_options.material_source = "--soil";
  check_lanes(opt.env, opt.lanes, "--lanes", "");
  if (opt.lanes > 1 && !opt.frames.empty())
    throw InputError("--frames", "", "shows one stride: give --lanes 1 with --frames");
  const std::vector<std::unique_ptr<Environment>> envs =
      make_lane_environments(opt.env, env_options, opt.lanes, "--lanes", "");
  std::vector<Environment*> lanes;
  for (const auto& e : envs) lanes.push_back(e.get());
  Environment* env = lanes.front();
  if (!opt.no_fea) config.fea_loads = load_stored_fea_loads(opt.env, opt.soil).loads;  // docs/fea.md
  if (!opt.trace.empty()) check_output_folder(opt.trace, "--trace");
  if (!opt.frames.empty()) {
    check_output_folder(opt.frames, "--frames");
    if (fs::exists(opt.frames) && !fs::is_directory(opt.frames)) {
      throw InputError("--frames", "path", "'" + opt.frames + "' exists and is not a folder");
    }
  }

  // Frames: the tibia pose (and the terrain or the particles, when the environment has them)
  // every N steps.
  std::vector<std::pair<int, Eigen::Isometry3d>> poses;
  std::vector<std::string> terrain, particles;
  config.stride.keep_trace = !opt.trace.empty();
  if (!opt.frames.empty()) {
    config.stride.frame_every = opt.frame_every;
    config.stride.on_frame = [&](int step, double, const LegKinematics& k) {
      poses.emplace_back(step, k.tibia_pose);
      HeightField hf;
      terrain.push_back(env->height_field(hf) ? height_field_to_vtp(hf) : std::string());
      ParticleSet ps;
      particles.push_back(env->particles(ps) ? particles_to_vtp(ps) : std::string());
    };
  }

  const std::span<Environment* const> lane_span(lanes);
  const GenomeEvaluation ev =
      from_genome ? evaluate_genome_detailed(genome, config, lane_span)
                  : evaluate_leg_detailed(leg.grid, leg.mesh ? &*leg.mesh : nullptr, config, lane_span);
  const EvaluationRecord& r = ev.record;

  if (!opt.trace.empty()) write_file_atomic(opt.trace, trace_csv(ev.stride));
  if (!opt.frames.empty()) {
    fs::create_directories(opt.frames);
    // grid frame → tibia frame, then the posed tibia frame → world.
    Eigen::Isometry3d grid_to_tibia = Eigen::Isometry3d::Identity();
    grid_to_tibia.linear() = grid_to_tibia_rotation();
    grid_to_tibia.translation() = -(grid_to_tibia_rotation() * config.robot.tibia_attach_grid_m);
    for (std::size_t f = 0; f < poses.size(); ++f) {
      char name[64];
      std::snprintf(name, sizeof name, "leg_%05d.vtp", poses[f].first);
      write_file_atomic(fs::path(opt.frames) / name, mesh_to_vtp(ev.mesh, poses[f].second * grid_to_tibia));
      if (!terrain[f].empty()) {
        std::snprintf(name, sizeof name, "terrain_%05d.vtp", poses[f].first);
        write_file_atomic(fs::path(opt.frames) / name, terrain[f]);
      }
      if (!particles[f].empty()) {
        std::snprintf(name, sizeof name, "particles_%05d.vtp", poses[f].first);
        write_file_atomic(fs::path(opt.frames) / name, particles[f]);
      }
    }
  }

  const StrideResult& s = ev.stride;
  if (opt.json) {
    nlohmann::json j;
    j["genome"] = opt.genome;
    j["leg"] = leg_name;
    j["input"] = from_genome ? "genome" : opt.mesh.empty() ? "voxels" : opt.voxels.empty() ? "mesh" : "mesh+voxels";
    if (!from_genome) {
      j["mesh"] = opt.mesh;
      j["voxels"] = opt.voxels;
      j["warnings"] = leg.warnings;
      j["dropped_floating_voxels"] = ev.dropped_voxels;
      j["faces"] = ev.mesh.face_count();
    }
    j["environment"] = opt.env;
    j["status"] = r.ok() ? "ok" : "rejected";
    if (!r.ok()) {
      j["reject_kind"] = r.reject_kind;
      j["reject_reason"] = r.reject_reason;
    }
    j["fitness"] = number_or_null(r.fitness);
    j["torque_mean_nm"] = r.torque_mean_nm;
    j["env_torque_mean_nm"] = r.env_torque_mean_nm;
    j["occupancy_percent"] = r.occupancy_percent;
    j["voxel_count"] = r.voxel_count;
    j["tibia_mass_kg"] = ev.tibia.mass_kg;
    j["fea_screened"] = ev.fea_screened;
    j["steps"] = s.steps_completed;
    j["saturated_fraction"] = s.saturated_fraction;
    j["saturated_time_s"] = s.saturated_fraction * config.gait.period_s;
    j["max_tracking_error_rad"] = s.max_tracking_error_rad;
    j["peak_force_n"] = s.peak_force_n;
    j["mount_height_m"] = s.mount_height_m;
    nlohmann::json joints = nlohmann::json::object();
    for (int k = 0; k < kLegJoints; ++k) {
      const JointTorqueStats& js = r.joints[static_cast<std::size_t>(k)];
      joints[joint_name(k)] = {{"mean_abs_nm", js.mean_abs_nm},
                               {"peak_abs_nm", js.peak_abs_nm},
                               {"saturated_fraction", js.saturated_fraction},
                               {"saturated_time_s", js.saturated_fraction * config.gait.period_s},
                               {"max_tracking_error_rad", js.max_tracking_error_rad}};
    }
    j["joints"] = joints;
    j["time_s"] = {{"shape", r.time_shape_s}, {"fea", r.time_fea_s}, {"sim", r.time_sim_s},
                   {"environment", s.time_env_s}, {"robot", s.time_robot_s}};
    if (opt.lanes > 1) {  // the stride fields above (steps, saturation, peak force) are the first lane's
      nlohmann::json offsets = nlohmann::json::array();
      for (int k = 0; k < opt.lanes; ++k) offsets.push_back(1e3 * lane_offset_m(k, opt.lanes));
      j["lanes_mm"] = offsets;
      j["fitness_per_lane"] = ev.lane_fitness;
      j["torque_mean_nm_per_lane"] = ev.lane_torque_mean_nm;
      if (r.ok()) j["fitness_sd"] = analysis::mean_se(ev.lane_fitness).sd;
    }
    print(j.dump(2) + "\n");
    return;
  }
  std::ostringstream o;
  o << (from_genome ? "genome        " : opt.mesh.empty() ? "voxels        " : "mesh          ") << leg_name << "\n";
  o << "environment   " << opt.env << (opt.soil.empty() ? "" : " (" + opt.soil + ")") << "\n";
  if (!r.ok()) o << "status        rejected: " << r.reject_kind << " — " << r.reject_reason << "\n";
  if (!r.ok() && !opt.mesh.empty() && opt.voxels.empty() &&
      (r.reject_kind == "empty" || r.reject_kind == "disconnected"))
    o << "hint          the mesh was voxelised at the voxel centres, which a thin leg's smoothed surface can "
         "miss; with its voxels (--voxels, from `tarsus export --voxels` or `tarsus shape --voxels`) it is "
         "evaluated as it was simulated\n";
  char line[256];
  std::snprintf(line, sizeof line, "fitness       %.6g\n", r.fitness);
  o << line;
  if (opt.lanes > 1) {
    o << "lanes         " << opt.lanes << " (";
    for (std::size_t k = 0; k < ev.lane_fitness.size(); ++k) {
      std::snprintf(line, sizeof line, "%s%+.1f mm: %.4g", k ? ", " : "",
                    1e3 * lane_offset_m(int(k), opt.lanes), ev.lane_fitness[k]);
      o << line;
    }
    o << ")";
    if (r.ok()) {
      std::snprintf(line, sizeof line, ", SD of one lane %.3g", analysis::mean_se(ev.lane_fitness).sd);
      o << line;
    }
    o << "\n";
  }
  std::snprintf(line, sizeof line, "torque mean   %.6g N·m  (environment alone %.6g N·m)\n",
                r.torque_mean_nm, r.env_torque_mean_nm);
  o << line;
  std::snprintf(line, sizeof line, "occupancy     %.3f %% (%d voxels), tibia %.1f g\n",
                r.occupancy_percent, r.voxel_count, 1e3 * ev.tibia.mass_kg);
  o << line;
  // With lanes this line is the first lane's stride (the joint table below holds the lane
  // means of the saturation and the largest tracking error of all lanes).
  std::snprintf(line, sizeof line, "saturated     %.3f s of %.3f s; max tracking error %.3g mrad%s\n",
                s.saturated_fraction * config.gait.period_s, config.gait.period_s,
                1e3 * s.max_tracking_error_rad, opt.lanes > 1 ? " (first lane)" : "");
  o << line;
  o << "joint   mean |τ| N·m   peak |τ| N·m   saturated s   max error mrad"
    << (opt.lanes > 1 ? "   (lane means; peak and error: the largest)" : "") << "\n";
  for (int k = 0; k < kLegJoints; ++k) {
    const JointTorqueStats& js = r.joints[static_cast<std::size_t>(k)];
    std::snprintf(line, sizeof line, "%-6s  %13.4f  %13.4f  %12.3f  %14.3f\n", joint_name(k),
                  js.mean_abs_nm, js.peak_abs_nm, js.saturated_fraction * config.gait.period_s,
                  1e3 * js.max_tracking_error_rad);
    o << line;
  }
  std::snprintf(line, sizeof line, "time          shape %.3f s, fea %.3f s, stride %.3f s%s (environment %.3f s%s)\n",
                r.time_shape_s, r.time_fea_s, r.time_sim_s, opt.lanes > 1 ? " (all lanes)" : "",
                s.time_env_s, opt.lanes > 1 ? " in the first lane" : "");
  o << line;
  print(o.str());
}

void setup_evaluate(CLI::App& app) {
  auto opt = std::make_shared<EvaluateOptions>();
  CLI::App* sub = app.add_subcommand("evaluate", "Evaluate one genome: shape, FEA screen, one stride");
  sub->add_option("genome", opt->genome, "Genome JSON file ('-' reads standard input)")
      ->type_name("GENOME.json");
  sub->add_option("--mesh", opt->mesh,
                  "Evaluate a leg mesh (STL binary/ASCII or OBJ) in the grid frame of `tarsus shape`: "
                  "mounting face on y = 0, leg along +y, inside 80×160×80 mm")
      ->type_name("LEG.stl|LEG.obj");
  sub->add_option("--unit", opt->unit, "Unit of the --mesh file: mm or m")->capture_default_str();
  sub->add_flag("--align", opt->align,
                "Translate the --mesh (no rotation) so its lowest y is 0 and its x/z centre is the grid's");
  sub->add_flag("--allow-self-intersection", opt->allow_self_intersection,
                "Evaluate a self-intersecting --mesh with a warning instead of refusing it");
  sub->add_option("--voxels", opt->voxels,
                  "Voxels of the leg (`tarsus shape --voxels` JSON): with --mesh, used for δ and the FEA screen "
                  "instead of voxelising the mesh; alone, the leg is these voxels")
      ->type_name("V.json");
  sub->add_option("--env", opt->env, "Environment (soil, gravel, fluid as built)")->capture_default_str();
  sub->add_option("--soil", opt->soil, "Soil preset name or preset TOML file (default: the model's)")
      ->type_name("PRESET");
  sub->add_option("--robot", opt->robot, "Robot leg TOML (default: configs/robot/flexipod.toml values)")
      ->type_name("F.toml");
  sub->add_option("--gait", opt->gait, "Gait TOML (default: configs/gait/study.toml values)")
      ->type_name("F.toml");
  sub->add_option("--trace", opt->trace, "Write one CSV row per step")->type_name("F.csv");
  sub->add_option("--frames", opt->frames, "Write VTK PolyData frames (leg; terrain or particles) into DIR")
      ->type_name("DIR");
  sub->add_option("--frame-every", opt->frame_every, "Steps between frames (1 to 100000)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  sub->add_option("--lanes", opt->lanes,
                  "Gravel: strides in this many lanes 3 mm apart; fitness and torques are their means (1 to 15)")
      ->capture_default_str();
  sub->add_flag("--no-fea", opt->no_fea, "Skip the FEA screen (default: the environment's stored loads)");
  sub->add_flag("--json", opt->json, "Print a JSON object");
  sub->callback([opt] { run_evaluate(*opt); });
}

}  // namespace

TARSUS_COMMAND(30, setup_evaluate);

}  // namespace tarsus::cli
