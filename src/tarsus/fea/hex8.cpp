#include "tarsus/fea/hex8.hpp"

#include <cmath>

namespace tarsus::fea {

Matrix6 elasticity_matrix(double e, double nu) {
  const double lambda = e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
  const double mu = e / (2.0 * (1.0 + nu));
  Matrix6 d = Matrix6::Zero();
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) d(a, b) = lambda;
    d(a, a) = lambda + 2.0 * mu;
    d(3 + a, 3 + a) = mu;
  }
  return d;
}

Matrix6x24 hex8_b_matrix(double h, double xi, double eta, double zeta) {
  // N_a = (1 + ξ ξ_a)(1 + η η_a)(1 + ζ ζ_a)/8; the cube's Jacobian is (h/2)·I, so
  // ∂N/∂x = (2/h) ∂N/∂ξ.
  Matrix6x24 b = Matrix6x24::Zero();
  const double s = 2.0 / h;
  for (int a = 0; a < 8; ++a) {
    const double xa = 2.0 * kHexNodeOffsets[a][0] - 1.0;
    const double ya = 2.0 * kHexNodeOffsets[a][1] - 1.0;
    const double za = 2.0 * kHexNodeOffsets[a][2] - 1.0;
    const double dx = s * 0.125 * xa * (1.0 + eta * ya) * (1.0 + zeta * za);
    const double dy = s * 0.125 * ya * (1.0 + xi * xa) * (1.0 + zeta * za);
    const double dz = s * 0.125 * za * (1.0 + xi * xa) * (1.0 + eta * ya);
    const int c = 3 * a;
    b(0, c + 0) = dx;
    b(1, c + 1) = dy;
    b(2, c + 2) = dz;
    b(3, c + 0) = dy;
    b(3, c + 1) = dx;
    b(4, c + 1) = dz;
    b(4, c + 2) = dy;
    b(5, c + 0) = dz;
    b(5, c + 2) = dx;
  }
  return b;
}

Matrix24 hex8_stiffness(const Matrix6& d, double h) {
  const double g = 1.0 / std::sqrt(3.0);
  const double det_j = (h / 2.0) * (h / 2.0) * (h / 2.0);
  Matrix24 k = Matrix24::Zero();
  for (int p = 0; p < 8; ++p) {
    const Matrix6x24 b = hex8_b_matrix(h, (p & 1) ? g : -g, (p & 2) ? g : -g, (p & 4) ? g : -g);
    k.noalias() += b.transpose() * d * b * det_j;  // Gauss weights are 1
  }
  // Exact symmetry (rounding in the products leaves ~1 ulp differences).
  return 0.5 * (k + k.transpose());
}

double von_mises(const Vector6& s) {
  const double a = s(0) - s(1), b = s(1) - s(2), c = s(2) - s(0);
  return std::sqrt(0.5 * (a * a + b * b + c * c) +
                   3.0 * (s(3) * s(3) + s(4) * s(4) + s(5) * s(5)));
}

}  // namespace tarsus::fea
