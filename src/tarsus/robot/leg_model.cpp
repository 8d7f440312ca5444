#include "tarsus/robot/leg_model.hpp"

#include "tarsus/core/units.hpp"

namespace tarsus {

const char* joint_name(int j) {
  static const char* const kNames[kLegJoints] = {"coxa", "femur", "tibia"};
  return (j >= 0 && j < kLegJoints) ? kNames[j] : "?";
}

LegModel default_leg_model() {
  using units::deg_to_rad;
  LegModel m;
  // Coxa link: the femur servo (MX-64, 0.126 kg) near its distal end plus a bracket.
  m.coxa_link.mass_kg = 0.160;
  m.coxa_link.com_m = Vec3(0.0, -0.050, 0.0);
  m.coxa_link.inertia_kgm2 = Vec3(1.0e-4, 5.0e-5, 1.0e-4).asDiagonal();
  // Femur link: the tibia servo near its distal end plus brackets.
  m.femur_link.mass_kg = 0.170;
  m.femur_link.com_m = Vec3(0.0, -0.085, 0.0);
  m.femur_link.inertia_kgm2 = Vec3(1.5e-4, 6.0e-5, 1.5e-4).asDiagonal();
  m.joints[0].min_rad = deg_to_rad(-90.0);
  m.joints[0].max_rad = deg_to_rad(90.0);
  m.joints[1].min_rad = deg_to_rad(-90.0);
  m.joints[1].max_rad = deg_to_rad(90.0);
  m.joints[2].min_rad = deg_to_rad(-120.0);
  m.joints[2].max_rad = deg_to_rad(120.0);
  return m;
}

}  // namespace tarsus
