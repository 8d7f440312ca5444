#pragma once
// One stride of the leg through an environment (DESIGN §1): the gait commands the three
// servos, the joint dynamics are integrated forward under the servo torques, link
// dynamics and the environment's load, and the servo torques are recorded.
//
// Per environment step n (t_n = n·dt), a recipe:
//   1. kinematics   pose and twist of the tibia from the actual (q, q̇)
//   2. environment  env.step(pose, dt) → wrench W_n on the tibia; τ_env = Jᵀ·W_n
//   3. servo        for each of `substeps` sub-steps h = dt/substeps:
//                     τ_cmd = τ_ff + Kp·(q_cmd − q) + Kd·(q̇_cmd − q̇),
//                     τ_ff  = M(q)·q̈_cmd + h(q, q̇) − τ_env   (feedforward, optional)
//                     τ     = clamp(τ_cmd, ±τ_max)           (saturation → the leg lags)
//                     (M + armature)·q̈ = τ + τ_env − h(q, q̇) (Newton–Euler)
//                     semi-implicit Euler; speed and range limits clamp q̇ and q
//   4. record       τ_n = mean servo torque over the sub-steps, τ_env, angles, W_n
// τ̄ = Σ_n Σ_j |τ_n,j| / n_steps; env_torque_mean = Σ_n Σ_j |τ_env,n,j| / n_steps.
// The load is held over the environment step (zero-order hold). Nothing is allocated in
// the loop: the trace is sized before it starts.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "tarsus/env/environment.hpp"
#include "tarsus/robot/dynamics.hpp"
#include "tarsus/robot/gait.hpp"
#include "tarsus/robot/kinematics.hpp"
#include "tarsus/robot/leg_model.hpp"
#include "tarsus/shape/mesh.hpp"
#include "tarsus/sim/evaluation_record.hpp"

namespace tarsus {

// One row of the torque trace (state at the start of the step, torque over the step).
struct StrideSample {
  double t_s = 0.0;
  std::array<double, kLegJoints> q_cmd_rad{};
  std::array<double, kLegJoints> q_rad{};
  std::array<double, kLegJoints> torque_nm{};      // servo torque (mean over sub-steps)
  std::array<double, kLegJoints> env_torque_nm{};  // Jᵀ·W part
  std::array<bool, kLegJoints> saturated{};        // at the limit in some sub-step
  Vec3 force_n = Vec3::Zero();                     // environment force on the tibia
};

struct StrideResult {
  bool ok = true;
  std::string reject_kind;    // "unstable" when !ok
  std::string reject_reason;
  int steps_completed = 0;
  std::vector<StrideSample> trace;  // (steps) or fewer when the stride stopped early

  double torque_mean_nm = 0.0;      // τ̄
  double env_torque_mean_nm = 0.0;  // the environment's part alone
  std::array<JointTorqueStats, kLegJoints> joints{};
  double saturated_fraction = 0.0;  // share of steps with some joint at its limit
  double max_tracking_error_rad = 0.0;
  double peak_force_n = 0.0;
  double mount_height_m = 0.0;      // z of the coxa/femur/tibia axes at neutral

  double time_env_s = 0.0;    // inside Environment::step
  double time_robot_s = 0.0;  // kinematics, servo and joint dynamics
};

// Called every `frame_every` steps (and at the last step) with the step index and the
// kinematics of the actual pose; used for VTK frames. Not for the hot path.
using FrameCallback = std::function<void(int step, double t_s, const LegKinematics& k)>;

struct StrideOptions {
  bool keep_trace = true;
  int frame_every = 0;  // 0: no frames
  FrameCallback on_frame;
};

// The leg's lowest point below the tibia axis at the neutral pose (m): max grid y of the
// mesh minus the attach point's y.
double leg_drop_below_tibia_axis_m(const TriangleMesh& grid_mesh, const LegModel& model);

// World position of the coxa axis point for this leg: (coxa_x, coxa_y, mount height) with
// the mount height putting the lowest point gait.foot_depth_m below z = 0 at neutral.
Vec3 coxa_origin(const TriangleMesh& grid_mesh, const LegModel& model, const Gait& gait);

// leg_mesh: the tibia in the grid frame (metres), as shape/ produces it. tibia: its mass
// properties in the tibia frame (see tibia_link_inertia). The environment is given the
// mesh in the tibia frame and reset before the stride.
StrideResult evaluate_stride(const TriangleMesh& leg_mesh, const LinkInertia& tibia,
                             const LegModel& model, const Gait& gait, Environment& env,
                             const StrideOptions& options = {});

}  // namespace tarsus
