#pragma once
// Rigid-body dynamics of the three-link leg with a fixed base: recursive Newton–Euler
// inverse dynamics (Luh, Walker & Paul 1980; Featherstone, *Rigid Body Dynamics
// Algorithms*, §5.3) in world coordinates, the joint-space mass matrix from unit
// accelerations, and forward dynamics M·q̈ = τ − h(q, q̇) with the servo armature on the
// diagonal. Fixed-size Eigen only: no heap allocation.
#include <array>

#include "tarsus/robot/kinematics.hpp"
#include "tarsus/robot/leg_model.hpp"

namespace tarsus {

// The three links' inertias (coxa, femur, tibia), each in its link frame.
struct LegInertias {
  std::array<LinkInertia, kLegJoints> link;
};

// The tibia's inertia in the tibia frame from grid-frame mass properties (mass, centre of
// mass and inertia about it in grid axes).
LinkInertia tibia_link_inertia(double mass_kg, const Vec3& com_grid_m, const Mat3& inertia_grid_kgm2,
                               const LegModel& model);

LegInertias leg_inertias(const LegModel& model, const LinkInertia& tibia);

// τ = M(q)·q̈ + C(q, q̇)·q̇ + g(q): the joint torques that produce q̈ at (q, q̇) with no
// external load (links only, armature excluded). gravity_mps2 = 0 leaves gravity out.
JointVector inverse_dynamics(const LegKinematics& k, const LegInertias& inertia,
                             const JointVector& qd, const JointVector& qdd, double gravity_mps2);

// Joint-space mass matrix of the links (armature excluded).
Mat3 mass_matrix(const LegKinematics& k, const LegInertias& inertia);

}  // namespace tarsus
