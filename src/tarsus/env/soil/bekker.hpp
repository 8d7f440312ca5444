#pragma once
// Closed-form Bekker pressure–sinkage (Bekker 1969; Wong, Theory of Ground Vehicles, eq. 2.1):
//   p = (k_c/b + k_φ)·zⁿ, b the smaller dimension of the contact patch; tarsus uses the
//   SCM patch size 1/b = perimeter/(2·area), so a square plate of side W has b = W/2.
#include <cmath>

#include "tarsus/env/soil/soil_params.hpp"

namespace tarsus::soil {

inline double bekker_pressure_pa(const SoilParams& p, double b_m, double sinkage_m) {
  return (p.k_c / b_m + p.k_phi) * std::pow(sinkage_m, p.n);
}

inline double bekker_sinkage_m(const SoilParams& p, double b_m, double pressure_pa) {
  return std::pow(pressure_pa / (p.k_c / b_m + p.k_phi), 1.0 / p.n);
}

// b of a square plate of side W under the SCM convention (perimeter 4W, area W²).
inline double square_plate_b_m(double side_m) { return 0.5 * side_m; }

}  // namespace tarsus::soil
