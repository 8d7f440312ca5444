#include "tarsus/analysis/mann_whitney.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "tarsus/core/error.hpp"

namespace tarsus {

namespace {

struct Ranked {
  std::vector<double> ranks;  // average ranks, 1-based, in input order
  double tie_term = 0.0;      // Σ (t³ − t) over tie groups
  bool ties = false;
};

Ranked average_ranks(const std::vector<double>& v) {
  const std::size_t n = v.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  Ranked r;
  r.ranks.assign(n, 0.0);
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i + 1;
    while (j < n && v[order[j]] == v[order[i]]) ++j;
    const double avg = 0.5 * static_cast<double>(i + 1 + j);  // mean of ranks i+1 .. j
    for (std::size_t q = i; q < j; ++q) r.ranks[order[q]] = avg;
    const double t = static_cast<double>(j - i);
    if (j - i > 1) {
      r.ties = true;
      r.tie_term += t * t * t - t;
    }
    i = j;
  }
  return r;
}

double normal_sf(double z) { return 0.5 * std::erfc(z / std::sqrt(2.0)); }

void check_sample(const std::vector<double>& s, const char* name) {
  if (s.empty()) throw InputError(std::string("--") + name, "", "sample is empty");
  for (std::size_t i = 0; i < s.size(); ++i)
    if (!std::isfinite(s[i]))
      throw InputError(std::string("--") + name, "[" + std::to_string(i) + "]",
                       "value " + format_number(s[i]) + " is not finite");
}

}  // namespace

double mwu_exact_sf(int k, int m, int n) {
  const int max_u = m * n;
  if (k <= 0) return 1.0;
  if (k > max_u) return 0.0;
  // f[a][b][u]: arrangements of a x's and b y's with U = u, in doubles (counts stay exact
  // up to 2^53, far beyond the sizes exact tests are used for). Row a needs only row a − 1,
  // so two rows over b are kept: memory O(n·m·n) rather than O(m·n·m·n).
  using Row = std::vector<std::vector<double>>;  // [b][u]
  Row prev(static_cast<std::size_t>(n + 1)), cur(static_cast<std::size_t>(n + 1));
  for (int a = 0; a <= m; ++a) {
    for (int b = 0; b <= n; ++b) {
      auto& c = cur[b];
      c.assign(static_cast<std::size_t>(a * b + 1), 0.0);
      if (a == 0 || b == 0) {
        c[0] = 1.0;
        continue;
      }
      // The largest element is an x (adds b to U) or a y (adds nothing).
      const auto& from_x = prev[b];
      const auto& from_y = cur[b - 1];
      for (int u = 0; u <= a * b; ++u) {
        double count = 0.0;
        if (u - b >= 0 && u - b < static_cast<int>(from_x.size())) count += from_x[u - b];
        if (u < static_cast<int>(from_y.size())) count += from_y[u];
        c[u] = count;
      }
    }
    std::swap(prev, cur);
  }
  const auto& dist = prev[n];
  double tail = 0.0, total = 0.0;
  for (int u = 0; u <= max_u; ++u) {
    total += dist[u];
    if (u >= k) tail += dist[u];
  }
  return tail / total;
}

MannWhitneyResult mann_whitney_u(const std::vector<double>& x, const std::vector<double>& y,
                                 Alternative alternative, MwuMethod method, bool continuity) {
  check_sample(x, "x");
  check_sample(y, "y");
  const int n1 = static_cast<int>(x.size()), n2 = static_cast<int>(y.size());
  std::vector<double> xy(x);
  xy.insert(xy.end(), y.begin(), y.end());
  const Ranked r = average_ranks(xy);
  const double r1 = std::accumulate(r.ranks.begin(), r.ranks.begin() + n1, 0.0);
  const double u1 = r1 - n1 * (n1 + 1) / 2.0;
  const double u2 = static_cast<double>(n1) * n2 - u1;

  MannWhitneyResult out;
  out.u = u1;
  out.has_ties = r.ties;
  if (method == MwuMethod::kAuto)
    method = ((n1 > 8 && n2 > 8) || r.ties) ? MwuMethod::kAsymptotic : MwuMethod::kExact;
  out.method_used = method;

  double u = 0.0, factor = 1.0;
  switch (alternative) {
    case Alternative::kGreater: u = u1; break;
    case Alternative::kLess: u = u2; break;
    case Alternative::kTwoSided: u = std::max(u1, u2); factor = 2.0; break;
  }
  double p;
  if (method == MwuMethod::kExact) {
    // SciPy truncates U to an integer here (U.astype(int)); with ties that is an
    // approximation, which is why "auto" avoids it.
    p = mwu_exact_sf(static_cast<int>(u), n1, n2);
  } else {
    const double n = n1 + n2;
    const double mu = n1 * n2 / 2.0;
    const double s = std::sqrt(n1 * n2 / 12.0 * ((n + 1.0) - r.tie_term / (n * (n - 1.0))));
    double num = u - mu;
    if (continuity) num -= 0.5;
    // All values equal (s = 0): SciPy's z is −inf with the continuity correction, so
    // p = 1; we give p = 1 in every case (no evidence either way).
    p = s > 0.0 ? normal_sf(num / s) : 1.0;
  }
  out.p = std::clamp(p * factor, 0.0, 1.0);
  return out;
}

Alternative parse_alternative(const std::string& s, const std::string& source) {
  if (s == "two-sided") return Alternative::kTwoSided;
  if (s == "less") return Alternative::kLess;
  if (s == "greater") return Alternative::kGreater;
  throw InputError(source, "", "'" + s + "' is not one of two-sided, less, greater");
}

MwuMethod parse_mwu_method(const std::string& s, const std::string& source) {
  if (s == "auto") return MwuMethod::kAuto;
  if (s == "exact") return MwuMethod::kExact;
  if (s == "asymptotic") return MwuMethod::kAsymptotic;
  throw InputError(source, "", "'" + s + "' is not one of auto, exact, asymptotic");
}

const char* to_string(Alternative a) {
  switch (a) {
    case Alternative::kTwoSided: return "two-sided";
    case Alternative::kLess: return "less";
    case Alternative::kGreater: return "greater";
  }
  return "?";
}

const char* to_string(MwuMethod m) {
  switch (m) {
    case MwuMethod::kAuto: return "auto";
    case MwuMethod::kExact: return "exact";
    case MwuMethod::kAsymptotic: return "asymptotic";
  }
  return "?";
}

}  // namespace tarsus
