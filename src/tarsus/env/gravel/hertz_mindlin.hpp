#pragma once
// Hertz–Mindlin contact law with tangential history, Coulomb friction and elastic–plastic
// spring-dashpot rolling resistance, as in LIGGGHTS `gran model hertz tangential history`
// and Chrono SMC (REFERENCES.md, Gravel):
//   1/E* = Σ(1−ν²)/E,  1/G* = Σ 2(2−ν)(1+ν)/E,  R* = r_i r_j/(r_i+r_j),  m* likewise
//   S_n = 2E*√(R*δ),  S_t = 8G*√(R*δ)
//   F_n = (2/3)S_n·δ − γ_n·v_n  (elastic part (4/3)E*√R*·δ^1.5, Hertz 1882)
//   γ_n = D·√(S_n m*),  γ_t = D·√(S_t m*)  (REFERENCES: D = −2√(5/6)·β, β from ln e;
//   here D is calibrated so that a normal impact gives e exactly, see below)
//   F_t = −S_t·ξ − γ_t·v_t, capped at μ·F_n (ξ: tangential spring, the contact's history)
// Rolling resistance: EPSD2 (Ai, Chen, Rotter, Ooi 2011, "Assessment of rolling resistance
// models in DEM", Powder Technol. 206, model C without damping): k_r = 2.25·k_n·μ_r²·R*²,
// M_r ← M_r − k_r·ω_rel·dt, capped at μ_r·R*·F_n (twist included, see rolling_torque).
#include <cmath>

