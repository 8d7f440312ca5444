#pragma once
// A Bezier curve of any degree (degree = control points − 1).
#include <vector>

#include "tarsus/core/vec.hpp"

namespace tarsus {

class Bezier {
 public:
  Bezier() = default;
  explicit Bezier(std::vector<Vec3> control_points) : points_(std::move(control_points)) {}

  int degree() const { return static_cast<int>(points_.size()) - 1; }
  const std::vector<Vec3>& control_points() const { return points_; }
  std::vector<Vec3>& control_points() { return points_; }

  // Point at parameter t in [0, 1] (de Casteljau; numerically stable for any degree).
  Vec3 evaluate(double t) const;
  // First derivative dB/dt at t (a Bezier of degree − 1 over the point differences).
  Vec3 derivative(double t) const;
  // Upper bound on |dB/dt| over [0, 1]: degree · max |P_{i+1} − P_i| (convex hull property
  // of the hodograph). Used to choose a sampling step that leaves no gaps.
  double speed_bound() const;

 private:
  std::vector<Vec3> points_;
};

}  // namespace tarsus
