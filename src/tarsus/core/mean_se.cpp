#include "tarsus/core/mean_se.hpp"

#include <cmath>
#include <limits>

namespace tarsus {

MeanSe mean_se(const std::vector<double>& x) {
  MeanSe r;
  double sum = 0.0;
  for (double v : x)
    if (std::isfinite(v)) {
      sum += v;
      ++r.n;
    }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (r.n == 0) return {0, nan, nan, nan};
  r.mean = sum / r.n;
  if (r.n < 2) {
    r.sd = r.se = nan;
    return r;
  }
  double ss = 0.0;
  for (double v : x)
    if (std::isfinite(v)) ss += (v - r.mean) * (v - r.mean);
  r.sd = std::sqrt(ss / (r.n - 1));
  r.se = r.sd / std::sqrt(static_cast<double>(r.n));
  return r;
}

}  // namespace tarsus
