#pragma once
// Unit helpers. Everything that crosses a module boundary is SI; these make the
// conversions at the edges (config files in degrees, print exports in millimetres) explicit.
#include <numbers>

namespace tarsus::units {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kGravity = 9.81;  // m/s², standard value used by every model

constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }
constexpr double mm_to_m(double mm) { return mm * 1e-3; }
constexpr double m_to_mm(double m) { return m * 1e3; }

}  // namespace tarsus::units
