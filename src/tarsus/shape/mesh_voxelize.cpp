#include "tarsus/shape/mesh_voxelize.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace tarsus {

VoxelGrid voxelize_mesh(const TriangleMesh& mesh, const VoxelizeOptions& opt) {
  VoxelGrid grid(opt.nx, opt.ny, opt.nz, opt.voxel_size_m);
  const double h = opt.voxel_size_m;
  // Irrational-looking offsets keep the rays off edges and vertices at round coordinates.
  const double ex = 1.1e-9 * 1.41421356, ez = 1.7e-9 * 1.7320508;

  // Bin triangles by the columns their (x, z) bounding box covers.
  std::vector<std::vector<int>> columns(static_cast<std::size_t>(opt.nx) * opt.nz);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    double x_lo = 1e300, x_hi = -1e300, z_lo = 1e300, z_hi = -1e300;
    for (int v : mesh.triangles[t]) {
      const Vec3& p = mesh.vertices[static_cast<std::size_t>(v)];
      x_lo = std::min(x_lo, p.x());
      x_hi = std::max(x_hi, p.x());
      z_lo = std::min(z_lo, p.z());
      z_hi = std::max(z_hi, p.z());
    }
    // Column i covers centre x = (i + ½)·h; take every i whose centre is in [x_lo, x_hi].
    const int i0 = std::max(0, static_cast<int>(std::ceil(x_lo / h - 0.5)) - 1);
    const int i1 = std::min(opt.nx - 1, static_cast<int>(std::floor(x_hi / h - 0.5)) + 1);
    const int k0 = std::max(0, static_cast<int>(std::ceil(z_lo / h - 0.5)) - 1);
    const int k1 = std::min(opt.nz - 1, static_cast<int>(std::floor(z_hi / h - 0.5)) + 1);
    for (int k = k0; k <= k1; ++k)
      for (int i = i0; i <= i1; ++i)
        columns[static_cast<std::size_t>(k) * opt.nx + i].push_back(static_cast<int>(t));
  }

  std::vector<std::pair<double, int>> hits;  // (y of the crossing, winding step)
  for (int k = 0; k < opt.nz; ++k) {
    for (int i = 0; i < opt.nx; ++i) {
      const double px = (i + 0.5) * h + ex, pz = (k + 0.5) * h + ez;
      hits.clear();
      for (int t : columns[static_cast<std::size_t>(k) * opt.nx + i]) {
        const auto& tri = mesh.triangles[static_cast<std::size_t>(t)];
        const Vec3& a = mesh.vertices[static_cast<std::size_t>(tri[0])];
        const Vec3& b = mesh.vertices[static_cast<std::size_t>(tri[1])];
        const Vec3& c = mesh.vertices[static_cast<std::size_t>(tri[2])];
        // 2-D edge functions in the (x, z) plane; o = twice the signed projected area,
        // o = −n_y of the (unnormalised) face normal (b − a) × (c − a).
        const double o = (b.x() - a.x()) * (c.z() - a.z()) - (b.z() - a.z()) * (c.x() - a.x());
        if (o == 0.0) continue;  // parallel to the ray
        const double e0 = (c.x() - b.x()) * (pz - b.z()) - (c.z() - b.z()) * (px - b.x());
        const double e1 = (a.x() - c.x()) * (pz - c.z()) - (a.z() - c.z()) * (px - c.x());
        const double e2 = (b.x() - a.x()) * (pz - a.z()) - (b.z() - a.z()) * (px - a.x());
        const bool inside = o > 0.0 ? (e0 > 0.0 && e1 > 0.0 && e2 > 0.0)
                                    : (e0 < 0.0 && e1 < 0.0 && e2 < 0.0);
        if (!inside) continue;
        const double y = (e0 * a.y() + e1 * b.y() + e2 * c.y()) / o;  // barycentric
        hits.emplace_back(y, o > 0.0 ? 1 : -1);  // n_y < 0: the +y ray enters
      }
      if (hits.empty()) continue;
      std::sort(hits.begin(), hits.end());
      std::size_t next = 0;
      int winding = 0;
      for (int j = 0; j < opt.ny; ++j) {
        const double yc = (j + 0.5) * h;
        while (next < hits.size() && hits[next].first < yc) winding += hits[next++].second;
        if (winding != 0) grid.set(i, j, k, true);
      }
    }
  }
  return grid;
}

}  // namespace tarsus
