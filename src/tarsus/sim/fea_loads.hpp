#pragma once
// The FEA loads of an environment, measured by the environment model itself (docs/fea.md,
// "Loads per environment"): strides of N random legs (genomes Rng(seed, kFeaLoadsStream, i))
// through the environment; per stride the peak contact pressure, the peak total force on
// the leg (|F| and its direction in the leg's grid frame) and how deep the leg went below
// the material surface; the loads are the chosen percentile of those per-stride peaks
// times a safety factor.
//
// Contact pressure: the environment's own Environment::max_contact_pressure_pa() (soil:
// the largest SCM node pressure) when it reports one; otherwise the mean pressure at the
// peak-force step, |F| / A, with A the area of the immersed surface (z < 0) projected
// normal to F on the faces F pushes on (contact_pressure_from_force).
//
// Where the loads live: configs/<env>/<preset>.fea-loads.toml for a named preset (the
// configs folder: $TARSUS_CONFIG_DIR, else the source tree's configs/), or
// <preset file without .toml>.fea-loads.toml beside a user preset file.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tarsus/env/environment.hpp"
#include "tarsus/fea/loads_file.hpp"
#include "tarsus/shape/voxel_grid.hpp"
#include "tarsus/sim/evaluate.hpp"

namespace tarsus {

inline constexpr std::uint64_t kFeaLoadsStream = 0xFEA10AD5;

struct FeaLoadsOptions {
  int legs = 20;              // random legs that reach the bottom layer (and get a stride)
  std::uint64_t seed = 1;
  double percentile = 95.0;   // of the per-stride peaks, linear interpolation (0–100)
  // EN 1990's partial factor for variable actions (γ_Q = 1.5): the loads a structure is
  // designed for are 1.5× the characteristic (here 95th-percentile) ones.
  double safety_factor = 1.5;
  bool screen_legs = true;    // screen the sampled legs with the result (rejected share)
};

// One random leg's stride.
struct StrideLoadSample {
  int leg = 0;                       // draw index i of Rng(seed, kFeaLoadsStream, i)
  bool ok = false;                   // stride completed (else the reason)
  std::string reject_reason;
  int voxels = 0;
  double peak_contact_pressure_pa = 0.0;
  bool pressure_from_model = false;  // else from force / projected immersed area
  double peak_force_n = 0.0;         // max over steps of |F|
  Vec3 peak_force_grid_n = Vec3::Zero();  // F at that step, leg grid frame
  double immersion_depth_m = 0.0;    // max over steps of the lowest point below z = 0
  double time_s = 0.0;               // wall time of the evaluation
  bool screen_survives = true;       // with the measured loads (when screened)
  std::string screen_reason;
};

struct FeaLoadsMeasurement {
  std::vector<StrideLoadSample> samples;  // the legs that reached a stride, in draw order
  int drawn = 0;                          // genomes drawn (some do not reach the bottom)
  fea::StoredLoads stored;
};

// The percentile q (0–100) of values by linear interpolation between closest ranks
// (Hyndman & Fan 1996, definition 7; numpy's default). values must not be empty.
double percentile_linear(std::vector<double> values, double q);

// Mean contact pressure |F| / A_proj: A_proj = Σ over triangles below z = surface_z of
// area·max(0, −n̂·F̂) (world frame; a triangle counts by its centroid). 0 if A_proj = 0.
double contact_pressure_from_force(const TriangleMesh& body_mesh, const Eigen::Isometry3d& pose,
                                   const Vec3& force_n, double surface_z_m = 0.0);

using FeaLoadsProgress = std::function<void(const StrideLoadSample&, int done, int total)>;

// Runs the strides and derives the loads. environment/preset name the result; config is
// the robot, gait and material used (config.fea_loads is ignored: no screen before the
// strides). Throws InputError for bad options.
FeaLoadsMeasurement measure_fea_loads(const std::string& environment, const std::string& preset,
                                      const EvaluationConfig& config, Environment& env,
                                      const FeaLoadsOptions& options,
                                      const FeaLoadsProgress& progress = {});

// The model's default preset when `material` is empty ("dry-sand", "gravel-8mm", "water").
std::string default_preset_name(const std::string& environment);

// The configs folder: $TARSUS_CONFIG_DIR if set, else the source tree's configs/.
std::string config_dir();

// Where the loads of (environment, material) live (see the top of this file).
std::string fea_loads_path(const std::string& environment, const std::string& material);

// Reads the stored loads of (environment, material); a missing file is an InputError
// naming the file and the `tarsus fea-loads` command that makes it. The file's
// environment must match.
fea::StoredLoads load_stored_fea_loads(const std::string& environment, const std::string& material);

// Reads a loads file given explicitly, checking its environment.
fea::StoredLoads load_fea_loads_file(const std::string& path, const std::string& environment);

}  // namespace tarsus
