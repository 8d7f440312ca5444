#include "tarsus/env/fluid/probes.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "tarsus/env/fluid/dfsph_solver.hpp"
#include "tarsus/env/fluid/particle_sampling.hpp"
#include "tarsus/env/fluid/tank.hpp"

namespace tarsus::fluid {

namespace {

// The probes measure the water model itself: the whole tank is solved (no active window).
FluidParams whole_tank(FluidParams p) {
  p.active_margin_m = 0.0;
  return p;
}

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

// Runs time_s at the stable step (≤ 1 ms) and returns each fluid particle's mean pressure
// and the mean force on the body over that time.
std::vector<double> mean_pressures(DfsphSolver& s, double time_s, Vec3& body_force_n) {
  std::vector<double> p_mean(s.fluid_count(), 0.0);
  Vec3 j, l;
  s.take_body_impulse(j, l);
  double t = 0.0;
  int steps = 0;
  while (t < time_s - 1e-12) {
    const double dt = s.even_dt(time_s - t, 1e-3);
    s.step(dt);
    t += dt;
    ++steps;
    for (std::size_t i = 0; i < p_mean.size(); ++i) p_mean[i] += s.pressure_pa(i);
  }
  for (double& v : p_mean) v /= std::max(1, steps);
  s.take_body_impulse(j, l);
  body_force_n = j / std::max(t, 1e-12);
  return p_mean;
}

// Layer means (layers of d0 below surface_z, k = first_layer..) of the mean pressures of
// the particles `use` selects; max error relative to ρ g (surface_z − floor_z) from
// first_error_layer on, and the least-squares slope dp/d(depth).
template <typename Select>
void pressure_layers(const DfsphSolver& s, const std::vector<double>& p_mean, double surface_z,
                     double floor_z, int first_layer, int last_layer_from_floor,
                     int first_error_layer, Select use, std::vector<PressureSample>& profile,
                     double& max_error, double& gradient) {
  const FluidParams& p = s.params();
  const double d0 = p.spacing_m, rg = p.density_kg_per_m3 * p.gravity_mps2;
  const double height = surface_z - floor_z;
  const int layers = static_cast<int>(std::floor(height / d0 + 0.5));
  max_error = 0.0;
  for (int k = first_layer; k < layers - last_layer_from_floor; ++k) {
    double ps = 0, zs = 0;
    int n = 0;
    for (std::size_t i = 0; i < s.fluid_count(); ++i) {
      const Vec3 x = s.position(i);
      const double depth = surface_z - x.z();
      if (use(x) && depth >= k * d0 && depth < (k + 1) * d0) {
        ps += p_mean[i];
        zs += x.z();
        ++n;
      }
    }
    if (n == 0) continue;
    PressureSample q;
    q.depth_m = surface_z - zs / n;
    q.pressure_pa = ps / n;
    q.reference_pa = rg * q.depth_m;
    if (k >= first_error_layer)
      max_error = std::max(max_error, std::abs(q.pressure_pa - q.reference_pa) / (rg * height));
    profile.push_back(q);
  }
  // Least-squares slope of p over depth (the hydrostatic gradient ρ g), over the layers
  // that count for the error.
  double sd = 0, sp = 0, sdd = 0, sdp = 0, m = 0;
  for (std::size_t k = 0; k < profile.size(); ++k) {
    const auto& q = profile[k];
    if (static_cast<int>(k) + first_layer < first_error_layer) continue;
    sd += q.depth_m;
    sp += q.pressure_pa;
    sdd += q.depth_m * q.depth_m;
    sdp += q.depth_m * q.pressure_pa;
    m += 1;
  }
  gradient = m >= 2 ? (m * sdp - sd * sp) / (m * sdd - sd * sd) : 0.0;
}

}  // namespace

RestingColumnResult resting_column(const FluidParams& p, const RestingColumnOptions& o) {
  const auto t0 = Clock::now();
  const double d0 = p.spacing_m, w = round_to(o.width_m, d0), hgt = round_to(o.height_m, d0);
  const Vec3 lo(-0.5 * w, -0.5 * w, 0.0), hi(0.5 * w, 0.5 * w, hgt);
  DfsphSolver s(whole_tank(p), lo, Vec3(hi.x(), hi.y(), hgt + 0.1));
  s.set_fluid(fill_block(lo, hi, d0));
  s.set_static_boundary(container_walls(p, lo, Vec3(hi.x(), hi.y(), hgt + 0.05)));
  relax(s, o.settle_s);
  Vec3 f;
  const std::vector<double> p_mean = mean_pressures(s, o.average_s, f);
  RestingColumnResult r;
  r.particles = s.fluid_count();
  // Volume of the water at ρ0 over the floor area (walls lie on the fill box's faces).
  r.surface_z_m = static_cast<double>(s.fluid_count()) * d0 * d0 * d0 / (w * w);
  double zmax = 0.0;
  for (std::size_t i = 0; i < s.fluid_count(); ++i) zmax = std::max(zmax, s.position(i).z());
  double zt = 0.0;
  int nt = 0;
  for (std::size_t i = 0; i < s.fluid_count(); ++i)
    if (s.position(i).z() > zmax - 0.5 * d0) {
      zt += s.position(i).z();
      ++nt;
    }
  r.top_layer_z_m = (nt ? zt / nt : zmax) + 0.5 * d0;
  // Particles within 2 d0 (the kernel support) of a wall or the floor are left out: with
  // Akinci's one-sided boundary term (the wall pushes with κ_i alone, not κ_i + κ_b) the κ
  // of the layer touching a wall settles near twice the fluid pressure and the next layer's
  // below it; the force on the wall is still right (it balances the weight), but those κ
  // are not the fluid's pressure.
  const double inner = 0.5 * w - 2.0 * d0, above_floor = 2.0 * d0;
  pressure_layers(
      s, p_mean, r.surface_z_m, 0.0, 0, 0, 1,
      [=](const Vec3& x) {
        return std::abs(x.x()) < inner && std::abs(x.y()) < inner && x.z() > above_floor;
      },
      r.profile, r.max_pressure_error, r.pressure_gradient_pa_per_m);
  // Reference: the weight of the water above a layer's mean height per unit floor area
  // (hydrostatics as momentum balance; free of where the SPH surface is taken to be).
  std::vector<double> z(s.fluid_count());
  for (std::size_t i = 0; i < z.size(); ++i) z[i] = s.position(i).z();
  std::sort(z.begin(), z.end());
  const double rg = p.density_kg_per_m3 * p.gravity_mps2;
  const double bottom_pa = s.particle_mass_kg() * p.gravity_mps2 *
                           static_cast<double>(z.size()) / (w * w);
  r.max_pressure_error = 0.0;
  for (std::size_t k = 0; k < r.profile.size(); ++k) {
    PressureSample& q = r.profile[k];
    const double zq = r.surface_z_m - q.depth_m;
    const auto above = static_cast<double>(z.end() - std::upper_bound(z.begin(), z.end(), zq));
    q.reference_pa = s.particle_mass_kg() * p.gravity_mps2 * above / (w * w);
    q.depth_m = q.reference_pa / rg;
    if (k == 0) continue;
    const double e = std::abs(q.pressure_pa - q.reference_pa) / bottom_pa;
    r.max_pressure_error = std::max(r.max_pressure_error, e);
    r.rms_pressure_error += e * e;
  }
  if (r.profile.size() > 1)
    r.rms_pressure_error =
        std::sqrt(r.rms_pressure_error / static_cast<double>(r.profile.size() - 1));
  r.max_speed_mps = s.last_stats().max_speed_mps;
  r.truncated_neighbours = s.last_stats().truncated_neighbours;
  r.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}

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
  DfsphSolver s(whole_tank(p), lo, Vec3(hi.x(), hi.y(), 0.1));
  s.set_fluid(without(fill_block(lo, hi, d0), box_lo, box_hi));
  s.set_static_boundary(container_walls(p, lo, Vec3(hi.x(), hi.y(), 0.05)));
  const double off = p.boundary_offset * d0;
  s.set_body(sample_box_surface(box_lo + Vec3::Constant(off), box_hi - Vec3::Constant(off), d0,
                                false));
  s.set_body_motion(Eigen::Isometry3d::Identity(), Vec3::Zero(), Vec3::Zero());
  relax(s, o.settle_s);
  // Force and per-particle pressure averaged over the window (the particle pressures of
  // one DFSPH step are noisy; their time mean is not).
  Vec3 f;
  const std::vector<double> p_mean = mean_pressures(s, o.average_s, f);

