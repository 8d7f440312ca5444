#include "tarsus/env/gravel/probes.hpp"

#include <chrono>
#include <ctime>
#include <cmath>
#include <numbers>

#include "tarsus/core/rng.hpp"
#include "tarsus/env/probes.hpp"

namespace tarsus::gravel {
namespace {
double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
// Processor time of this process (all threads): on a shared machine, the single-core
// cost of a run with OMP_NUM_THREADS=1.
double cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
}  // namespace

BedBenchmarkResult bed_benchmark(const BedBenchmarkOptions& o) {
  DemMaterial m;  // E 5e7, ν 0.3, e 0.3, μ 0.6 as the anchor
  m.rolling_friction = 0.0;
  DemSettings s;
  s.sleep = o.sleep;
  DemWorld w(m, DemBox{0.0, 0.30, 0.0, 0.16, 0.0, 0.14}, s);
  // 30 × 15 × 14 jittered lattice in the anchor's insertion region (LIGGGHTS packs 6 242).
  Rng rng(32452867);
  const double r = 0.004;
  for (int k = 0; k < 14; ++k)
    for (int j = 0; j < 15; ++j)
      for (int i = 0; i < 30; ++i) {
        const Vec3 p(0.005 + r + i * (0.282 / 29.0) + rng.uniform(-6e-4, 6e-4),
                     0.005 + r + j * (0.142 / 14.0) + rng.uniform(-6e-4, 6e-4),
                     0.005 + r + k * (0.122 / 13.0));
        w.add_particle(p, r);
      }
  const long n = std::lround(o.simulated_s / o.dt_s);
  const double t0 = now_s(), c0 = cpu_s();
  for (long k = 0; k < n; ++k) w.step(o.dt_s);
  BedBenchmarkResult res;
  res.wall_s = now_s() - t0;
  res.cpu_s = cpu_s() - c0;
  res.particles = w.size();
  res.steps = n;
  res.simulated_s = double(n) * o.dt_s;
  res.particle_steps_per_s = double(w.size()) * double(n) / res.wall_s;
  res.awake_at_end = w.awake_count();
  res.kinetic_energy_j = w.kinetic_energy_j();
  res.timers = w.timers();
  return res;
}

StrideResult run_stride(GravelEnvironment& env, int steps) {
  env.set_body(probes::make_box_mesh(Vec3(0.01, 0.01, 0.08)));
  const double T = 3.0, pi = std::numbers::pi;
  StrideResult r;
  r.particles = env.world().size();
  env.world().reset_timers();
  const double t0 = now_s(), c0 = cpu_s();
  for (int k = 0; k < steps; ++k) {
    const double t = k * 1e-3, sn = t / T;
    const double x = -0.09 + 0.18 * sn, z = -0.03 + 0.055 * (1.0 - std::sin(pi * sn));
    BodyState st;
    st.pose = Eigen::Isometry3d::Identity();
    st.pose.translation() = Vec3(x, 0.0, z + 0.08);  // mesh origin at the box centre
    st.linear_velocity_mps = Vec3(0.18 / T, 0.0, -0.055 * pi / T * std::cos(pi * sn));
    Wrench w;
    const StepStatus s = env.step(st, 1e-3, w);
    if (!s.ok) break;
    const double f = w.force_n.norm();
    r.mean_abs_force_n += f;
    r.peak_force_n = std::max(r.peak_force_n, f);
    r.mean_awake += double(env.world().awake_count());
    ++r.steps;
  }
  r.wall_s = now_s() - t0;
  r.cpu_s = cpu_s() - c0;
  if (r.steps) {
    r.mean_abs_force_n /= r.steps;
    r.mean_awake /= r.steps;
  }
  r.timers = env.world().timers();
  return r;
}

ReposeResult repose(const ReposeOptions& o) {
  const double t0 = now_s(), c0 = cpu_s();
  const GravelParams& g = o.material;
  const double d = g.diameter_m * (1.0 + g.diameter_spread);
  const double half = o.column_radius_m + 2.2 * o.column_height_m + 4 * d;
  DemSettings s;
  s.sleep = true;
  DemWorld w(dem_material(g), DemBox{-half, half, -half, half, 0.0, o.column_height_m + 4 * d}, s);
  Rng rng(g.seed, 0x7265706fu);
  const double pitch = 1.05 * d;
  // Rough floor: a layer of grains that never wake (they are outside the pour and
  // glued by putting them to sleep with a huge quiet count is not possible; instead the
  // floor layer is a hexagonal carpet that settles first).
  const int nr = int(o.column_radius_m / pitch);
  const int nz = int(o.column_height_m / pitch);
  for (int k = 0; k < nz; ++k)
    for (int j = -nr; j <= nr; ++j)
      for (int i = -nr; i <= nr; ++i) {
        const double x = i * pitch, y = j * pitch;
        if (x * x + y * y > o.column_radius_m * o.column_radius_m) continue;
        const double rr = 0.5 * g.diameter_m * (1.0 + g.diameter_spread * rng.uniform(-1.0, 1.0));
        w.add_particle(Vec3(x + rng.uniform(-1e-4, 1e-4) * d / 0.008,
                            y + rng.uniform(-1e-4, 1e-4) * d / 0.008, 0.5 * pitch + k * pitch),
                       rr);
      }
  const double dt = g.time_step_s > 0.0 ? g.time_step_s : w.default_time_step_s();
  const long n = std::lround(o.max_s / dt);
  long k = 0;
  for (; k < n; ++k) {
    w.step(dt);
    if (k > 2000 && k % 500 == 0 && w.awake_count() == 0) break;
  }
  // Heap profile: top height per radial bin of one grain width.
  const int nb = int(half / d);
  std::vector<double> top(nb, 0.0);
  double peak = 0.0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const Vec3 p = w.position(i);
    const int b = int(std::hypot(p.x(), p.y()) / d);
    if (b >= nb) continue;
    top[b] = std::max(top[b], p.z() + w.radius(i));
    peak = std::max(peak, p.z() + w.radius(i));
  }
  // Least squares of h(r) over bins with 0.2·peak < h < 0.8·peak.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int cnt = 0;
  for (int b = 0; b < nb; ++b) {
    const double h = top[b];
    if (h <= 0.2 * peak || h >= 0.8 * peak) continue;
    const double x = (b + 0.5) * d;
    sx += x; sy += h; sxx += x * x; sxy += x * h; ++cnt;
  }
  ReposeResult r;
  if (cnt >= 2) {
    const double slope = (cnt * sxy - sx * sy) / (cnt * sxx - sx * sx);
    r.angle_deg = std::atan(-slope) * 180.0 / std::numbers::pi;
  }
  r.peak_height_m = peak;
  r.particles = w.size();
  r.simulated_s = double(k) * dt;
  r.wall_s = now_s() - t0;
  r.cpu_s = cpu_s() - c0;
  return r;
}

}  // namespace tarsus::gravel

