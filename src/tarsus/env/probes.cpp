#include "tarsus/env/probes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tarsus::probes {

TriangleMesh make_box_mesh(const Vec3& h) {
  TriangleMesh m;
  for (int k = 0; k < 8; ++k)
    m.vertices.emplace_back((k & 1) ? h.x() : -h.x(), (k & 2) ? h.y() : -h.y(),
                            (k & 4) ? h.z() : -h.z());
  // Two triangles per face, CCW seen from outside.
  m.triangles = {{0, 2, 3}, {0, 3, 1},   // z−
                 {4, 5, 7}, {4, 7, 6},   // z+
                 {0, 1, 5}, {0, 5, 4},   // y−
                 {2, 6, 7}, {2, 7, 3},   // y+
                 {0, 4, 6}, {0, 6, 2},   // x−
                 {1, 3, 7}, {1, 7, 5}};  // x+
  return m;
}

namespace {
double load_at(const std::vector<LoadKnot>& k, double t) {
  if (t <= k.front().t_s) return k.front().load_n;
  for (std::size_t i = 1; i < k.size(); ++i)
    if (t <= k[i].t_s) {
      const double a = (t - k[i - 1].t_s) / (k[i].t_s - k[i - 1].t_s);
      return k[i - 1].load_n + a * (k[i].load_n - k[i - 1].load_n);
    }
  return k.back().load_n;
}
}  // namespace

std::vector<PlateSample> plate_load_path(Environment& env, double side_m,
                                         const std::vector<LoadKnot>& knots,
                                         const PlateSinkageOptions& o) {
  if (knots.empty()) return {};
  const double half_t = 0.5 * o.thickness_m;
  env.set_body(make_box_mesh(Vec3(0.5 * side_m, 0.5 * side_m, half_t)));
  double z = 0.0;  // lower face height
  double z_prev = z, f_prev = 0.0;
  bool had_contact = false;
  // Relaxed Newton on the load balance. k_est: last secant stiffness measured in contact.
  // On a reversal of the motion the material is assumed to respond elastically (stiffer):
  // k_est jumps to the largest stiffness measured while unloading (k_elastic), or to a
  // conservative 1e8 N/m before one was measured, so a reloading plate never overshoots
  // its previous yield point.
  double k_est = 1e3;
  double k_elastic = 0.0;
  int last_dir = 0;  // −1 down, +1 up
  const double omega = 0.5;
  std::vector<PlateSample> out;
  std::size_t next = 0;
  const double t_end = knots.back().t_s;
  const long n_steps = std::lround(t_end / o.dt_s);
  BodyState state;
  Wrench w;
  for (long s = 0; s <= n_steps; ++s) {
    const double t = s * o.dt_s;
    state.pose = Eigen::Isometry3d::Identity();
    state.pose.translation() = Vec3(o.x_m, o.y_m, z + half_t);
    // Quasi-static: the plate is reported at rest, so rate terms (SCM damping R·v) vanish
    // and the secant stiffness below measures the static response only.
    state.linear_velocity_mps = Vec3::Zero();
    const StepStatus st = env.step(state, o.dt_s, w);
    if (!st.ok) throw std::runtime_error("plate probe: " + st.reason);
    const double f = w.force_n.z();
    const bool contact = f > 0.0;
    if (contact && had_contact && std::abs(z - z_prev) > 1e-12) {
      const double k_meas = (f - f_prev) / (z_prev - z);
      if (k_meas > 0.0) {
        k_est = k_meas;
        if (z > z_prev) k_elastic = std::max(k_elastic, k_meas);
      }
    }
    had_contact = contact;
    while (next < knots.size() && t + 0.5 * o.dt_s >= knots[next].t_s) {
      out.push_back({t, knots[next].load_n, -z, f});
      ++next;
    }
    const double err = load_at(knots, t + o.dt_s) - f;  // > 0: push further down
    const int dir = err > 0.0 ? -1 : (err < 0.0 ? 1 : last_dir);
    if (contact && last_dir != 0 && dir != last_dir)
      k_est = std::max(k_est, k_elastic > 0.0 ? k_elastic : 1e8);
    last_dir = dir;
    const double dz = std::clamp(omega * err / k_est, -o.max_step_m, o.max_step_m);
    z_prev = z;
    f_prev = f;
    z -= dz;
  }
  while (next < knots.size()) out.push_back({t_end, knots[next++].load_n, -z_prev, f_prev});
  return out;
}

PlateSample plate_sinkage(Environment& env, double side_m, double load_n,
                          const PlateSinkageOptions& o) {
  const std::vector<LoadKnot> k = {{0.0, 0.0}, {o.ramp_s, load_n}, {o.ramp_s + o.hold_s, load_n}};
  return plate_load_path(env, side_m, k, o).back();
}

PlateDragResult plate_drag(Environment& env, const PlateDragOptions& o) {
  const Vec3 h(0.5 * o.thickness_m, 0.5 * o.width_m, 0.5 * o.height_m);
  env.set_body(make_box_mesh(h));
  const double x_start = -0.5 * o.distance_m;
  const double z_start = 0.002;  // lower edge 2 mm above the surface
  const double t_insert = (z_start + o.depth_m) / o.insert_speed_mps;
  const double t_drag = o.distance_m / o.speed_mps;
  const long n_insert = std::lround(t_insert / o.dt_s);
  const long n_drag = std::lround(t_drag / o.dt_s);
  PlateDragResult r;
  BodyState st;
  Wrench w;
  long n_window = 0;
  for (long s = 0; s < n_insert + n_drag; ++s) {
    const double t = (s + 1) * o.dt_s;
    double x = x_start, z = z_start;
    Vec3 v = Vec3::Zero();
    if (s < n_insert) {
      z = z_start - o.insert_speed_mps * t;
      v.z() = -o.insert_speed_mps;
    } else {
      z = -o.depth_m;
      x = x_start + o.speed_mps * (t - n_insert * o.dt_s);
      v.x() = o.speed_mps;
    }
    st.pose = Eigen::Isometry3d::Identity();
    st.pose.translation() = Vec3(x, o.offset_y_m, z + h.z());
    st.linear_velocity_mps = v;
    const StepStatus ok = env.step(st, o.dt_s, w);
    if (!ok.ok) throw std::runtime_error("plate drag probe: " + ok.reason);
    if (s >= n_insert + n_drag / 2) {
      r.mean_drag_n += -w.force_n.x();
      r.mean_lift_n += w.force_n.z();
      r.peak_drag_n = std::max(r.peak_drag_n, -w.force_n.x());
      ++n_window;
    }
    ++r.steps;
  }
  if (n_window > 0) {
    r.mean_drag_n /= static_cast<double>(n_window);
    r.mean_lift_n /= static_cast<double>(n_window);
  }
  return r;
}

}  // namespace tarsus::probes
