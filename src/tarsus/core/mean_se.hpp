#pragma once
// Mean, sample standard deviation and standard error of a sample. In core so that every
// module can use it (the analysis tables, the environments' validation cases, the CLI).
#include <vector>

namespace tarsus {

struct MeanSe {
  int n = 0;
  double mean = 0.0;  // NaN when n = 0
  double sd = 0.0;    // sample standard deviation s (n − 1); NaN when n < 2
  double se = 0.0;    // standard error s/√n; NaN when n < 2
};

// Over the finite values of x (non-finite ones are left out).
MeanSe mean_se(const std::vector<double>& x);

}  // namespace tarsus