namespace tarsus::gravel {

// Constants of one material pair, fixed for a simulation.
struct ContactLaw {
  double e_star_pa = 0.0;     // effective Young's modulus E*
  double g_star_pa = 0.0;     // effective shear modulus G*
  double damping_beta = 0.0;  // D in γ = D·√(S m*)  (≥ 0)
  double friction = 0.0;      // Coulomb μ
  double rolling = 0.0;       // rolling resistance μ_r (dimensionless, lever R*)
  double t_over_n = 0.0;      // S_t/S_n = 4G*/E* (same contact radius)
  double sqrt_t_over_n = 0.0; // γ_t/γ_n = √(S_t/S_n)
};

// The damping factor D (γ_n = D·√(S_n m*)) that makes a normal Hertz impact rebound with
// restitution e. The LIGGGHTS/Tsuji closed form D = −2√(5/6)·ln e/√(ln²e + π²) gives
// e ≈ 0.39 for a requested 0.3 (it is the linear-spring formula); e does not depend on the
// impact speed for this damping (Tsuji, Tanaka, Ishida 1992), so D is found once from the
// dimensionless impact x'' = −max(0, x^1.5 + D·√1.5·x^¼·x'), x(0) = 0, x'(0) = 1
// (RK4, bisection on D), with the same no-cohesion clamp as the force below.
inline double hertz_rebound(double d) {
  const double c = d * std::sqrt(1.5);
  auto acc = [c](double x, double v) {
    if (x <= 0.0) return 0.0;
    const double a = x * std::sqrt(x) + c * std::sqrt(std::sqrt(x)) * v;
    return a > 0.0 ? -a : 0.0;
  };
  double x = 0.0, v = 1.0;
  const double h = 2e-3;
  for (int k = 0; k < 200000; ++k) {
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
    x += h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (x <= 0.0 && k > 0) return v < 0.0 ? -v : 0.0;
  }
  return 0.0;  // never left the contact (fully damped)
}

inline double hertz_damping_for_restitution(double e) {
  if (e >= 1.0) return 0.0;
  double lo = 0.0, hi = 20.0;
  for (int it = 0; it < 48; ++it) {
    const double mid = 0.5 * (lo + hi);
    (hertz_rebound(mid) > e ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Law for two bodies of the same material (E, ν), or a sphere on a rigid-ish wall of it.
inline ContactLaw make_contact_law(double youngs_pa, double poisson, double restitution,
                                   double friction, double rolling) {
  ContactLaw c;
  c.e_star_pa = youngs_pa / (2.0 * (1.0 - poisson * poisson));
  c.g_star_pa = youngs_pa / (4.0 * (2.0 - poisson) * (1.0 + poisson));
  c.damping_beta = hertz_damping_for_restitution(restitution);
  c.friction = friction;
  c.rolling = rolling;
  c.t_over_n = 4.0 * c.g_star_pa / c.e_star_pa;
  c.sqrt_t_over_n = std::sqrt(c.t_over_n);
  return c;
}

// Elastic Hertz normal force for overlap δ (N).
inline double hertz_elastic_force(const ContactLaw& c, double r_eff, double delta) {
  return (4.0 / 3.0) * c.e_star_pa * std::sqrt(r_eff) * delta * std::sqrt(delta);
}

// Elastic energy stored in a Hertz contact of overlap δ: (8/15)E*√R*·δ^2.5 (J).
inline double hertz_elastic_energy(const ContactLaw& c, double r_eff, double delta) {
  return (8.0 / 15.0) * c.e_star_pa * std::sqrt(r_eff) * delta * delta * std::sqrt(delta);
}

// One contact evaluation. n points from body j to body i (unit), delta > 0 is the overlap,
// vr the velocity of i relative to j at the contact point, xi the tangential spring
// (history, updated in place), dt the step. Writes the force on i into f.
// Returns the normal force magnitude (≥ 0), which the rolling term needs.
template <typename H>
[[gnu::always_inline]] inline double hertz_mindlin_force(const ContactLaw& c, double r_eff, double m_eff, double delta,
                                  const double n[3], const double vr[3], H xi[3], double dt,
                                  double f[3], double* kn_out = nullptr) {
  const double sn = 2.0 * c.e_star_pa * std::sqrt(r_eff * delta);
  const double st = c.t_over_n * sn;             // 8G*√(R*δ)
  const double gn = c.damping_beta * std::sqrt(sn * m_eff);
  const double gt = c.sqrt_t_over_n * gn;        // D·√(S_t m*)
  const double vn = vr[0] * n[0] + vr[1] * n[1] + vr[2] * n[2];
  const double vt[3] = {vr[0] - vn * n[0], vr[1] - vn * n[1], vr[2] - vn * n[2]};

  double fn = (2.0 / 3.0) * sn * delta - gn * vn;
  if (fn < 0.0) fn = 0.0;  // no cohesion

  // Keep the spring in the current tangent plane with its length (frame rotation).
  double s[3] = {double(xi[0]), double(xi[1]), double(xi[2])};
  const double s2 = s[0] * s[0] + s[1] * s[1] + s[2] * s[2];
  if (s2 > 0.0) {
    const double sd = s[0] * n[0] + s[1] * n[1] + s[2] * n[2];
    for (int k = 0; k < 3; ++k) s[k] -= sd * n[k];
    const double s2p = s[0] * s[0] + s[1] * s[1] + s[2] * s[2];
    if (s2p > 0.0) {
      const double scale = std::sqrt(s2 / s2p);
      for (int k = 0; k < 3; ++k) s[k] *= scale;
    }
  }
  for (int k = 0; k < 3; ++k) s[k] += vt[k] * dt;
  double ft[3] = {-st * s[0] - gt * vt[0], -st * s[1] - gt * vt[1], -st * s[2] - gt * vt[2]};
  const double ft2 = ft[0] * ft[0] + ft[1] * ft[1] + ft[2] * ft[2];
  const double fmax = c.friction * fn;
  if (ft2 > fmax * fmax) {
    // Sliding: cap at Coulomb and set the spring to match the capped force.
    const double ratio = fmax / std::sqrt(ft2);
    for (int k = 0; k < 3; ++k) {
      ft[k] *= ratio;
      s[k] = st > 0.0 ? -(ft[k] + gt * vt[k]) / st : 0.0;
    }
  }
  for (int k = 0; k < 3; ++k) {
    xi[k] = H(s[k]);
    f[k] = fn * n[k] + ft[k];
  }
  if (kn_out) *kn_out = sn;
  return fn;
}

// EPSD2 rolling resistance: updates the rolling torque m (history, torque on i) from the
// relative angular velocity w_rel = ω_i − ω_j. The twist (normal) component is resisted
// by the same spring and cap: without it a sphere spinning about the contact normal on a
// floor never stops (and never sleeps).
template <typename H>
inline void rolling_torque(const ContactLaw& c, double r_eff, double fn, double kn,
                           const double n[3], const double w_rel[3], H m[3], double dt,
                           double out[3]) {
  if (c.rolling <= 0.0 || fn <= 0.0) {
    for (int k = 0; k < 3; ++k) { m[k] = H(0); out[k] = 0.0; }
    return;
  }
  (void)n;
  const double kr = 2.25 * kn * c.rolling * c.rolling * r_eff * r_eff;
  double t[3];
  for (int k = 0; k < 3; ++k) t[k] = double(m[k]) - kr * w_rel[k] * dt;
  const double t2 = t[0] * t[0] + t[1] * t[1] + t[2] * t[2];
  const double tmax = c.rolling * r_eff * fn;
  if (t2 > tmax * tmax) {
    const double ratio = tmax / std::sqrt(t2);
    for (int k = 0; k < 3; ++k) t[k] *= ratio;
  }
  for (int k = 0; k < 3; ++k) { m[k] = H(t[k]); out[k] = t[k]; }
}

}  // namespace tarsus::gravel
