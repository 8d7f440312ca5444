#pragma once
// Forward kinematics of the leg and the joint torques of an external wrench (Jᵀ·W).
//
// World frame (env/environment.hpp): z up, material surface z = 0. The leg is a right
// front-to-back sweeping leg that reaches along world −y at coxa = 0 (docs/robot.md):
//   coxa frame  C = Rz(q0),               origin p0 = coxa axis point (x, y, mount height)
//   femur frame F = C · Rx(−q1),          origin p1 = p0 + C·(0, −L_c, 0)
//   tibia frame T = F · Rx(−q2),          origin p2 = p1 + F·(0, −L_f, 0)
// so the coxa turns about +z (positive = foot forward, +x), and femur and tibia turn about
// their frames' −x axis (positive = distal end up / outward; femur > 0 is elevation).
// The tibia mesh (grid frame) maps into the tibia frame by
//   p_T = R_grid · (p_grid − attach),  R_grid = [x_T ← x_g, y_T ← z_g, z_T ← −y_g],
// i.e. the grid's +y (down the leg) is the tibia frame's −z and hangs straight down at
// the neutral pose, the grid's +x is world +x (the sweep direction) at coxa = 0.
#include <array>

#include "tarsus/core/vec.hpp"
#include "tarsus/robot/leg_model.hpp"
#include "tarsus/shape/mesh.hpp"

namespace tarsus {

struct LegKinematics {
  std::array<Mat3, kLegJoints> rotation;          // link frame → world
  std::array<Vec3, kLegJoints> joint_position_m;  // joint axis points, world
  std::array<Vec3, kLegJoints> axis;              // unit joint axes, world
  Eigen::Isometry3d tibia_pose = Eigen::Isometry3d::Identity();  // tibia frame → world
};

// Grid frame → tibia frame rotation (constant, see above).
Mat3 grid_to_tibia_rotation();

// The tibia mesh re-expressed in the tibia frame (origin on the tibia joint axis).
TriangleMesh tibia_mesh_in_tibia_frame(const TriangleMesh& grid_mesh, const LegModel& model);
// A grid-frame point in the tibia frame.
Vec3 grid_point_in_tibia_frame(const Vec3& p_grid, const LegModel& model);

// coxa_origin_m: world position of the coxa axis point (its z is the mount height).
LegKinematics forward_kinematics(const LegModel& model, const Vec3& coxa_origin_m,
                                 const JointVector& q_rad);

// Twist of the tibia frame: linear velocity of its origin and angular velocity (world).
void tibia_velocity(const LegKinematics& k, const JointVector& qd_radps, Vec3& linear_mps,
                    Vec3& angular_radps);

// Generalised joint forces of a wrench on the tibia: force_n (world) and torque_nm about
// the tibia-frame origin p2 (world): τ_j = a_j · (T + (p2 − p_j) × F)  (= Jᵀ·W).
JointVector wrench_joint_torques(const LegKinematics& k, const Vec3& force_n,
                                 const Vec3& torque_about_tibia_origin_nm);

}  // namespace tarsus
