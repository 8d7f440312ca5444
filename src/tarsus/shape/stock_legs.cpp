#include "tarsus/shape/stock_legs.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "tarsus/shape/mass_properties.hpp"

namespace tarsus {

namespace {

constexpr double kMm = 1e-3;

// Reverses every triangle when the mesh encloses negative volume (inward facing).
void orient_outward(TriangleMesh& m) {
  if (mass_properties(m, 1.0).volume_m3 < 0.0)
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
}

double cross2(const std::pair<double, double>& o, const std::pair<double, double>& a,
              const std::pair<double, double>& b) {
  return (a.first - o.first) * (b.second - o.second) - (a.second - o.second) * (b.first - o.first);
}

// Ear clipping of a simple polygon; returns index triples, counter-clockwise in (p.first,
// p.second) when the polygon is.
std::vector<std::array<int, 3>> ear_clip(const std::vector<std::pair<double, double>>& p) {
  std::vector<int> idx(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) idx[i] = static_cast<int>(i);
  double area = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % p.size()];
    area += a.first * b.second - b.first * a.second;
  }
  if (area < 0.0) std::reverse(idx.begin(), idx.end());  // work counter-clockwise
  std::vector<std::array<int, 3>> out;
  while (idx.size() > 3) {
    bool clipped = false;
    for (std::size_t i = 0; i < idx.size() && !clipped; ++i) {
      const int ia = idx[(i + idx.size() - 1) % idx.size()], ib = idx[i], ic = idx[(i + 1) % idx.size()];
      const auto &a = p[static_cast<std::size_t>(ia)], &b = p[static_cast<std::size_t>(ib)],
                 &c = p[static_cast<std::size_t>(ic)];
      if (cross2(a, b, c) <= 0.0) continue;  // reflex or flat
      bool empty = true;
      for (int j : idx) {
        if (j == ia || j == ib || j == ic) continue;
        const auto& q = p[static_cast<std::size_t>(j)];
        if (cross2(a, b, q) >= 0.0 && cross2(b, c, q) >= 0.0 && cross2(c, a, q) >= 0.0) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      out.push_back({ia, ib, ic});
      idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    if (!clipped) throw std::logic_error("ear_clip: polygon is not simple");
  }
  out.push_back({idx[0], idx[1], idx[2]});
  return out;
}

}  // namespace

TriangleMesh lathe_mesh(const std::vector<std::pair<double, double>>& profile, double axis_x,
                        double axis_z, int segments) {
  TriangleMesh m;
  const bool pole = profile.back().first == 0.0;
  const std::size_t rings = pole ? profile.size() - 1 : profile.size();
  for (std::size_t r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const double a = 2.0 * std::numbers::pi * s / segments;
      m.vertices.emplace_back(axis_x + profile[r].first * std::cos(a), profile[r].second,
                              axis_z + profile[r].first * std::sin(a));
    }
  const int top = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(axis_x, profile.front().second, axis_z);
  const int bottom = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(axis_x, profile.back().second, axis_z);
  auto v = [&](std::size_t r, int s) { return static_cast<int>(r) * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) {
    m.triangles.push_back({top, v(0, s), v(0, s + 1)});
    for (std::size_t r = 0; r + 1 < rings; ++r) {
      m.triangles.push_back({v(r, s), v(r + 1, s), v(r + 1, s + 1)});
      m.triangles.push_back({v(r, s), v(r + 1, s + 1), v(r, s + 1)});
    }
    m.triangles.push_back({bottom, v(rings - 1, s + 1), v(rings - 1, s)});
  }
  orient_outward(m);
  return m;
}

TriangleMesh extrude_zy_polygon(const std::vector<std::pair<double, double>>& polygon, double x0,
                                double x1) {
  // Work counter-clockwise in (z, y) so the caps' and walls' windings agree.
  std::vector<std::pair<double, double>> poly = polygon;
  double area = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const auto& a = poly[i];
    const auto& b = poly[(i + 1) % poly.size()];
    area += a.first * b.second - b.first * a.second;
  }
  if (area < 0.0) std::reverse(poly.begin(), poly.end());
  TriangleMesh m;
  const int n = static_cast<int>(poly.size());
  for (const auto& [z, y] : poly) m.vertices.emplace_back(x0, y, z);
  for (const auto& [z, y] : poly) m.vertices.emplace_back(x1, y, z);
  const auto caps = ear_clip(poly);
  for (const auto& t : caps) {
    m.triangles.push_back({t[0], t[2], t[1]});              // x0 cap
    m.triangles.push_back({t[0] + n, t[1] + n, t[2] + n});  // x1 cap
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    m.triangles.push_back({i, j, j + n});
    m.triangles.push_back({i, j + n, i + n});
  }
  orient_outward(m);
  return m;
}

std::vector<StockLeg> stock_legs() {
  std::vector<StockLeg> legs;
  const double c = 40.0 * kMm;  // joint axis x = z = 40 mm

  {  // Ø20 tube to y = 140, Ø25 ball centred at y = 147.5 (meets the tube where r = 10).
    std::vector<std::pair<double, double>> prof = {{10.0 * kMm, 0.0}, {10.0 * kMm, 140.0 * kMm}};
    const double R = 12.5, yc = 147.5;
    const double theta0 = std::acos(-0.6);  // polar angle from the bottom pole at y = 140
    const int n = 16;
    for (int i = 1; i <= n; ++i) {
      const double th = theta0 * (1.0 - static_cast<double>(i) / n);
      prof.emplace_back(i == n ? 0.0 : R * std::sin(th) * kMm, (yc + R * std::cos(th)) * kMm);
    }
    legs.push_back({"cylinder_round_foot",
                    "Ø20 mm round tube ending in a Ø25 mm ball foot (the usual hexapod tibia)",
                    lathe_mesh(prof, c, c, 48)});
  }
  auto zy = [](std::vector<std::pair<double, double>> p) {
    for (auto& [z, y] : p) {
      z *= kMm;
      y *= kMm;
    }
    return p;
  };
  legs.push_back({"square_rod", "20 × 20 mm square bar",
                  extrude_zy_polygon(zy({{30, 0}, {50, 0}, {50, 160}, {30, 160}}), 30 * kMm, 50 * kMm)});
  legs.push_back({"paddle_foot",
                  "10 mm plate: 20 mm stem flaring into a 60 mm × 35 mm blade facing the sweep",
                  extrude_zy_polygon(zy({{30, 0}, {50, 0}, {50, 110}, {70, 125}, {70, 160}, {10, 160},
                                         {10, 125}, {30, 110}}),
                                     35 * kMm, 45 * kMm)});
  legs.push_back({"forked_foot",
                  "10 mm plate: 20 mm stem splitting into two 10 mm prongs 50 mm apart across the sweep",
                  extrude_zy_polygon(zy({{30, 0}, {50, 0}, {50, 100}, {70, 160}, {60, 160}, {40, 120},
                                         {20, 160}, {10, 160}, {30, 100}}),
                                     35 * kMm, 45 * kMm)});
  return legs;
}

}  // namespace tarsus
