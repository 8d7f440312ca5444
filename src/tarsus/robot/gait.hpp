#pragma once
// The study's stride (DESIGN §3): s = t/T,
//   coxa(s)  = A_c·cos(πs)          (yaw, +A_c forward → −A_c)
//   femur(s) = A_f·(1 − sin(πs))    (elevation A_f → 0 → A_f)
//   tibia(s) = r·femur(s), r = −1   (keeps the tibia vertical)
// sampled at n_steps steps of dt = T / n_steps. At the neutral pose the foot tip sits
// foot_depth_m below the material surface.
#include "tarsus/robot/leg_model.hpp"

namespace tarsus {

struct Gait {
  double period_s = 3.0;
  int steps = 3000;
  double coxa_amplitude_rad = 0.5235987755982988;   // 30°
  double femur_amplitude_rad = 0.5235987755982988;  // 30°
  double tibia_ratio = -1.0;
  double foot_depth_m = 0.030;

  double dt_s() const { return period_s / steps; }
};

struct JointCommand {
  JointVector q_rad = JointVector::Zero();
  JointVector qd_radps = JointVector::Zero();
  JointVector qdd_radps2 = JointVector::Zero();
};

// Commanded angles, velocities and accelerations at time t (analytic derivatives).
JointCommand gait_command(const Gait& gait, double t_s);

}  // namespace tarsus