  SubmergedBoxResult r;
  r.force_z_n = f.z();
  r.buoyancy_reference_n = rho * g * o.box_m.x() * o.box_m.y() * o.box_m.z();
  r.particles = s.fluid_count();
  // Surface: the level of the water's volume at ρ0 plus the box's (as resting_column).
  const double area = (hi.x() - lo.x()) * (hi.y() - lo.y());
  r.surface_z_m = lo.z() + (static_cast<double>(s.fluid_count()) * d0 * d0 * d0 +
                            o.box_m.x() * o.box_m.y() * o.box_m.z()) / area;
  // Pressure profile in the water beside the box (2 d0 from box and walls).
  auto in_profile = [&](const Vec3& x) {
    const double ax = std::abs(x.x()), ay = std::abs(x.y());
    return ax > half.x() + 2 * d0 && ax < hi.x() - 2 * d0 && ay < hi.y() - 2 * d0;
  };
  pressure_layers(s, p_mean, r.surface_z_m, lo.z(), 0, 3, 2, in_profile, r.profile,
                  r.max_pressure_error, r.pressure_gradient_pa_per_m);
  r.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}

DamBreakResult dam_break(const FluidParams& p, const DamBreakOptions& o) {
  const auto t0 = Clock::now();
  const double a = o.column_width_m, d0 = p.spacing_m, g = p.gravity_mps2;
  const double length = o.length_factor * a;
  const Vec3 lo(0, 0, 0);
  const Vec3 hi(length, o.thickness_m, 3.0 * a);
  DfsphSolver s(whole_tank(p), lo, Vec3(length, o.thickness_m, 4.0 * a));
  s.set_fluid(fill_block(lo, Vec3(a, o.thickness_m, 2.0 * a), d0));
  s.set_static_boundary(container_walls(p, lo, hi));
  DamBreakResult r;
  r.column_width_m = a;
  r.particles = s.fluid_count();
  const double t_scale = std::sqrt(2.0 * g / a);
  const double t_end = o.end_T / t_scale;
  double t = 0.0, next = 0.0;
  auto front = [&] {
    // Leading edge: the furthest particle that is part of the bulk, i.e. has at least
    // o.front_neighbours fluid neighbours (a stray splash droplet has few or none).
    double f = 0.0;
    for (std::size_t i = 0; i < s.fluid_count(); ++i)
      if (s.fluid_neighbours(i) >= o.front_neighbours) f = std::max(f, s.position(i).x());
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
    const double dt = s.even_dt(next - t);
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
  const double d0 = p.spacing_m, rho = p.density_kg_per_m3, g = p.gravity_mps2;
  // Room for the plate's travel plus 2.5 sides of water before and after it.
  const double lx = o.distance_m + 2.0 * (2.5 * o.side_m + o.thickness_m);
  const Vec3 lo(-0.5 * lx, -0.5 * o.tank_y_m, -o.water_depth_m);
  const Vec3 hi(0.5 * lx, 0.5 * o.tank_y_m, 0.0);
  DfsphSolver s(whole_tank(p), lo, Vec3(hi.x(), hi.y(), 0.1));
  const double x0 = -0.5 * o.distance_m;
  const Vec3 half(0.5 * o.thickness_m, 0.5 * o.side_m, 0.5 * o.side_m);
  const Vec3 c(x0, 0.0, -o.depth_m);
  s.set_fluid(without(fill_block(lo, hi, d0), c - half, c + half));
  if (o.lid) {
    // Closed box: walls and lid ½ d0 behind the fluid's faces, as container_walls.
    const Vec3 w = Vec3::Constant(0.5 * d0);
    s.set_static_boundary(sample_box_surface(lo - w, hi + w, d0, false));
  } else {
    s.set_static_boundary(container_walls(p, lo, Vec3(hi.x(), hi.y(), 0.05)));
  }
  const double off = p.boundary_offset * d0;
  const Vec3 shrink = Vec3::Constant(off).cwiseMin(half);
  const std::vector<Vec3> plate = sample_box_surface(-half + shrink, half - shrink, d0, false);
  const std::vector<double> plate_vol = akinci_volumes(plate, s.support_m(), d0);
  const CubicSplineKernel kernel(s.support_m());
  s.set_body(plate);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = c;
  s.set_body_motion(pose, Vec3::Zero(), Vec3::Zero());
  relax(s, o.settle_s);
  s.set_body_motion(pose, Vec3(o.speed_mps, 0, 0), Vec3::Zero());

  PlateDragResult r;
  const double run = o.distance_m / o.speed_mps;
  const double t_skip = o.skip_distance_m / o.speed_mps;
  Vec3 j, l;
  s.take_body_impulse(j, l);
  double t = 0.0, t_sample = 0.0, j_window = 0.0, window = 0.0;
  double pf = 0.0, pb = 0.0, ff = 0.0, fr = 0.0;
  long nf = 0, nb = 0;
  while (t < run - 1e-12) {
    const double next = std::min(run, t_sample + o.sample_dt_s);
    while (t < next - 1e-12) {
      const double dt = s.even_dt(next - t, 1e-3);
      s.step(dt);
      t += dt;
      if (t <= t_skip) continue;
      // Pressure of the fluid touching each face (within 1.5 d0 of it, over its area), and
      // the pressure force of the fluid ahead / behind on the plate (positions after the
      // step: the plate moved V Δt, 0.06 d0 at the defaults, since the force was applied).
      const double xp = s.body_pose().translation().x();
      const double reach = s.support_m();
      for (std::size_t i = 0; i < s.fluid_count(); ++i) {
        const Vec3 x = s.position(i);
        if (std::abs(x.x() - xp) < reach + half.x() && std::abs(x.y()) < reach + half.y() &&
            std::abs(x.z() - c.z()) < reach + half.z()) {
          double fx = 0.0;  // x of Σ_b V_b ∇W_ib
          for (std::size_t b = 0; b < plate.size(); ++b) {
            const Vec3 d = x - (plate[b] + Vec3(xp, c.y(), c.z()));
            const double dist = d.norm();
            if (dist < reach) fx += plate_vol[b] * kernel.grad_factor(dist) * d.x();
          }
          // Drag impulse of this step, −Δt F_x = −Δt m κ_i Σ V_b ∇W_ib,x (÷ window below).
          const double f = -s.particle_mass_kg() * s.pressure_pa(i) / rho * fx * dt;
          (x.x() > xp ? ff : fr) += f;
        }
        if (std::abs(x.y()) > half.y() || std::abs(x.z() - c.z()) > half.z()) continue;
        const double dx = x.x() - xp;
        const double dp = s.pressure_pa(i) - rho * g * (-x.z());
        if (dx > half.x() && dx < half.x() + 1.5 * d0) {
          pf += dp;
          ++nf;
        } else if (dx < -half.x() && dx > -half.x() - 1.5 * d0) {
          pb += dp;
          ++nb;
        }
      }
    }
    s.take_body_impulse(j, l);
    const double span = t - t_sample;
    r.samples.push_back({t, span > 0 ? -j.x() / span : 0.0});
    if (t_sample >= t_skip - 1e-12) {
      j_window += -j.x();
      window += span;
    }
    t_sample = t;
  }
  r.mean_drag_n = window > 0 ? j_window / window : 0.0;
  const double area = o.side_m * o.side_m;
  const double q = 0.5 * rho * o.speed_mps * o.speed_mps;
  r.drag_coefficient = r.mean_drag_n / (q * area);
  r.blockage = area / (o.tank_y_m * o.water_depth_m);
  // Maskell (1963): C_m = C_f (1 + θ C_f ε), solved for C_f (positive root), θ = 2.5.
  const double te = 2.5 * r.blockage;
  r.drag_coefficient_free =
      te > 0 ? (std::sqrt(1.0 + 4.0 * te * r.drag_coefficient) - 1.0) / (2.0 * te)
             : r.drag_coefficient;
  r.front_pressure_pa = nf ? pf / static_cast<double>(nf) : 0.0;
  r.back_pressure_pa = nb ? pb / static_cast<double>(nb) : 0.0;
  // ff, fr were summed as impulses over every step after t_skip; the window starts at the
  // first sample boundary at or after t_skip (a few steps later at most).
  const double span_p = t - t_skip;
  r.front_force_n = span_p > 0 ? ff / span_p : 0.0;
  r.rear_force_n = span_p > 0 ? fr / span_p : 0.0;
  r.viscous_force_n = r.mean_drag_n - r.front_force_n - r.rear_force_n;
  r.reynolds = o.speed_mps * o.side_m * rho / std::max(p.viscosity_pa_s, 1e-12);
  r.reynolds_model = o.speed_mps * o.side_m /
                     (p.viscosity_pa_s / rho + p.artificial_viscosity_m2_per_s);
  r.particles = s.fluid_count();
  r.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}

}  // namespace tarsus::fluid
