#pragma once
// SPH smoothing kernels in 3-D, parametrised by their support radius H (W = 0 for r ≥ H).
// Both are normalised (∫W dV = 1), non-negative and radially decreasing; tests check this
// for every kernel type (tests/env/fluid/sph_kernel_test.cpp).
//
//   CubicSplineKernel: Monaghan 1992 M4 spline written with q = r/H (as in SPlisHSPlasH):
//     W = k·(6q³ − 6q² + 1) for q ≤ ½,  k·2(1 − q)³ for ½ < q ≤ 1,  k = 8/(π H³).
//   WendlandC2Kernel: Wendland 1995 C², W = 21/(2π H³)·(1 − q)⁴(1 + 4q).
// grad(dx, dy, dz, r) returns the factor f with ∇W = f·(dx, dy, dz) (so no division when
// the caller already has r).
#include <cmath>
#include <numbers>

namespace tarsus::fluid {

struct CubicSplineKernel {
  explicit CubicSplineKernel(double support_m)
      : h(support_m), inv_h(1.0 / support_m),
        k(8.0 / (std::numbers::pi * support_m * support_m * support_m)), l(6.0 * k) {}

  double W(double r) const {
    const double q = r * inv_h;
    if (q > 1.0) return 0.0;
    if (q <= 0.5) return k * (6.0 * q * q * q - 6.0 * q * q + 1.0);
    const double a = 1.0 - q;
    return 2.0 * k * a * a * a;
  }
  // dW/dr · 1/r (0 at r = 0 by symmetry).
  double grad_factor(double r) const {
    const double q = r * inv_h;
    if (q > 1.0 || r <= 1e-12 * h) return 0.0;
    if (q <= 0.5) return l * q * (3.0 * q - 2.0) * inv_h / r;
    const double a = 1.0 - q;
    return -l * a * a * inv_h / r;
  }
  double W0() const { return k; }
  // W(r) and grad_factor(r) without a branch (both pieces computed, then selected): the
  // same expressions, so the same bits, in a loop the compiler can vectorise. r = 0 gives
  // g = 0 (its division's inf or NaN is discarded by the select).
  void w_and_grad(double r, double& w, double& g) const {
    const double q = r * inv_h;
    const double a = 1.0 - q;
    const double w_in = k * (6.0 * q * q * q - 6.0 * q * q + 1.0);
    const double w_out = 2.0 * k * a * a * a;
    const double g_in = l * q * (3.0 * q - 2.0) * inv_h / r;
    const double g_out = -l * a * a * inv_h / r;
    const bool inner = q <= 0.5, outside = q > 1.0;
    w = outside ? 0.0 : (inner ? w_in : w_out);
    g = (outside || r <= 1e-12 * h) ? 0.0 : (inner ? g_in : g_out);
  }

  double h, inv_h, k, l;
};

struct WendlandC2Kernel {
  explicit WendlandC2Kernel(double support_m)
      : h(support_m), inv_h(1.0 / support_m),
        k(21.0 / (2.0 * std::numbers::pi * support_m * support_m * support_m)) {}

  double W(double r) const {
    const double q = r * inv_h;
    if (q > 1.0) return 0.0;
    const double a = 1.0 - q;
    return k * a * a * a * a * (1.0 + 4.0 * q);
  }
  // dW/dq = −20 k q (1 − q)³  →  dW/dr / r = −20 k (1 − q)³ / H².
  double grad_factor(double r) const {
    const double q = r * inv_h;
    if (q > 1.0 || r <= 1e-12 * h) return 0.0;
    const double a = 1.0 - q;
    return -20.0 * k * a * a * a * inv_h * inv_h;
  }
  double W0() const { return k; }

  double h, inv_h, k;
};

}  // namespace tarsus::fluid
