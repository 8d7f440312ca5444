#pragma once
// The hexapod leg that carries the evolved tibia (DESIGN §3): coxa (yaw), femur (pitch),
// tibia (pitch), each driven by a position-controlled servo with range, torque and speed
// limits. An immutable model: the per-stride state lives in sim/ (see docs/robot.md for
// the frames, axes and sign conventions).
#include <array>
#include <string>

#include "tarsus/core/vec.hpp"

namespace tarsus {

inline constexpr int kLegJoints = 3;  // coxa, femur, tibia
using JointVector = Eigen::Vector3d;  // (coxa, femur, tibia), rad / rad/s / N·m

const char* joint_name(int j);  // "coxa", "femur", "tibia"

// Rigid-body inertia of one link, in that link's frame.
struct LinkInertia {
  double mass_kg = 0.0;
  Vec3 com_m = Vec3::Zero();         // centre of mass, link frame
  Mat3 inertia_kgm2 = Mat3::Zero();  // about the centre of mass, link-frame axes
};

// One joint and its servo.
struct JointParams {
  double min_rad = -1.5;
  double max_rad = 1.5;
  double torque_limit_nm = 6.0;    // Dynamixel MX-64 class stall torque
  double speed_limit_radps = 6.6;  // MX-64 no-load speed (63 rpm)
  double kp_nm_per_rad = 600.0;    // servo stiffness
  double kd_nms_per_rad = 5.0;     // servo damping
  double armature_kgm2 = 0.004;    // reflected rotor inertia (gear ratio² · rotor inertia)
};

struct LegModel {
  double coxa_length_m = 0.066;
  double femur_length_m = 0.110;
  // World x, y of the coxa (yaw) axis. Its height follows from the gait's foot depth and
  // the leg's length (see mount_height in sim/).
  double coxa_x_m = 0.0;
  double coxa_y_m = 0.158;
  // Grid-frame point of the voxel grid that sits on the tibia joint axis: the top-face
  // centre (x = z = 40 mm, y = 0).
  Vec3 tibia_attach_grid_m = Vec3(0.040, 0.0, 0.040);
  double tibia_density_kg_m3 = 1240.0;  // PLA
  bool tibia_mass_from_mesh = false;    // false: from the voxels; true: from the mesh

  LinkInertia coxa_link;   // coxa frame (origin on the coxa axis)
  LinkInertia femur_link;  // femur frame (origin on the femur axis)
  std::array<JointParams, kLegJoints> joints{};

  double gravity_mps2 = 9.81;
  // Servo model: τ = clamp(τ_ff + Kp·e + Kd·ė, ±τ_max); τ_ff = model-based feedforward
  // (link dynamics of the commanded acceleration and the last measured load) when on.
  bool feedforward = true;
  int substeps = 5;  // joint-dynamics sub-steps per environment step
};

// The study's Flexipod-like defaults (configs/robot/flexipod.toml holds the same values).
LegModel default_leg_model();

}  // namespace tarsus
