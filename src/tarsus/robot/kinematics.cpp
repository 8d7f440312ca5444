#include "tarsus/robot/kinematics.hpp"

namespace tarsus {

namespace {
Mat3 rot_z(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }
Mat3 rot_x(double a) { return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix(); }
}  // namespace

Mat3 grid_to_tibia_rotation() {
  Mat3 r;
  // columns: images of grid x, y, z
  r.col(0) = Vec3::UnitX();
  r.col(1) = -Vec3::UnitZ();
  r.col(2) = Vec3::UnitY();
  return r;
}

Vec3 grid_point_in_tibia_frame(const Vec3& p_grid, const LegModel& model) {
  return grid_to_tibia_rotation() * (p_grid - model.tibia_attach_grid_m);
}

TriangleMesh tibia_mesh_in_tibia_frame(const TriangleMesh& grid_mesh, const LegModel& model) {
  TriangleMesh out = grid_mesh;
  for (Vec3& v : out.vertices) v = grid_point_in_tibia_frame(v, model);
  return out;
}

LegKinematics forward_kinematics(const LegModel& model, const Vec3& coxa_origin_m,
                                 const JointVector& q) {
  LegKinematics k;
  k.rotation[0] = rot_z(q[0]);
  k.rotation[1] = k.rotation[0] * rot_x(-q[1]);
  k.rotation[2] = k.rotation[1] * rot_x(-q[2]);
  k.joint_position_m[0] = coxa_origin_m;
  k.joint_position_m[1] = coxa_origin_m + k.rotation[0] * Vec3(0.0, -model.coxa_length_m, 0.0);
  k.joint_position_m[2] =
      k.joint_position_m[1] + k.rotation[1] * Vec3(0.0, -model.femur_length_m, 0.0);
  k.axis[0] = Vec3::UnitZ();
  k.axis[1] = -k.rotation[1].col(0);
  k.axis[2] = -k.rotation[2].col(0);
  k.tibia_pose.linear() = k.rotation[2];
  k.tibia_pose.translation() = k.joint_position_m[2];
  return k;
}

void tibia_velocity(const LegKinematics& k, const JointVector& qd, Vec3& linear_mps,
                    Vec3& angular_radps) {
  angular_radps = Vec3::Zero();
  linear_mps = Vec3::Zero();
  for (int j = 0; j < kLegJoints; ++j) {
    const Vec3 w = k.axis[j] * qd[j];
    angular_radps += w;
    linear_mps += w.cross(k.joint_position_m[2] - k.joint_position_m[j]);
  }
}

JointVector wrench_joint_torques(const LegKinematics& k, const Vec3& force_n,
                                 const Vec3& torque_about_tibia_origin_nm) {
  JointVector tau;
  for (int j = 0; j < kLegJoints; ++j) {
    const Vec3 moment =
        torque_about_tibia_origin_nm + (k.joint_position_m[2] - k.joint_position_m[j]).cross(force_n);
    tau[j] = k.axis[j].dot(moment);
  }
  return tau;
}

}  // namespace tarsus
