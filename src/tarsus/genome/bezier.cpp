#include "tarsus/genome/bezier.hpp"

#include <algorithm>

namespace tarsus {

namespace {
// de Casteljau over a small copy; control-point counts are ≤ 8 so this stays on the stack
// in practice (small-vector optimisation is not worth the code).
Vec3 de_casteljau(const std::vector<Vec3>& p, double t) {
  const std::size_t n = p.size();
  if (n == 0) return Vec3::Zero();
  Vec3 tmp[16];
  std::vector<Vec3> heap;
  Vec3* w = tmp;
  if (n > 16) {
    heap.assign(p.begin(), p.end());
    w = heap.data();
  } else {
    std::copy(p.begin(), p.end(), tmp);
  }
  for (std::size_t r = 1; r < n; ++r)
    for (std::size_t i = 0; i + r < n; ++i) w[i] = (1.0 - t) * w[i] + t * w[i + 1];
  return w[0];
}
}  // namespace

Vec3 Bezier::evaluate(double t) const { return de_casteljau(points_, t); }

Vec3 Bezier::derivative(double t) const {
  const int d = degree();
  if (d < 1) return Vec3::Zero();
  std::vector<Vec3> diff(static_cast<std::size_t>(d));
  for (int i = 0; i < d; ++i) diff[i] = d * (points_[i + 1] - points_[i]);
  return de_casteljau(diff, t);
}

double Bezier::speed_bound() const {
  double m = 0.0;
  for (std::size_t i = 0; i + 1 < points_.size(); ++i)
    m = std::max(m, (points_[i + 1] - points_[i]).norm());
  return degree() * m;
}

}  // namespace tarsus
