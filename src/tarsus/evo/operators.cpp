#include "tarsus/evo/operators.hpp"

#include <algorithm>

namespace tarsus::evo {

namespace {
std::size_t pick(Rng& rng, std::size_t n) {
  return static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(n) - 1));
}
}  // namespace

CrossoverResult two_point_crossover(const Genome& a, const Genome& b, Rng& rng) {
  const auto n_short = static_cast<std::int64_t>(std::min(a.splines.size(), b.splines.size()));
  int p = static_cast<int>(rng.uniform_int(0, n_short));
  int q = static_cast<int>(rng.uniform_int(0, n_short));
  if (p > q) std::swap(p, q);
  CrossoverResult r{a, b, p, q};
  for (int i = p; i < q; ++i) {
    r.first.splines[static_cast<std::size_t>(i)] = b.splines[static_cast<std::size_t>(i)];
    r.second.splines[static_cast<std::size_t>(i)] = a.splines[static_cast<std::size_t>(i)];
  }
  return r;
}

int mutate_coordinates(Genome& g, double sigma_fraction, double probability,
                       const GenomeLimits& limits, Rng& rng) {
  int changed = 0;
  for (auto& s : g.splines)
    for (auto& p : s.curve.control_points())
      for (int axis = 0; axis < 3; ++axis) {
        // Draw order per coordinate: the Bernoulli test (skipped when p = 1), then the
        // deviate, so the stream layout is fixed for a given genome shape.
        if (probability < 1.0 && !rng.bernoulli(probability)) continue;
        const double range = limits.coordinate_max(axis);
        const double v = p[axis] + rng.normal(0.0, sigma_fraction * range);
        p[axis] = std::clamp(v, 0.0, range);
        ++changed;
      }
  return changed;
}

std::string mutate_thickness(Genome& g, const GenomeLimits& limits, Rng& rng) {
  if (g.splines.empty()) return "thickness:noop";
  Spline& s = g.splines[pick(rng, g.splines.size())];
  s.thickness = static_cast<int>(rng.uniform_int(limits.min_thickness, limits.max_thickness));
  return "thickness";
}

std::string mutate_control_point(Genome& g, const GenomeLimits& limits, Rng& rng) {
  if (g.splines.empty()) return "point:noop";
  auto& pts = g.splines[pick(rng, g.splines.size())].curve.control_points();
  const bool add = rng.bernoulli(0.5);
  const int m = static_cast<int>(pts.size());
  if (add) {
    if (m >= limits.max_control_points) return "point+:noop";
    const auto at = static_cast<std::ptrdiff_t>(rng.uniform_int(0, m));
    const double x = rng.uniform(0.0, limits.x_max);
    const double y = rng.uniform(0.0, limits.y_max);
    const double z = rng.uniform(0.0, limits.z_max);
    pts.insert(pts.begin() + at, Vec3(x, y, z));
    return "point+";
  }
  if (m <= limits.min_control_points) return "point-:noop";
  pts.erase(pts.begin() + static_cast<std::ptrdiff_t>(pick(rng, pts.size())));
  return "point-";
}

std::string mutate_spline_count(Genome& g, const GenomeLimits& limits, Rng& rng) {
  const bool add = rng.bernoulli(0.5);
  const int n = static_cast<int>(g.splines.size());
  if (add) {
    if (n >= limits.max_splines) return "spline+:noop";
    const auto at = static_cast<std::ptrdiff_t>(rng.uniform_int(0, n));
    g.splines.insert(g.splines.begin() + at, random_spline(rng, limits));
    return "spline+";
  }
  if (n <= limits.min_splines) return "spline-:noop";
  g.splines.erase(g.splines.begin() + static_cast<std::ptrdiff_t>(pick(rng, g.splines.size())));
  return "spline-";
}

bool enforce_spline_count(Genome& g, const GenomeLimits& limits, Rng& rng) {
  bool changed = false;
  while (static_cast<int>(g.splines.size()) > limits.max_splines) {
    g.splines.pop_back();
    changed = true;
  }
  while (static_cast<int>(g.splines.size()) < limits.min_splines) {
    g.splines.push_back(random_spline(rng, limits));
    changed = true;
  }
  return changed;
}

}  // namespace tarsus::evo
