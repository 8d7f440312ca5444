#pragma once
// What one evaluation of one leg produces (DESIGN §1): the record the GA ranks and the
// experiment store keeps. Defined in sim/ (which computes it); run/ and evo/ consume it.
#include <array>
#include <limits>
#include <string>

namespace tarsus {

enum class EvalStatus { kOk, kRejected };

struct JointTorqueStats {
  double mean_abs_nm = 0.0;       // Σ_t |τ_j| / n_steps
  double peak_abs_nm = 0.0;       // max_t |τ_j|
  double saturated_fraction = 0.0;  // share of steps at the torque limit
  double max_tracking_error_rad = 0.0;
};

struct EvaluationRecord {
  EvalStatus status = EvalStatus::kOk;
  // When rejected: a short machine-readable kind ("disconnected", "structure"
  // (the FEA screen), "unstable", "empty", ...) and a human reason.
  std::string reject_kind;
  std::string reject_reason;

  // Minimised; +inf for a rejected leg so it ranks below every valid leg.
  double fitness = std::numeric_limits<double>::infinity();
  double torque_mean_nm = 0.0;      // τ̄ = Σ_t Σ_j |τ_j| / n_steps
  double env_torque_mean_nm = 0.0;  // the same with link dynamics left out
  double occupancy_percent = 0.0;   // δ, 0–100
  int voxel_count = 0;
  std::array<JointTorqueStats, 3> joints{};  // coxa, femur, tibia

  double time_shape_s = 0.0;
  double time_fea_s = 0.0;
  double time_sim_s = 0.0;
  // Processor time of the thread that ran the whole evaluation (run::Evaluator::evaluate_one;
  // 0 elsewhere): unlike the wall times above it does not grow when other work takes the
  // machine, so `tarsus status` estimates from it.
  double time_cpu_s = 0.0;

  bool ok() const { return status == EvalStatus::kOk; }
};

// DESIGN §2: f = τ̄ + τ̄·δ/5.
inline double study_fitness(double torque_mean_nm, double occupancy_percent) {
  return torque_mean_nm + torque_mean_nm * occupancy_percent / 5.0;
}

}  // namespace tarsus
