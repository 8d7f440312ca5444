#include "tarsus/genome/genome.hpp"

#include <cmath>

#include "tarsus/core/error.hpp"

namespace tarsus {

bool Spline::operator==(const Spline& o) const {
  return thickness == o.thickness && curve.control_points() == o.curve.control_points();
}

void validate(const Genome& g, const GenomeLimits& lim, const std::string& source) {
  const int n = static_cast<int>(g.splines.size());
  if (n < lim.min_splines || n > lim.max_splines) {
    throw InputError(source, "splines",
                     "has " + std::to_string(n) + " splines, allowed " +
                         std::to_string(lim.min_splines) + " to " + std::to_string(lim.max_splines));
  }
  static const char* kAxis[3] = {"x", "y", "z"};
  for (int s = 0; s < n; ++s) {
    const Spline& sp = g.splines[s];
    const std::string base = "splines[" + std::to_string(s) + "]";
    if (sp.thickness < lim.min_thickness || sp.thickness > lim.max_thickness) {
      throw InputError(source, base + ".thickness",
                       "value " + std::to_string(sp.thickness) + " out of range [" +
                           std::to_string(lim.min_thickness) + ", " +
                           std::to_string(lim.max_thickness) + "] voxels");
    }
    const auto& pts = sp.curve.control_points();
    const int m = static_cast<int>(pts.size());
    if (m < lim.min_control_points || m > lim.max_control_points) {
      throw InputError(source, base + ".control_points",
                       "has " + std::to_string(m) + " points, allowed " +
                           std::to_string(lim.min_control_points) + " to " +
                           std::to_string(lim.max_control_points));
    }
    for (int p = 0; p < m; ++p)
      for (int a = 0; a < 3; ++a) {
        const double v = pts[p][a];
        const double hi = lim.coordinate_max(a);
        if (!std::isfinite(v) || v < 0.0 || v > hi) {
          throw InputError(source,
                           base + ".control_points[" + std::to_string(p) + "][" +
                               std::to_string(a) + "]",
                           std::string(kAxis[a]) + " = " + format_number(v) + " out of range [0, " +
                               format_number(hi) + "] voxels");
        }
      }
  }
}

Spline random_spline(Rng& rng, const GenomeLimits& lim) {
  Spline s;
  s.thickness = static_cast<int>(rng.uniform_int(lim.min_thickness, lim.max_thickness));
  const int m = static_cast<int>(rng.uniform_int(lim.min_control_points, lim.max_control_points));
  std::vector<Vec3> pts(static_cast<std::size_t>(m));
  for (auto& p : pts) {
    // Fixed draw order x, y, z keeps genomes reproducible across compilers.
    const double x = rng.uniform(0.0, lim.x_max);
    const double y = rng.uniform(0.0, lim.y_max);
    const double z = rng.uniform(0.0, lim.z_max);
    p = Vec3(x, y, z);
  }
  s.curve = Bezier(std::move(pts));
  return s;
}

Genome random_genome(Rng& rng, const GenomeLimits& lim) {
  Genome g;
  const int n = static_cast<int>(rng.uniform_int(lim.min_splines, lim.max_splines));
  g.splines.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) g.splines.push_back(random_spline(rng, lim));
  return g;
}

}  // namespace tarsus
