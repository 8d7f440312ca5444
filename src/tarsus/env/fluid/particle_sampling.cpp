#include "tarsus/env/fluid/particle_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace tarsus::fluid {

std::vector<Vec3> fill_block(const Vec3& lo, const Vec3& hi, double s) {
  std::vector<Vec3> out;
  const Vec3 ext = hi - lo;
  const int nx = static_cast<int>(std::floor(ext.x() / s + 1e-9));
  const int ny = static_cast<int>(std::floor(ext.y() / s + 1e-9));
  const int nz = static_cast<int>(std::floor(ext.z() / s + 1e-9));
  if (nx <= 0 || ny <= 0 || nz <= 0) return out;
  out.reserve(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny) *
              static_cast<std::size_t>(nz));
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        out.emplace_back(lo.x() + s * (0.5 + i), lo.y() + s * (0.5 + j), lo.z() + s * (0.5 + k));
  return out;
}

std::vector<Vec3> sample_box_surface(const Vec3& lo, const Vec3& hi, double s, bool open_top) {
  const Vec3 ext = hi - lo;
  // A dimension thinner than half a spacing collapses to one layer (a plate is one sheet).
  const int nx = static_cast<int>(std::lround(ext.x() / s));
  const int ny = static_cast<int>(std::lround(ext.y() / s));
  const int nz = static_cast<int>(std::lround(ext.z() / s));
  auto coord = [](double a, double e, int i, int n) { return n == 0 ? a + 0.5 * e : a + e * i / n; };
  std::vector<Vec3> out;
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const bool side = nx == 0 || ny == 0 || i == 0 || i == nx || j == 0 || j == ny;
        const bool on = side || nz == 0 || k == 0 || (k == nz && !open_top);
        if (!on) continue;
        out.emplace_back(coord(lo.x(), ext.x(), i, nx), coord(lo.y(), ext.y(), j, ny),
                         coord(lo.z(), ext.z(), k, nz));
      }
  return out;
}

std::vector<Vec3> sample_mesh_surface(const TriangleMesh& mesh, double s, double offset_m) {
  std::vector<Vec3> cand;
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Vec3& b = mesh.vertices[static_cast<std::size_t>(t[1])];
    const Vec3& c = mesh.vertices[static_cast<std::size_t>(t[2])];
    Vec3 nrm = (b - a).cross(c - a);
    const double len = nrm.norm();
    if (len <= 0.0) continue;
    nrm /= len;
    const double emax = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int m = std::max(1, static_cast<int>(std::ceil(2.0 * emax / s)));  // lattice at ~s/2
    for (int i = 0; i <= m; ++i)
      for (int j = 0; j <= m - i; ++j) {
        const double u = static_cast<double>(i) / m, v = static_cast<double>(j) / m;
        cand.push_back(a + u * (b - a) + v * (c - a) - offset_m * nrm);
      }
  }
  // Greedy thinning on a hash grid of cell 0.75·s: keep a candidate if none kept is closer.
  const double rmin = 0.75 * s, r2 = rmin * rmin;
  auto key = [rmin](const Vec3& p, int dx, int dy, int dz) {
    const auto ix = static_cast<std::int64_t>(std::floor(p.x() / rmin)) + dx;
    const auto iy = static_cast<std::int64_t>(std::floor(p.y() / rmin)) + dy;
    const auto iz = static_cast<std::int64_t>(std::floor(p.z() / rmin)) + dz;
    return (ix * 73856093) ^ (iy * 19349663) ^ (iz * 83492791);
  };
  std::unordered_multimap<std::int64_t, std::size_t> grid;
  std::vector<Vec3> out;
  for (const Vec3& p : cand) {
    bool close = false;
    for (int dz = -1; dz <= 1 && !close; ++dz)
      for (int dy = -1; dy <= 1 && !close; ++dy)
        for (int dx = -1; dx <= 1 && !close; ++dx) {
          auto range = grid.equal_range(key(p, dx, dy, dz));
          for (auto it = range.first; it != range.second; ++it)
            if ((out[it->second] - p).squaredNorm() < r2) {
              close = true;
              break;
            }
        }
    if (close) continue;
    grid.emplace(key(p, 0, 0, 0), out.size());
    out.push_back(p);
  }
  return out;
}

}  // namespace tarsus::fluid
