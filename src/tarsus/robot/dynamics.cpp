#include "tarsus/robot/dynamics.hpp"

namespace tarsus {

LinkInertia tibia_link_inertia(double mass_kg, const Vec3& com_grid_m,
                               const Mat3& inertia_grid_kgm2, const LegModel& model) {
  const Mat3 r = grid_to_tibia_rotation();
  LinkInertia li;
  li.mass_kg = mass_kg;
  li.com_m = grid_point_in_tibia_frame(com_grid_m, model);
  li.inertia_kgm2 = r * inertia_grid_kgm2 * r.transpose();
  return li;
}

LegInertias leg_inertias(const LegModel& model, const LinkInertia& tibia) {
  LegInertias li;
  li.link[0] = model.coxa_link;
  li.link[1] = model.femur_link;
  li.link[2] = tibia;
  return li;
}

JointVector inverse_dynamics(const LegKinematics& k, const LegInertias& inertia,
                             const JointVector& qd, const JointVector& qdd, double gravity_mps2) {
  // Forward pass: angular velocity/acceleration of each link and linear acceleration of
  // its joint point; gravity enters as an upward acceleration of the base.
  std::array<Vec3, kLegJoints> w, dw, f, n, c;
  Vec3 w_prev = Vec3::Zero(), dw_prev = Vec3::Zero();
  Vec3 a_prev = Vec3(0.0, 0.0, gravity_mps2);  // acceleration of the previous joint point
  Vec3 p_prev = k.joint_position_m[0];
  for (int i = 0; i < kLegJoints; ++i) {
    const Vec3& p = k.joint_position_m[i];
    const Vec3 r = p - p_prev;
    const Vec3 a_p = a_prev + dw_prev.cross(r) + w_prev.cross(w_prev.cross(r));
    w[i] = w_prev + k.axis[i] * qd[i];
    dw[i] = dw_prev + k.axis[i] * qdd[i] + w_prev.cross(k.axis[i] * qd[i]);
    const LinkInertia& li = inertia.link[i];
    c[i] = p + k.rotation[i] * li.com_m;
    const Vec3 rc = c[i] - p;
    const Vec3 a_c = a_p + dw[i].cross(rc) + w[i].cross(w[i].cross(rc));
    const Mat3 inertia_world = k.rotation[i] * li.inertia_kgm2 * k.rotation[i].transpose();
    f[i] = li.mass_kg * a_c;                                              // Newton
    n[i] = inertia_world * dw[i] + w[i].cross(inertia_world * w[i]);  // Euler, about c_i
    w_prev = w[i];
    dw_prev = dw[i];
    a_prev = a_p;
    p_prev = p;
  }
  // Backward pass: force and moment (about the joint point) that the parent exerts.
  JointVector tau;
  Vec3 f_child = Vec3::Zero(), n_child = Vec3::Zero();  // at the child's joint point
  for (int i = kLegJoints - 1; i >= 0; --i) {
    const Vec3& p = k.joint_position_m[i];
    Vec3 moment = n[i] + (c[i] - p).cross(f[i]) + n_child;
    if (i + 1 < kLegJoints) moment += (k.joint_position_m[i + 1] - p).cross(f_child);
    const Vec3 force = f[i] + f_child;
    tau[i] = k.axis[i].dot(moment);
    f_child = force;
    n_child = moment;
  }
  return tau;
}

Mat3 mass_matrix(const LegKinematics& k, const LegInertias& inertia) {
  Mat3 m;
  const JointVector zero = JointVector::Zero();
  for (int j = 0; j < kLegJoints; ++j) {
    m.col(j) = inverse_dynamics(k, inertia, zero, JointVector::Unit(j), 0.0);
  }
  return m;
}

}  // namespace tarsus
