#include "tarsus/shape/voxelize.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tarsus {

namespace {

int sample_count(const Bezier& b, double spacing) {
  // |B(t + Δt) − B(t)| ≤ speed_bound · Δt (mean-value bound on the hodograph).
  const double n = std::ceil(b.speed_bound() / spacing);
  return std::max(1, static_cast<int>(std::min(n, 2e4)));
}

double sq_dist_point_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (p - (a + t * ab)).squaredNorm();
}

// Marks voxels whose centre lies within r of segment [a, b].
void stamp_capsule(VoxelGrid& g, const Vec3& a, const Vec3& b, double r) {
  const double r2 = r * r;
  const Vec3 lo = a.cwiseMin(b).array() - r;
  const Vec3 hi = a.cwiseMax(b).array() + r;
  // Centres c = idx + 0.5 within [lo, hi] → idx in [ceil(lo − 0.5), floor(hi − 0.5)].
  const int i0 = std::max(0, static_cast<int>(std::ceil(lo.x() - 0.5)));
  const int j0 = std::max(0, static_cast<int>(std::ceil(lo.y() - 0.5)));
  const int k0 = std::max(0, static_cast<int>(std::ceil(lo.z() - 0.5)));
  const int i1 = std::min(g.nx() - 1, static_cast<int>(std::floor(hi.x() - 0.5)));
  const int j1 = std::min(g.ny() - 1, static_cast<int>(std::floor(hi.y() - 0.5)));
  const int k1 = std::min(g.nz() - 1, static_cast<int>(std::floor(hi.z() - 0.5)));
  for (int j = j0; j <= j1; ++j)
    for (int k = k0; k <= k1; ++k)
      for (int i = i0; i <= i1; ++i) {
        if (g.at(i, j, k)) continue;
        const Vec3 c(i + 0.5, j + 0.5, k + 0.5);
        if (sq_dist_point_segment(c, a, b) <= r2) g.set(i, j, k, true);
      }
}

}  // namespace

double tube_radius_voxels(int thickness) {
  return 0.5 * std::sqrt(3.0) + 0.5 * (thickness - 1);
}

std::vector<Bezier> scaled_curves(const Genome& g, const VoxelizeOptions& opt) {
  // Extent of the sampled curves in y (samples < spacing apart on the unscaled curve; the
  // scaled samples below are re-normalised exactly, so only their spacing matters).
  double y_lo = std::numeric_limits<double>::infinity();
  double y_hi = -y_lo;
  for (const Spline& s : g.splines) {
    const int n = sample_count(s.curve, 0.25 * opt.max_sample_spacing);
    for (int q = 0; q <= n; ++q) {
      const double y = s.curve.evaluate(static_cast<double>(q) / n).y();
      y_lo = std::min(y_lo, y);
      y_hi = std::max(y_hi, y);
    }
  }
  std::vector<Bezier> out;
  out.reserve(g.splines.size());
  if (g.splines.empty()) return out;
  const double extent = y_hi - y_lo;
  const double scale = extent > kMinYExtent ? opt.ny / extent : 1.0;
  for (const Spline& s : g.splines) {
    std::vector<Vec3> pts = s.curve.control_points();
    for (Vec3& p : pts) p.y() = (p.y() - y_lo) * scale;
    out.emplace_back(std::move(pts));
  }
  return out;
}

VoxelGrid voxelize_raw(const Genome& g, const VoxelizeOptions& opt) {
  VoxelGrid grid(opt.nx, opt.ny, opt.nz, opt.voxel_size_m);
  const std::vector<Bezier> curves = scaled_curves(g, opt);
  std::vector<std::vector<Vec3>> polylines(curves.size());
  double y_lo = std::numeric_limits<double>::infinity();
  double y_hi = -y_lo;
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const int n = sample_count(curves[c], opt.max_sample_spacing);
    auto& pl = polylines[c];
    pl.resize(static_cast<std::size_t>(n) + 1);
    for (int q = 0; q <= n; ++q) {
      pl[q] = curves[c].evaluate(static_cast<double>(q) / n);
      y_lo = std::min(y_lo, pl[q].y());
      y_hi = std::max(y_hi, pl[q].y());
    }
  }
  // The polylines' own extent is mapped exactly onto [0, ny] (it differs from the first
  // pass by at most the sampling error, so spacing grows by a negligible factor).
  const double extent = y_hi - y_lo;
  const bool stretch = extent > kMinYExtent;
  const double scale = stretch ? opt.ny / extent : 1.0;
  for (std::size_t c = 0; c < curves.size(); ++c) {
    auto& pl = polylines[c];
    for (Vec3& p : pl) p.y() = stretch ? (p.y() - y_lo) * scale : std::max(0.0, p.y());
    const double r = tube_radius_voxels(g.splines[c].thickness);
    if (pl.size() == 1) pl.push_back(pl[0]);
    for (std::size_t q = 0; q + 1 < pl.size(); ++q) stamp_capsule(grid, pl[q], pl[q + 1], r);
  }
  return grid;
}

VoxelizeResult voxelize(const Genome& g, const VoxelizeOptions& opt) {
  VoxelizeResult res;
  const VoxelGrid raw = voxelize_raw(g, opt);
  res.raw = analyze_connectivity(raw);
  res.raw_voxels = raw.count();
  res.grid = keep_top_connected(raw);
  res.dropped_voxels = res.raw_voxels - res.grid.count();
  res.top_connected_to_bottom = spans_top_to_bottom(res.grid);
  return res;
}

}  // namespace tarsus
