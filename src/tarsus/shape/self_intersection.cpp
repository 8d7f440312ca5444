#include "tarsus/shape/self_intersection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace tarsus {

namespace {

// Does the open segment (p, q) pass through the interior of triangle (a, b, c)?
// Möller–Trumbore with the segment parameter and barycentrics strictly inside by eps.
bool segment_hits_triangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b,
                           const Vec3& c) {
  constexpr double eps = 1e-9;
  const Vec3 d = q - p;
  const Vec3 e1 = b - a, e2 = c - a;
  const Vec3 s1 = d.cross(e2);
  const double det = s1.dot(e1);
  const double scale = d.norm() * e1.norm() * e2.norm();
  if (std::abs(det) <= eps * scale) return false;  // parallel (or degenerate)
  const double inv = 1.0 / det;
  const Vec3 s = p - a;
  const double u = s.dot(s1) * inv;
  if (u <= eps || u >= 1.0 - eps) return false;
  const Vec3 s2 = s.cross(e1);
  const double v = d.dot(s2) * inv;
  if (v <= eps || u + v >= 1.0 - eps) return false;
  const double t = e2.dot(s2) * inv;
  return t > eps && t < 1.0 - eps;
}

bool triangles_cross(const TriangleMesh& m, const std::array<int, 3>& ta, const std::array<int, 3>& tb) {
  int shared = 0, sa = -1, sb = -1;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (ta[i] == tb[j]) {
        ++shared;
        sa = i;
        sb = j;
      }
  if (shared >= 2) return false;
  auto V = [&](int idx) -> const Vec3& { return m.vertices[static_cast<std::size_t>(idx)]; };
  const Vec3 &a0 = V(ta[0]), &a1 = V(ta[1]), &a2 = V(ta[2]);
  const Vec3 &b0 = V(tb[0]), &b1 = V(tb[1]), &b2 = V(tb[2]);
  if (shared == 1) {
    // Only the edges opposite the shared vertex.
    const Vec3& pa = V(ta[(sa + 1) % 3]);
    const Vec3& qa = V(ta[(sa + 2) % 3]);
    const Vec3& pb = V(tb[(sb + 1) % 3]);
    const Vec3& qb = V(tb[(sb + 2) % 3]);
    return segment_hits_triangle(pa, qa, b0, b1, b2) || segment_hits_triangle(pb, qb, a0, a1, a2);
  }
  return segment_hits_triangle(a0, a1, b0, b1, b2) || segment_hits_triangle(a1, a2, b0, b1, b2) ||
         segment_hits_triangle(a2, a0, b0, b1, b2) || segment_hits_triangle(b0, b1, a0, a1, a2) ||
         segment_hits_triangle(b1, b2, a0, a1, a2) || segment_hits_triangle(b2, b0, a0, a1, a2);
}

}  // namespace

std::optional<std::pair<int, int>> find_self_intersection(const TriangleMesh& mesh) {
  const std::size_t nt = mesh.triangles.size();
  if (nt < 2) return std::nullopt;
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const Vec3& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  std::vector<Vec3> tlo(nt), thi(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    tlo[t] = Vec3::Constant(1e300);
    thi[t] = Vec3::Constant(-1e300);
    for (int v : mesh.triangles[t]) {
      tlo[t] = tlo[t].cwiseMin(mesh.vertices[static_cast<std::size_t>(v)]);
      thi[t] = thi[t].cwiseMax(mesh.vertices[static_cast<std::size_t>(v)]);
    }
  }
  // About one triangle per cell, at most 64 cells per axis.
  const Vec3 ext = (hi - lo).cwiseMax(Vec3::Constant(1e-12));
  const double cell = std::max(std::cbrt(ext.x() * ext.y() * ext.z() / static_cast<double>(nt)),
                               ext.maxCoeff() / 64.0);
  std::array<int, 3> n{};
  for (int a = 0; a < 3; ++a) n[static_cast<std::size_t>(a)] = std::max(1, static_cast<int>(std::ceil(ext[a] / cell)));
  auto cell_of = [&](double x, int a) {
    return std::clamp(static_cast<int>((x - lo[a]) / cell), 0, n[static_cast<std::size_t>(a)] - 1);
  };
  std::vector<std::vector<int>> cells(static_cast<std::size_t>(n[0]) * n[1] * n[2]);
  std::vector<std::array<int, 6>> range(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    auto& r = range[t];
    for (int a = 0; a < 3; ++a) {
      r[static_cast<std::size_t>(a)] = cell_of(tlo[t][a], a);
      r[static_cast<std::size_t>(a + 3)] = cell_of(thi[t][a], a);
    }
    for (int z = r[2]; z <= r[5]; ++z)
      for (int y = r[1]; y <= r[4]; ++y)
        for (int x = r[0]; x <= r[3]; ++x)
          cells[(static_cast<std::size_t>(z) * n[1] + y) * n[0] + x].push_back(static_cast<int>(t));
  }
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const auto& list = cells[c];
    const int cx = static_cast<int>(c % static_cast<std::size_t>(n[0]));
    const int cy = static_cast<int>((c / static_cast<std::size_t>(n[0])) % static_cast<std::size_t>(n[1]));
    const int cz = static_cast<int>(c / (static_cast<std::size_t>(n[0]) * n[1]));
    for (std::size_t p = 0; p < list.size(); ++p) {
      for (std::size_t q = p + 1; q < list.size(); ++q) {
        const auto ia = static_cast<std::size_t>(list[p]), ib = static_cast<std::size_t>(list[q]);
        // Boxes must overlap; test the pair only in the first cell the boxes share.
        if ((tlo[ia].array() > thi[ib].array()).any() || (tlo[ib].array() > thi[ia].array()).any())
          continue;
        const auto &ra = range[ia], &rb = range[ib];
        if (std::max(ra[0], rb[0]) != cx || std::max(ra[1], rb[1]) != cy || std::max(ra[2], rb[2]) != cz)
          continue;
        if (triangles_cross(mesh, mesh.triangles[ia], mesh.triangles[ib]))
          return std::make_pair(list[p], list[q]);
      }
    }
  }
  return std::nullopt;
}

}  // namespace tarsus
