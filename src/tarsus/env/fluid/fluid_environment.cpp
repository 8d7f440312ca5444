#include "tarsus/env/fluid/fluid_environment.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "tarsus/core/error.hpp"
#include "tarsus/env/fluid/particle_sampling.hpp"

namespace tarsus::fluid {

namespace {

// Morton (Z-order) key of the d0-lattice cell of p: nearby particles get nearby indices, so a
// box of the tank (the active window) is a few long runs of the particle order.
std::uint64_t morton_key(const Vec3& p, const Vec3& lo, double d0) {
  auto spread = [](std::uint64_t v) {  // 21 bits → every third bit
    v &= 0x1fffff;
    v = (v | v << 32) & 0x1f00000000ffffULL;
    v = (v | v << 16) & 0x1f0000ff0000ffULL;
    v = (v | v << 8) & 0x100f00f00f00f00fULL;
    v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
    v = (v | v << 2) & 0x1249249249249249ULL;
    return v;
  };
  auto cell = [&](double x, double l) {
    return static_cast<std::uint64_t>(std::max(0.0, std::floor((x - l) / d0)));
  };
  return spread(cell(p.x(), lo.x())) | spread(cell(p.y(), lo.y())) << 1 |
         spread(cell(p.z(), lo.z())) << 2;
}

void sort_spatially(std::vector<Vec3>& pts, const Vec3& lo, double d0) {
  std::vector<std::pair<std::uint64_t, std::size_t>> key(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) key[i] = {morton_key(pts[i], lo, d0), i};
  std::sort(key.begin(), key.end());
  std::vector<Vec3> out(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) out[i] = pts[key[i].second];
  pts.swap(out);
}

}  // namespace

FluidEnvironment::FluidEnvironment(FluidParams params, TankSpec tank, std::string cache_dir)
    : params_(std::move(params)), tank_(tank), scene_(make_tank_scene(params_, tank_)),
      solver_(params_, scene_.domain_lo, scene_.domain_hi) {
  validate_fluid(params_, "fluid");
  relaxed_ = relaxed_tank(params_, tank_, cache_dir, &from_cache_);
  sort_spatially(relaxed_, scene_.domain_lo, params_.spacing_m);
  solver_.set_static_boundary(scene_.walls);
  reset();
}

namespace {

// Ray-parity inside test of a closed mesh: crossings of the ray from p along +z, with a
// half-open rule on the barycentric coordinates so a ray through a shared edge counts once.
bool inside_mesh(const TriangleMesh& m, const Vec3& p) {
  int crossings = 0;
  for (const auto& t : m.triangles) {
    const Vec3& a = m.vertices[static_cast<std::size_t>(t[0])];
    const Vec3& b = m.vertices[static_cast<std::size_t>(t[1])];
    const Vec3& c = m.vertices[static_cast<std::size_t>(t[2])];
    const double det = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    if (det == 0.0) continue;
    const double u = ((p.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (p.y() - a.y())) / det;
    const double v = ((b.x() - a.x()) * (p.y() - a.y()) - (p.x() - a.x()) * (b.y() - a.y())) / det;
    if (u < 0.0 || v < 0.0 || u + v >= 1.0) continue;
    const double z = a.z() + u * (b.z() - a.z()) + v * (c.z() - a.z());
    if (z > p.z()) ++crossings;
  }
  return (crossings & 1) != 0;
}

}  // namespace

void FluidEnvironment::set_body(const TriangleMesh& mesh) {
  mesh_ = mesh;
  body_pts_ = sample_mesh_surface(mesh, params_.spacing_m,
                                  params_.boundary_offset * params_.spacing_m);
  solver_.set_body(body_pts_);
  carve_pending_ = true;
}

void FluidEnvironment::carve(const Eigen::Isometry3d& pose) {
  carve_pending_ = false;
  carved_ = 0;
  if (body_pts_.empty()) return;
  const double d0 = params_.spacing_m, d2 = d0 * d0;
  Vec3 lo = body_pts_[0], hi = body_pts_[0];
  for (const Vec3& q : body_pts_) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  for (const Vec3& v : mesh_.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  lo -= Vec3::Constant(d0);
  hi += Vec3::Constant(d0);
  const Eigen::Isometry3d inv = pose.inverse();
  std::vector<Vec3> kept;
  kept.reserve(relaxed_.size());
  for (const Vec3& x : relaxed_) {
    const Vec3 q = inv * x;  // body frame
    bool drop = false;
    if ((q.array() >= lo.array()).all() && (q.array() <= hi.array()).all()) {
      for (const Vec3& b : body_pts_)
        if ((b - q).squaredNorm() < d2) {
          drop = true;
          break;
        }
      if (!drop) drop = inside_mesh(mesh_, q);
    }
    if (drop)
      ++carved_;
    else
      kept.push_back(x);
  }
  // Once per evaluation, before its first step: the arrays are resized here, not in step().
  solver_.set_fluid(kept);
}

void FluidEnvironment::reset() {
  if (!body_pts_.empty()) carve_pending_ = true;
  solver_.set_fluid(relaxed_);
  Vec3 j, l;
  solver_.take_body_impulse(j, l);
  solver_.reset_stage_times();
  stats_ = {};
}

StepStatus FluidEnvironment::step(const BodyState& state, double dt_s, Wrench& wrench) {
  StepStatus status;
  if (carve_pending_) carve(state.pose);
  solver_.set_body_motion(state.pose, state.linear_velocity_mps, state.angular_velocity_radps);
  const int n = solver_.even_steps(dt_s);
  const double h = dt_s / n;
  for (int k = 0; k < n; ++k) {
    solver_.step(h);
    const StepStats& s = solver_.last_stats();
    stats_.density_iterations += s.density_iterations;
    stats_.divergence_iterations += s.divergence_iterations;
    stats_.solved_particle_steps += s.active;
    stats_.escaped += s.escaped;
    if (!s.finite) {
      status.ok = false;
      status.reason = "fluid: non-finite particle state (SPH blow-up)";
      break;
    }
    if (s.max_speed_mps > 50.0) {
      status.ok = false;
      status.reason = "fluid: particle speed " + format_number(s.max_speed_mps) +
                      " m/s > 50 m/s (SPH blow-up)";
      break;
    }
  }
  ++stats_.control_steps;
  stats_.sub_steps += n;
  stats_.simulated_s += dt_s;
  Vec3 j, l;
  solver_.take_body_impulse(j, l);
  wrench.force_n = j / dt_s;
  wrench.torque_nm = l / dt_s;
  if (!wrench.force_n.allFinite() || !wrench.torque_nm.allFinite()) {
    status.ok = false;
    status.reason = "fluid: non-finite wrench";
  }
  return status;
}

bool FluidEnvironment::particles(ParticleSet& out) const {
  out = ParticleSet{};
  for (std::size_t i = 0; i < solver_.fluid_count(); ++i) {
    out.position_m.push_back(solver_.position(i));
    out.radius_m.push_back(0.5 * params_.spacing_m);
    out.speed_mps.push_back(solver_.velocity(i).norm());
  }
  return true;
}

}  // namespace tarsus::fluid
