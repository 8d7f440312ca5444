#include "tarsus/env/fluid/probes.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "tarsus/env/fluid/dfsph_solver.hpp"
#include "tarsus/env/fluid/particle_sampling.hpp"
#include "tarsus/env/fluid/tank.hpp"

namespace tarsus::fluid {

namespace {

using Clock = std::chrono::steady_clock;

double round_to(double v, double s) { return std::max(s, std::round(v / s) * s); }

bool inside(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  return p.x() > lo.x() && p.y() > lo.y() && p.z() > lo.z() && p.x() < hi.x() &&
         p.y() < hi.y() && p.z() < hi.z();
}

std::vector<Vec3> without(const std::vector<Vec3>& pts, const Vec3& lo, const Vec3& hi) {
  std::vector<Vec3> out;
  out.reserve(pts.size());
  for (const Vec3& p : pts)
    if (!inside(p, lo, hi)) out.push_back(p);
  return out;
}

// Runs the solver for time_s at its stable step (≤ 1 ms); returns the mean body force.
Vec3 run_mean_force(DfsphSolver& s, double time_s) {
  Vec3 j, l;
  s.take_body_impulse(j, l);
  double t = 0.0;
  while (t < time_s - 1e-12) {
    const double dt = std::min({s.stable_dt(), 1e-3, time_s - t});
    s.step(dt);
    t += dt;
  }
  s.take_body_impulse(j, l);
  return time_s > 0 ? Vec3(j / time_s) : Vec3(Vec3::Zero());
}

}  // namespace

SubmergedBoxResult submerged_box(const FluidParams& p, const SubmergedBoxOptions& o) {
  const auto t0 = Clock::now();
  const double d0 = p.spacing_m, rho = p.density_kg_per_m3, g = p.gravity_mps2;
  const double margin = round_to(o.margin_m, d0);
  const double bottom = round_to(std::max(0.5 * o.margin_m, 3 * d0), d0);
  const Vec3 half = 0.5 * o.box_m;
  const Vec3 box_lo(-half.x(), -half.y(), -o.depth_m - o.box_m.z());
  const Vec3 box_hi(half.x(), half.y(), -o.depth_m);
  const Vec3 lo(-half.x() - margin, -half.y() - margin, box_lo.z() - bottom);
  const Vec3 hi(half.x() + margin, half.y() + margin, 0.0);
  DfsphSolver s(p, lo, Vec3(hi.x(), hi.y(), 0.1));
  s.set_fluid(without(fill_block(lo, hi, d0), box_lo, box_hi));
  s.set_static_boundary(container_walls(p, lo, Vec3(hi.x(), hi.y(), 0.05)));
  const double off = p.boundary_offset * d0;
  s.set_body(sample_box_surface(box_lo + Vec3::Constant(off), box_hi - Vec3::Constant(off), d0,
                                false));
  s.set_body_motion(Eigen::Isometry3d::Identity(), Vec3::Zero(), Vec3::Zero());
  relax(s, o.settle_s);
  // Force and per-particle pressure averaged over the window (the particle pressures of
  // one DFSPH step are noisy; their time mean is not).
  std::vector<double> p_mean(s.fluid_count(), 0.0);
  Vec3 j, l;
  s.take_body_impulse(j, l);
  double t = 0.0;
  int steps = 0;
  while (t < o.average_s - 1e-12) {
    const double dt = std::min({s.stable_dt(), 1e-3, o.average_s - t});
    s.step(dt);
    t += dt;
    ++steps;
    for (std::size_t i = 0; i < p_mean.size(); ++i) p_mean[i] += s.pressure_pa(i);
  }
  for (double& v : p_mean) v /= std::max(1, steps);
  s.take_body_impulse(j, l);
  const Vec3 f = j / std::max(t, 1e-12);

  SubmergedBoxResult r;
  r.force_z_n = f.z();
  r.buoyancy_reference_n = rho * g * o.box_m.x() * o.box_m.y() * o.box_m.z();
  r.particles = s.fluid_count();
  // Pressure profile in the water beside the box (2 d0 from box and walls).
  auto in_profile = [&](const Vec3& x) {
    const double ax = std::abs(x.x()), ay = std::abs(x.y());
    return ax > half.x() + 2 * d0 && ax < hi.x() - 2 * d0 && ay < hi.y() - 2 * d0;
  };
  double zmax = lo.z();
  for (std::size_t i = 0; i < s.fluid_count(); ++i)
    if (in_profile(s.position(i))) zmax = std::max(zmax, s.position(i).z());
  double ztop = 0;
  int ntop = 0;
  for (std::size_t i = 0; i < s.fluid_count(); ++i)
    if (in_profile(s.position(i)) && s.position(i).z() > zmax - 0.5 * d0) {
      ztop += s.position(i).z();
      ++ntop;
    }
  r.surface_z_m = (ntop ? ztop / ntop : zmax) + 0.5 * d0;
  const double height = r.surface_z_m - lo.z();
  const int layers = static_cast<int>(std::floor(height / d0));
  for (int k = 2; k < layers - 3; ++k) {  // skip 2 layers under the surface, 3 over the floor
    double ps = 0, zs = 0;
    int n = 0;
    for (std::size_t i = 0; i < s.fluid_count(); ++i) {
      const Vec3 x = s.position(i);
      const double depth = r.surface_z_m - x.z();
      if (in_profile(x) && depth >= k * d0 && depth < (k + 1) * d0) {
        ps += p_mean[i];
        zs += x.z();
        ++n;
      }
    }
    if (n == 0) continue;
    PressureSample ps_out;
    ps_out.depth_m = r.surface_z_m - zs / n;
    ps_out.pressure_pa = ps / n;
    ps_out.reference_pa = rho * g * ps_out.depth_m;
    r.max_pressure_error =
        std::max(r.max_pressure_error,
                 std::abs(ps_out.pressure_pa - ps_out.reference_pa) / (rho * g * height));
    r.profile.push_back(ps_out);
  }
  // Least-squares slope of p over depth: the hydrostatic gradient, free of where exactly
  // the SPH free surface is taken to be (±d0/4).
  double sd = 0, sp = 0, sdd = 0, sdp = 0;
  const double m = static_cast<double>(r.profile.size());
  for (const auto& q : r.profile) {
    sd += q.depth_m;
    sp += q.pressure_pa;
    sdd += q.depth_m * q.depth_m;
    sdp += q.depth_m * q.pressure_pa;
  }
  if (r.profile.size() >= 2)
    r.pressure_gradient_pa_per_m = (m * sdp - sd * sp) / (m * sdd - sd * sd);
  r.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}

DamBreakResult dam_break(const FluidParams& p, const DamBreakOptions& o) {
  const auto t0 = Clock::now();
  const double a = o.column_width_m, d0 = p.spacing_m, g = p.gravity_mps2;
  const double length = o.length_factor * a;
  const Vec3 lo(0, 0, 0);
  const Vec3 hi(length, o.thickness_m, 3.0 * a);
  DfsphSolver s(p, lo, Vec3(length, o.thickness_m, 4.0 * a));
  s.set_fluid(fill_block(lo, Vec3(a, o.thickness_m, 2.0 * a), d0));
  s.set_static_boundary(container_walls(p, lo, hi));
  DamBreakResult r;
  r.column_width_m = a;
  r.particles = s.fluid_count();
  const double t_scale = std::sqrt(2.0 * g / a);
  const double t_end = o.end_T / t_scale;
  double t = 0.0, next = 0.0;
  auto front = [&] {
    // Leading edge: the furthest particle that is part of the bulk (ρ/ρ0 ≥ 0.4, no spray).
    double f = 0.0;
    for (std::size_t i = 0; i < s.fluid_count(); ++i)
      if (s.density_ratio(i) >= 0.4) f = std::max(f, s.position(i).x());
    return f + 0.5 * d0;
  };
  while (t < t_end) {
    if (t >= next - 1e-12) {
      DamBreakSample smp;
      smp.t_s = t;
      smp.front_m = t == 0.0 ? a : front();
      smp.T = t * t_scale;
      smp.Z = smp.front_m / a;
      r.samples.push_back(smp);
      next += o.sample_dt_s;
    }
    const double dt = std::min({s.stable_dt(), next - t});
    s.step(dt);
    t += dt;
  }
  r.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}

const std::vector<MartinMoycePoint>& martin_moyce_series() {
  static const std::vector<MartinMoycePoint> s = {
      {0.832, 1.217}, {1.219, 1.474}, {1.997, 2.292}, {2.547, 2.995}, {3.345, 4.134},
      {4.034, 4.944}, {4.418, 5.881}, {5.091, 6.980}, {5.685, 7.945}, {6.306, 8.966},
      {6.822, 9.986}, {7.439, 10.963}, {8.031, 11.977}};
  return s;
}

double martin_moyce_front(double T) {
  const auto& s = martin_moyce_series();
  if (T <= s.front().T) return s.front().Z;
  for (std::size_t i = 1; i < s.size(); ++i)
    if (T <= s[i].T) {
      const double w = (T - s[i - 1].T) / (s[i].T - s[i - 1].T);
      return s[i - 1].Z + w * (s[i].Z - s[i - 1].Z);
    }
  return s.back().Z;
}

double dam_break_max_error(const DamBreakResult& r, double T_min) {
  double worst = 0.0;
  for (const auto& smp : r.samples) {
    if (smp.T < T_min || smp.T > martin_moyce_series().back().T) continue;
    const double ref = martin_moyce_front(smp.T);
    worst = std::max(worst, std::abs(smp.Z - ref) / ref);
  }
  return worst;
}

PlateDragResult plate_drag(const FluidParams& p, const PlateDragOptions& o) {
  const auto t0 = Clock::now();
  const double d0 = p.spacing_m, rho = p.density_kg_per_m3;
  const double lx = o.distance_m + 2.0 * (0.05 + o.side_m);
  const Vec3 lo(-0.5 * lx, -0.5 * o.tank_y_m, -o.water_depth_m);
  const Vec3 hi(0.5 * lx, 0.5 * o.tank_y_m, 0.0);
  DfsphSolver s(p, lo, Vec3(hi.x(), hi.y(), 0.1));
  const double x0 = -0.5 * o.distance_m;
  const Vec3 half(0.5 * o.thickness_m, 0.5 * o.side_m, 0.5 * o.side_m);
  const Vec3 c(x0, 0.0, -o.depth_m);
  s.set_fluid(without(fill_block(lo, hi, d0), c - half, c + half));
  s.set_static_boundary(container_walls(p, lo, Vec3(hi.x(), hi.y(), 0.05)));
  const double off = p.boundary_offset * d0;
  Vec3 shrink = Vec3::Constant(off).cwiseMin(half);
  s.set_body(sample_box_surface(-half + shrink, half - shrink, d0, false));
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = c;
  s.set_body_motion(pose, Vec3::Zero(), Vec3::Zero());
  relax(s, o.settle_s);
  s.set_body_motion(pose, Vec3(o.speed_mps, 0, 0), Vec3::Zero());
  const double run = o.distance_m / o.speed_mps;
  run_mean_force(s, 0.5 * run);
  const Vec3 f = run_mean_force(s, 0.5 * run);
  PlateDragResult r;
  r.mean_drag_n = -f.x();
  const double area = o.side_m * o.side_m;
  r.drag_coefficient = 2.0 * r.mean_drag_n / (rho * area * o.speed_mps * o.speed_mps);
  r.reynolds = o.speed_mps * o.side_m * rho / std::max(p.viscosity_pa_s, 1e-12);
  r.particles = s.fluid_count();
  r.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}

}  // namespace tarsus::fluid
