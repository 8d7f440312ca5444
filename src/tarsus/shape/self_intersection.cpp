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

}  // namespace

bool triangles_cross(const std::array<int, 3>& ta, const std::array<Vec3, 3>& pa,
                     const std::array<int, 3>& tb, const std::array<Vec3, 3>& pb) {
  int shared = 0, sa = -1, sb = -1;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (ta[i] == tb[j]) {
        ++shared;
        sa = i;
        sb = j;
      }
  if (shared >= 2) return false;
  if (shared == 1) {
    // Only the edges opposite the shared vertex.
    return segment_hits_triangle(pa[(sa + 1) % 3], pa[(sa + 2) % 3], pb[0], pb[1], pb[2]) ||
           segment_hits_triangle(pb[(sb + 1) % 3], pb[(sb + 2) % 3], pa[0], pa[1], pa[2]);
  }
  for (int e = 0; e < 3; ++e)
    if (segment_hits_triangle(pa[e], pa[(e + 1) % 3], pb[0], pb[1], pb[2]) ||
        segment_hits_triangle(pb[e], pb[(e + 1) % 3], pa[0], pa[1], pa[2]))
      return true;
  return false;
}

std::optional<std::pair<int, int>> find_self_intersection(const TriangleMesh& mesh) {
  const auto pairs = find_self_intersections(mesh, 1);
  if (pairs.empty()) return std::nullopt;
  return pairs.front();
}

std::vector<std::pair<int, int>> find_self_intersections(const TriangleMesh& mesh,
                                                         std::size_t max_pairs) {
  std::vector<std::pair<int, int>> found;
  const std::size_t nt = mesh.triangles.size();
  if (nt < 2 || max_pairs == 0) return found;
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
  for (int a = 0; a < 3; ++a)
    n[static_cast<std::size_t>(a)] = std::max(1, static_cast<int>(std::ceil(ext[a] / cell)));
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
    const int cy =
        static_cast<int>((c / static_cast<std::size_t>(n[0])) % static_cast<std::size_t>(n[1]));
    const int cz = static_cast<int>(c / (static_cast<std::size_t>(n[0]) * n[1]));
    for (std::size_t p = 0; p < list.size(); ++p) {
      for (std::size_t q = p + 1; q < list.size(); ++q) {
        const auto ia = static_cast<std::size_t>(list[p]), ib = static_cast<std::size_t>(list[q]);
        // Boxes must overlap; test the pair only in the first cell the boxes share.
        if ((tlo[ia].array() > thi[ib].array()).any() || (tlo[ib].array() > thi[ia].array()).any())
          continue;
        const auto &ra = range[ia], &rb = range[ib];
        if (std::max(ra[0], rb[0]) != cx || std::max(ra[1], rb[1]) != cy ||
            std::max(ra[2], rb[2]) != cz)
          continue;
        const auto &ta = mesh.triangles[ia], &tb = mesh.triangles[ib];
        auto corners = [&](const std::array<int, 3>& t) {
          return std::array<Vec3, 3>{mesh.vertices[static_cast<std::size_t>(t[0])],
                                     mesh.vertices[static_cast<std::size_t>(t[1])],
                                     mesh.vertices[static_cast<std::size_t>(t[2])]};
        };
        if (triangles_cross(ta, corners(ta), tb, corners(tb))) {
          found.emplace_back(list[p], list[q]);
          if (found.size() >= max_pairs) return found;
        }
      }
    }
  }
  return found;
}

}  // namespace tarsus
