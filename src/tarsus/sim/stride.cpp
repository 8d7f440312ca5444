#include "tarsus/sim/stride.hpp"

#include <algorithm>
#include <Eigen/Cholesky>
#include <chrono>
#include <cmath>

#include "tarsus/core/error.hpp"

namespace tarsus {

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

void reject(StrideResult& r, int step, double t_s, const std::string& why) {
  r.ok = false;
  r.reject_kind = "unstable";
  r.reject_reason = "step " + std::to_string(step) + " (t = " + format_number(t_s) + " s): " + why;
}

}  // namespace

double leg_drop_below_tibia_axis_m(const TriangleMesh& grid_mesh, const LegModel& model) {
  double max_y = model.tibia_attach_grid_m.y();
  for (const Vec3& v : grid_mesh.vertices) max_y = std::max(max_y, v.y());
  return max_y - model.tibia_attach_grid_m.y();
}

Vec3 coxa_origin(const TriangleMesh& grid_mesh, const LegModel& model, const Gait& gait) {
  return Vec3(model.coxa_x_m, model.coxa_y_m,
              leg_drop_below_tibia_axis_m(grid_mesh, model) - gait.foot_depth_m);
}

StrideResult evaluate_stride(const TriangleMesh& leg_mesh, const LinkInertia& tibia,
                             const LegModel& model, const Gait& gait, Environment& env,
                             const StrideOptions& options) {
  StrideResult r;
  const Vec3 origin = coxa_origin(leg_mesh, model, gait);
  r.mount_height_m = origin.z();
  env.set_body(tibia_mesh_in_tibia_frame(leg_mesh, model));
  env.reset();

  const LegInertias inertia = leg_inertias(model, tibia);
  const int n_steps = gait.steps;
  const double dt = gait.dt_s();
  const int n_sub = std::max(1, model.substeps);
  const double h = dt / n_sub;
  if (options.keep_trace) r.trace.resize(static_cast<std::size_t>(n_steps));

  JointVector armature, kp, kd, tau_max, speed_max, q_min, q_max;
  for (int j = 0; j < kLegJoints; ++j) {
    const JointParams& p = model.joints[static_cast<std::size_t>(j)];
    armature[j] = p.armature_kgm2;
    kp[j] = p.kp_nm_per_rad;
    kd[j] = p.kd_nms_per_rad;
    tau_max[j] = p.torque_limit_nm;
    speed_max[j] = p.speed_limit_radps;
    q_min[j] = p.min_rad;
    q_max[j] = p.max_rad;
  }

  // The leg starts on its commanded trajectory.
  const JointCommand start = gait_command(gait, 0.0);
  JointVector q = start.q_rad;
  JointVector qd = start.qd_radps;

  JointVector abs_sum = JointVector::Zero(), env_abs_sum = JointVector::Zero();
  JointVector peak = JointVector::Zero(), max_err = JointVector::Zero();
  Eigen::Vector3i sat_steps = Eigen::Vector3i::Zero();
  int any_sat_steps = 0;
  Clock::duration t_env{}, t_robot{};

  int step = 0;
  for (; step < n_steps; ++step) {
    const double t = step * dt;
    const JointVector q_start = q;
    const auto c0 = Clock::now();
    // 1. kinematics
    LegKinematics k = forward_kinematics(model, origin, q);
    BodyState body;
    body.pose = k.tibia_pose;
    tibia_velocity(k, qd, body.linear_velocity_mps, body.angular_velocity_radps);
    const JointCommand cmd_n = gait_command(gait, t);
    if (options.on_frame && options.frame_every > 0 && step % options.frame_every == 0) {
      options.on_frame(step, t, k);
    }
    // 2. environment
    const auto c1 = Clock::now();
    Wrench w;
    const StepStatus status = env.step(body, dt, w);
    const auto c2 = Clock::now();
    t_robot += c1 - c0;
    t_env += c2 - c1;
    if (!status.ok) {
      reject(r, step, t, "environment " + env.name() + ": " + status.reason);
      break;
    }
    if (!w.force_n.allFinite() || !w.torque_nm.allFinite()) {
      reject(r, step, t, "environment " + env.name() + " returned a non-finite wrench");
      break;
    }
    const JointVector tau_env = wrench_joint_torques(k, w.force_n, w.torque_nm);

    // 3. servo and joint dynamics, sub-stepped with the load held
    JointVector tau_sum = JointVector::Zero();
    std::array<bool, kLegJoints> sat{};
    for (int sub = 0; sub < n_sub; ++sub) {
      if (sub > 0) k = forward_kinematics(model, origin, q);
      const JointCommand cmd = sub == 0 ? cmd_n : gait_command(gait, t + sub * h);
      Mat3 m = mass_matrix(k, inertia);
      m.diagonal() += armature;
      const JointVector bias = inverse_dynamics(k, inertia, qd, JointVector::Zero(), model.gravity_mps2);
      JointVector tau_cmd = kp.cwiseProduct(cmd.q_rad - q) + kd.cwiseProduct(cmd.qd_radps - qd);
      if (model.feedforward) tau_cmd += m * cmd.qdd_radps2 + bias - tau_env;
      JointVector tau;
      for (int j = 0; j < kLegJoints; ++j) {
        tau[j] = std::clamp(tau_cmd[j], -tau_max[j], tau_max[j]);
        if (tau_cmd[j] != tau[j]) sat[static_cast<std::size_t>(j)] = true;
      }
      const JointVector qdd = m.llt().solve(tau + tau_env - bias);
      qd += h * qdd;
      for (int j = 0; j < kLegJoints; ++j) qd[j] = std::clamp(qd[j], -speed_max[j], speed_max[j]);
      q += h * qd;
      for (int j = 0; j < kLegJoints; ++j) {
        if (q[j] < q_min[j] || q[j] > q_max[j]) {  // hard stop
          q[j] = std::clamp(q[j], q_min[j], q_max[j]);
          qd[j] = 0.0;
        }
      }
      tau_sum += tau;
    }
    const JointVector tau_step = tau_sum / n_sub;
    if (!q.allFinite() || !qd.allFinite() || !tau_step.allFinite()) {
      reject(r, step, t, "joint state became non-finite");
      break;
    }
    t_robot += Clock::now() - c2;

    // 4. record
    const JointVector err = (cmd_n.q_rad - q_start).cwiseAbs();
    bool any = false;
    for (int j = 0; j < kLegJoints; ++j) {
      abs_sum[j] += std::abs(tau_step[j]);
      env_abs_sum[j] += std::abs(tau_env[j]);
      peak[j] = std::max(peak[j], std::abs(tau_step[j]));
      max_err[j] = std::max(max_err[j], err[j]);
      if (sat[static_cast<std::size_t>(j)]) {
        ++sat_steps[j];
        any = true;
      }
    }
    any_sat_steps += any ? 1 : 0;
    r.peak_force_n = std::max(r.peak_force_n, w.force_n.norm());
    if (options.keep_trace) {
      StrideSample& s = r.trace[static_cast<std::size_t>(step)];
      s.t_s = t;
      for (int j = 0; j < kLegJoints; ++j) {
        s.q_cmd_rad[static_cast<std::size_t>(j)] = cmd_n.q_rad[j];
        s.q_rad[static_cast<std::size_t>(j)] = q_start[j];
        s.torque_nm[static_cast<std::size_t>(j)] = tau_step[j];
        s.env_torque_nm[static_cast<std::size_t>(j)] = tau_env[j];
      }
      s.saturated = sat;
      s.force_n = w.force_n;
    }
  }
  r.steps_completed = step;
  if (options.keep_trace) r.trace.resize(static_cast<std::size_t>(step));
  if (options.on_frame && options.frame_every > 0 && r.ok) {
    options.on_frame(n_steps, n_steps * dt, forward_kinematics(model, origin, q));
  }

  // Means over the stride's n_steps (a rejected stride keeps its partial numbers).
  const double inv_n = 1.0 / n_steps;
  for (int j = 0; j < kLegJoints; ++j) {
    JointTorqueStats& js = r.joints[static_cast<std::size_t>(j)];
    js.mean_abs_nm = abs_sum[j] * inv_n;
    js.peak_abs_nm = peak[j];
    js.saturated_fraction = sat_steps[j] * inv_n;
    js.max_tracking_error_rad = max_err[j];
  }
  r.torque_mean_nm = abs_sum.sum() * inv_n;
  r.env_torque_mean_nm = env_abs_sum.sum() * inv_n;
  r.saturated_fraction = any_sat_steps * inv_n;
  r.max_tracking_error_rad = max_err.maxCoeff();
  r.time_env_s = seconds(t_env);
  r.time_robot_s = seconds(t_robot);
  return r;
}

}  // namespace tarsus
