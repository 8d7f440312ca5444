#include "tarsus/analysis/validation.hpp"

#include "tarsus/analysis/mann_whitney.hpp"

namespace tarsus {

std::vector<ValidationCase> analysis_validation_cases() {
  ValidationCase c;
  c.name = "stats/mann-whitney";
  c.module = "analysis";
  c.quick = true;
  c.run = [] {
    const std::vector<double> x{19, 22, 16, 29, 24}, y{20, 11, 17, 12};
    const char* src = "scipy.stats.mannwhitneyu docstring (REFERENCES.md, Statistics)";
    const auto exact = mann_whitney_u(x, y);
    const auto asym = mann_whitney_u(x, y, Alternative::kTwoSided, MwuMethod::kAsymptotic);
    return std::vector<ValidationResult>{
        make_relative_result("stats/mann-whitney/U", "U", exact.u, 17.0, 0.0, src),
        make_relative_result("stats/mann-whitney/exact-p", "p", exact.p, 0.1111111111111111,
                             1e-12, src),
        make_relative_result("stats/mann-whitney/asymptotic-p", "p", asym.p,
                             0.11134688653314041, 1e-12, src)};
  };
  return {c};
}

}  // namespace tarsus
