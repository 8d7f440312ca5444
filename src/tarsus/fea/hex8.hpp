#pragma once
// Trilinear 8-node hexahedron (C3D8) for a cubic voxel of side h.
//
// Local node order is CalculiX/Abaqus C3D8: natural coordinates (ξ, η, ζ) along (x, y, z),
//   0 (−,−,−) 1 (+,−,−) 2 (+,+,−) 3 (−,+,−) 4 (−,−,+) 5 (+,−,+) 6 (+,+,+) 7 (−,+,+).
// Voigt order of strain/stress: xx, yy, zz, xy, yz, zx (engineering shear strains).
// Every voxel element is the same cube, so one 24×24 stiffness serves the whole mesh.
#include <Eigen/Core>
#include <array>

namespace tarsus::fea {

using Matrix24 = Eigen::Matrix<double, 24, 24>;
using Vector24 = Eigen::Matrix<double, 24, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Matrix6x24 = Eigen::Matrix<double, 6, 24>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

// Node offsets (0/1 in x, y, z) of the local nodes, in C3D8 order.
inline constexpr std::array<std::array<int, 3>, 8> kHexNodeOffsets{
    {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};

// Isotropic elasticity matrix (Hooke's law in Voigt form).
Matrix6 elasticity_matrix(double youngs_modulus_pa, double poisson_ratio);

// Strain-displacement matrix B at natural coordinates (ξ, η, ζ) of a cube of side h.
Matrix6x24 hex8_b_matrix(double h_m, double xi, double eta, double zeta);

// K_e = ∫ Bᵀ D B dV with 2×2×2 Gauss–Legendre points ±1/√3 (full integration, as CalculiX
// C3D8). Units N/m.
Matrix24 hex8_stiffness(const Matrix6& d, double h_m);

// Von Mises equivalent stress of a Voigt stress vector.
double von_mises(const Vector6& s);

}  // namespace tarsus::fea
