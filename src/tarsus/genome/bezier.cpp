#include "tarsus/genome/bezier.hpp"

#include <algorithm>
#include <vector>

namespace tarsus {

namespace {
// de Casteljau in place over w[0..n).
Vec3 de_casteljau_inplace(Vec3* w, std::size_t n, double t) {
  if (n == 0) return Vec3::Zero();
  for (std::size_t r = 1; r < n; ++r)
    for (std::size_t i = 0; i + r < n; ++i) w[i] = (1.0 - t) * w[i] + t * w[i + 1];
  return w[0];
}

// Control-point counts are <= 8, so the working copy lives on the stack; longer curves
// (never produced by the GA) fall back to the heap.
constexpr std::size_t kStackPoints = 16;
}  // namespace

Vec3 Bezier::evaluate(double t) const {
  const std::size_t n = points_.size();
  if (n > kStackPoints) {
    std::vector<Vec3> w(points_);
    return de_casteljau_inplace(w.data(), n, t);
  }
  Vec3 w[kStackPoints];
  std::copy(points_.begin(), points_.end(), w);
  return de_casteljau_inplace(w, n, t);
}

Vec3 Bezier::derivative(double t) const {
  // Hodograph: a Bezier of degree d-1 over d (P_{i+1} - P_i).
  const int d = degree();
  if (d < 1) return Vec3::Zero();
  const auto nd = static_cast<std::size_t>(d);
  std::vector<Vec3> heap;
  Vec3 tmp[kStackPoints];
  Vec3* w = tmp;
  if (nd > kStackPoints) {
    heap.resize(nd);
    w = heap.data();
  }
  for (std::size_t i = 0; i < nd; ++i) w[i] = d * (points_[i + 1] - points_[i]);
  return de_casteljau_inplace(w, nd, t);
}

double Bezier::speed_bound() const {
  double m = 0.0;
  for (std::size_t i = 0; i + 1 < points_.size(); ++i)
    m = std::max(m, (points_[i + 1] - points_[i]).norm());
  return degree() > 0 ? degree() * m : 0.0;
}

}  // namespace tarsus
