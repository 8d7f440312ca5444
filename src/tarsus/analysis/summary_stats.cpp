#include "tarsus/analysis/summary_stats.hpp"

#include <cmath>
#include <limits>

namespace tarsus::analysis {

int convergence_index(const std::vector<double>& series, double tolerance_fraction) {
  if (series.empty()) return -1;
  const double last = series.back();
  const double tol = tolerance_fraction * std::abs(last);
  int g = static_cast<int>(series.size()) - 1;
  while (g > 0 && std::abs(series[g - 1] - last) <= tol) --g;
  return g;
}

}  // namespace tarsus::analysis
