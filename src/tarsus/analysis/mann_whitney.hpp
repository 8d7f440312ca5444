#pragma once
// Mann–Whitney U test with SciPy's conventions (scipy.stats.mannwhitneyu, SciPy 1.10 as
// shipped by Debian 12, the reference implementation the tests compare against):
// - U1 = R1 − n1(n1+1)/2 with average ranks for ties; the reported statistic is U1 (for x);
// - method "auto": exact unless both samples are larger than 8 or there are ties, in which
//   case the normal approximation with tie correction and continuity correction is used
//   (note: REFERENCES.md words this as "both ≤ 8"; SciPy's code uses exact whenever
//   either sample is ≤ 8 and there are no ties, and we follow the code);
// - two-sided p = 2·sf(max(U1, U2)), clipped to 1; "greater" uses U1, "less" uses U2.
#include <string>
#include <vector>

namespace tarsus {

enum class Alternative { kTwoSided, kLess, kGreater };
enum class MwuMethod { kAuto, kExact, kAsymptotic };

struct MannWhitneyResult {
  double u = 0.0;  // U1, the statistic for x
  double p = 1.0;
  MwuMethod method_used = MwuMethod::kAuto;  // kExact or kAsymptotic
  bool has_ties = false;
};

// Throws InputError when a sample is empty or holds a non-finite value.
MannWhitneyResult mann_whitney_u(const std::vector<double>& x, const std::vector<double>& y,
                                 Alternative alternative = Alternative::kTwoSided,
                                 MwuMethod method = MwuMethod::kAuto, bool continuity = true);

// P(U ≥ k) under the null for sample sizes m, n (exact, no ties): the number of
// arrangements with U ≥ k over C(m+n, m), counted with the recurrence
// f(m, n, k) = f(m−1, n, k−n) + f(m, n−1, k) (Mann & Whitney 1947).
double mwu_exact_sf(int k, int m, int n);

Alternative parse_alternative(const std::string& s, const std::string& source);
MwuMethod parse_mwu_method(const std::string& s, const std::string& source);
const char* to_string(Alternative a);
const char* to_string(MwuMethod m);

}  // namespace tarsus
