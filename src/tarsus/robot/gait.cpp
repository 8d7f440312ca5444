#include "tarsus/robot/gait.hpp"

#include <cmath>
#include <numbers>

namespace tarsus {

JointCommand gait_command(const Gait& gait, double t_s) {
  const double w = std::numbers::pi / gait.period_s;  // d(πs)/dt
  const double phase = w * t_s;
  const double c = std::cos(phase);
  const double s = std::sin(phase);
  JointCommand cmd;
  cmd.q_rad[0] = gait.coxa_amplitude_rad * c;
  cmd.qd_radps[0] = -gait.coxa_amplitude_rad * w * s;
  cmd.qdd_radps2[0] = -gait.coxa_amplitude_rad * w * w * c;
  cmd.q_rad[1] = gait.femur_amplitude_rad * (1.0 - s);
  cmd.qd_radps[1] = -gait.femur_amplitude_rad * w * c;
  cmd.qdd_radps2[1] = gait.femur_amplitude_rad * w * w * s;
  cmd.q_rad[2] = gait.tibia_ratio * cmd.q_rad[1];
  cmd.qd_radps[2] = gait.tibia_ratio * cmd.qd_radps[1];
  cmd.qdd_radps2[2] = gait.tibia_ratio * cmd.qdd_radps2[1];
  return cmd;
}

}  // namespace tarsus