namespace tarsus::gravel {

IntrusionResult plate_intrusion(Environment& env, double side_m, double depth_m,
                                double speed_mps) {
  const double half_t = 0.0025;
  env.set_body(probes::make_box_mesh(Vec3(0.5 * side_m, 0.5 * side_m, half_t)));
  const double dt = 1e-3, z0 = 0.003;
  const long n = std::lround((z0 + depth_m) / speed_mps / dt);
  double sxy = 0.0, sxx = 0.0, f_last = 0.0;
  for (long k = 0; k < n; ++k) {
    const double z = z0 - speed_mps * (k + 1) * dt;  // lower face
    BodyState st;
    st.pose = Eigen::Isometry3d::Identity();
    st.pose.translation() = Vec3(0.0, 0.0, z + half_t);
    st.linear_velocity_mps = Vec3(0.0, 0.0, -speed_mps);
    Wrench w;
    if (!env.step(st, dt, w).ok) break;
    const double depth = -z;
    f_last = w.force_n.z();
    if (depth > 0.005) {  // past the first grain layer
      sxy += depth * f_last;
      sxx += depth * depth;
    }
  }
  IntrusionResult r;
  r.slope_n_per_m = sxx > 0.0 ? sxy / sxx : 0.0;
  r.zeta = r.slope_n_per_m / (kRftAlphaZHorizontalPlate * 1e6 * side_m * side_m);
  r.force_at_depth_n = f_last;
  return r;
}

double fit_power_exponent(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if (!(x[i] > 0.0) || !(y[i] > 0.0)) continue;
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx; sy += ly; sxx += lx * lx; sxy += lx * ly; ++n;
  }
  if (n < 2) return 0.0;
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace tarsus::gravel
