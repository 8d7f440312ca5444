#pragma once
// Small shared linear-algebra vocabulary. All quantities are SI (m, kg, s, N) unless a
// name says otherwise.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tarsus {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec3f = Eigen::Vector3f;
using Vec3i = Eigen::Vector3i;

}  // namespace tarsus
