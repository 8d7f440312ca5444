#pragma once
// Analytic environments for tests only (never registered as real environments).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "tarsus/env/environment.hpp"
#include "tarsus/shape/mesh.hpp"

namespace tarsus::testenv {

// No material anywhere: the wrench is always zero.
class NoContact final : public Environment {
 public:
  std::string name() const override { return "test-no-contact"; }
  void set_body(const TriangleMesh&) override {}
  void reset() override { steps = 0; }
  StepStatus step(const BodyState&, double, Wrench& w) override {
    ++steps;
    w = Wrench{};
    return {};
  }
  int steps = 0;
};

// A penalty "spring floor" at z = floor_z: every body vertex below it is pushed up by
// k·depth − c·v_z (clamped ≥ 0), split equally over the vertices (lumped).
class SpringFloor final : public Environment {
 public:
  SpringFloor(double floor_z, double k_n_per_m, double c_ns_per_m)
      : floor_z_(floor_z), k_(k_n_per_m), c_(c_ns_per_m) {}
  std::string name() const override { return "test-spring-floor"; }
  void set_body(const TriangleMesh& mesh) override { mesh_ = mesh; }
  void reset() override {}
  StepStatus step(const BodyState& s, double, Wrench& w) override {
    w = Wrench{};
    const double per_vertex = 1.0 / static_cast<double>(std::max<std::size_t>(1, mesh_.vertices.size()));
    for (const Vec3& v : mesh_.vertices) {
      const Vec3 r = s.pose.linear() * v;
      const Vec3 x = s.pose.translation() + r;
      const double depth = floor_z_ - x.z();
      if (depth <= 0.0) continue;
      const Vec3 vel = s.linear_velocity_mps + s.angular_velocity_radps.cross(r);
      const double fz = std::max(0.0, per_vertex * (k_ * depth - c_ * vel.z()));
      const Vec3 f(0.0, 0.0, fz);
      w.force_n += f;
      w.torque_nm += r.cross(f);
    }
    return {};
  }

 private:
  double floor_z_, k_, c_;
  TriangleMesh mesh_;
};

// A constant upward force on the body's lowest vertex whenever it is below z = 0 (a
// heavy, stiffness-free load).
class ConstantLoad final : public Environment {
 public:
  explicit ConstantLoad(double force_n) : force_(force_n) {}
  std::string name() const override { return "test-constant-load"; }
  void set_body(const TriangleMesh& mesh) override { mesh_ = mesh; }
  void reset() override {}
  StepStatus step(const BodyState& s, double, Wrench& w) override {
    w = Wrench{};
    double zmin = std::numeric_limits<double>::infinity();
    Vec3 lowest = Vec3::Zero();
    for (const Vec3& v : mesh_.vertices) {
      const Vec3 r = s.pose.linear() * v;
      if (s.pose.translation().z() + r.z() < zmin) {
        zmin = s.pose.translation().z() + r.z();
        lowest = r;
      }
    }
    if (zmin < 0.0) {
      w.force_n = Vec3(0.0, 0.0, force_);
      w.torque_nm = lowest.cross(w.force_n);
    }
    return {};
  }

 private:
  double force_;
  TriangleMesh mesh_;
};

// Fails at a given step, either with a status or with a NaN wrench.
class Failing final : public Environment {
 public:
  Failing(int fail_at, bool nan) : fail_at_(fail_at), nan_(nan) {}
  std::string name() const override { return "test-failing"; }
  void set_body(const TriangleMesh&) override {}
  void reset() override { n_ = 0; }
  StepStatus step(const BodyState&, double, Wrench& w) override {
    w = Wrench{};
    if (n_++ < fail_at_) return {};
    if (nan_) {
      w.force_n.x() = std::numeric_limits<double>::quiet_NaN();
      return {};
    }
    return {false, "particle blow-up"};
  }

 private:
  int fail_at_, n_ = 0;
  bool nan_;
};

// An axis-aligned box [lo, hi] (grid frame) as a closed, outward triangle mesh.
inline void add_box(TriangleMesh& m, const Vec3& lo, const Vec3& hi) {
  const int b = static_cast<int>(m.vertices.size());
  for (int i = 0; i < 8; ++i) {
    m.vertices.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                            (i & 4) ? hi.z() : lo.z());
  }
  const int q[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                       {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& f : q) {
    m.triangles.push_back({b + f[0], b + f[1], b + f[2]});
    m.triangles.push_back({b + f[0], b + f[2], b + f[3]});
  }
}

// A centred rod of square section `width_m`, the full 0.16 m length, optionally with a
// flat foot plate (foot_m square, 10 mm thick) at its bottom.
inline TriangleMesh rod_leg(double width_m, double foot_m = 0.0) {
  TriangleMesh m;
  const double c = 0.04, h = 0.5 * width_m;
  const double rod_end = foot_m > 0.0 ? 0.150 : 0.160;
  add_box(m, Vec3(c - h, 0.0, c - h), Vec3(c + h, rod_end, c + h));
  if (foot_m > 0.0) {
    const double f = 0.5 * foot_m;
    add_box(m, Vec3(c - f, 0.150, c - f), Vec3(c + f, 0.160, c + f));
  }
  return m;
}

}  // namespace tarsus::testenv
