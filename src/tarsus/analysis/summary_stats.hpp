#pragma once
// Small descriptive statistics used by the analysis tables.
#include <vector>

#include "tarsus/core/mean_se.hpp"

namespace tarsus::analysis {

// Mean ± SE lives in core (every module uses it); the analysis tables name it here too.
using tarsus::MeanSe;
using tarsus::mean_se;

// The convergence point of a (best-so-far) fitness series: the first index g after which
// every value stays within tolerance_fraction·|final value| of the final value
// (|s[g'] − s_last| ≤ tol·|s_last| for all g' ≥ g; with s_last = 0 that means equal to it).
// −1 for an empty series.
int convergence_index(const std::vector<double>& series, double tolerance_fraction = 0.01);

}  // namespace tarsus::analysis
