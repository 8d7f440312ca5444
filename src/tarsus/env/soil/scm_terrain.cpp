#include "tarsus/env/soil/scm_terrain.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "tarsus/core/error.hpp"
#include "tarsus/core/units.hpp"

namespace tarsus::soil {

namespace {
constexpr double kEdgeEps = 1e-12;     // inclusive barycentric test (shared edges hit twice: min)
constexpr double kDownNormalZ = -1e-9; // triangles with n_z below this face downward
constexpr double kLateralRefSpeed = 0.005;  // m/s, smooth onset of the lateral term
std::size_t sz(int i) { return static_cast<std::size_t>(i); }
}  // namespace

ScmTerrain::ScmTerrain(SoilParams params, ScmGridOptions grid)
    : params_(std::move(params)), grid_(grid) {
  validate_soil(params_, "soil '" + params_.name + "'");
  if (!(grid_.spacing_m > 0.0 && grid_.spacing_m <= 0.02))
    throw InputError("--grid-spacing", "spacing_m",
                     "value " + format_number(grid_.spacing_m) + " m outside (0, 0.02] m");
  for (double v : {grid_.size_x_m, grid_.size_y_m})
    if (!(v >= 4.0 * grid_.spacing_m && v <= 4.0))
      throw InputError("--container", "size_m",
                       "value " + format_number(v) + " m outside [4·spacing, 4] m");
  if (!(grid_.depth_m > 0.0 && grid_.depth_m <= 2.0))
    throw InputError("--container", "depth_m",
                     "value " + format_number(grid_.depth_m) + " m outside (0, 2] m");
  nx_ = static_cast<int>(std::lround(grid_.size_x_m / grid_.spacing_m)) + 1;
  ny_ = static_cast<int>(std::lround(grid_.size_y_m / grid_.spacing_m)) + 1;
  x0_ = -0.5 * (nx_ - 1) * grid_.spacing_m;
  y0_ = -0.5 * (ny_ - 1) * grid_.spacing_m;
  inv_spacing_ = 1.0 / grid_.spacing_m;
  node_area_ = grid_.spacing_m * grid_.spacing_m;
  tan_phi_ = std::tan(units::deg_to_rad(params_.friction_angle_deg));
  const std::size_t n = sz(nx_) * sz(ny_);
  s_plastic_.assign(n, 0.0);
  sigma_yield_.assign(n, 0.0);
  slip_.assign(n, 0.0);
  sigma_.assign(n, 0.0);
  last_contact_step_.assign(n, 0);
  stamp_.assign(n, 0);
  zbody_.assign(n, 0.0);
  patch_.assign(n, -1);
  touched_.assign(n, 0);
  stack_.assign(n, 0);
  patch_inv_b_.assign(n, 0.0);
  reset();
}

void ScmTerrain::reset() {
  std::fill(s_plastic_.begin(), s_plastic_.end(), 0.0);
  std::fill(sigma_yield_.begin(), sigma_yield_.end(), 0.0);
  std::fill(slip_.begin(), slip_.end(), 0.0);
  std::fill(sigma_.begin(), sigma_.end(), 0.0);
  std::fill(last_contact_step_.begin(), last_contact_step_.end(), 0u);
  std::fill(stamp_.begin(), stamp_.end(), 0u);
  epoch_ = 0;
  step_index_ = 1;  // last_contact_step_ == 0 means "never"
  touched_count_ = 0;
  stats_ = {};
}

void ScmTerrain::set_body(const TriangleMesh& mesh) {
  const std::size_t nv = mesh.vertices.size(), nt = mesh.triangles.size();
  mx_.resize(nv), my_.resize(nv), mz_.resize(nv);
  wx_.assign(nv, 0.0), wy_.assign(nv, 0.0), wz_.assign(nv, 0.0);
  for (std::size_t v = 0; v < nv; ++v) {
    mx_[v] = mesh.vertices[v].x();
    my_[v] = mesh.vertices[v].y();
    mz_[v] = mesh.vertices[v].z();
  }
  ta_.resize(nt), tb_.resize(nt), tc_.resize(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    for (int c = 0; c < 3; ++c) {
      const int idx = mesh.triangles[t][sz(c)];
      if (idx < 0 || sz(idx) >= nv)
        throw InputError("body mesh", "triangles[" + std::to_string(t) + "]",
                         "vertex index " + std::to_string(idx) + " outside [0, " +
                             std::to_string(nv) + ")");
    }
    ta_[t] = mesh.triangles[t][0];
    tb_[t] = mesh.triangles[t][1];
    tc_[t] = mesh.triangles[t][2];
  }
  tnx_.assign(nt, 0.0), tny_.assign(nt, 0.0), tnz_.assign(nt, 0.0);
  tarea_.assign(nt, 0.0), tzmin_.assign(nt, 0.0);
}

// Stage 1: vertices to world; per-triangle lowest z, and unit normal and area of the
// triangles that reach below z = 0 (the rest are skipped by every later stage).
void ScmTerrain::transform(const BodyState& state) {
  const Mat3 r = state.pose.linear();
  const Vec3 t = state.pose.translation();
  origin_ = t;
  const std::size_t nv = mx_.size();
  for (std::size_t v = 0; v < nv; ++v) {
    wx_[v] = r(0, 0) * mx_[v] + r(0, 1) * my_[v] + r(0, 2) * mz_[v] + t.x();
    wy_[v] = r(1, 0) * mx_[v] + r(1, 1) * my_[v] + r(1, 2) * mz_[v] + t.y();
    wz_[v] = r(2, 0) * mx_[v] + r(2, 1) * my_[v] + r(2, 2) * mz_[v] + t.z();
  }
  const std::size_t nt = ta_.size();
  for (std::size_t k = 0; k < nt; ++k) {
    const auto a = sz(ta_[k]), b = sz(tb_[k]), c = sz(tc_[k]);
    tzmin_[k] = std::min({wz_[a], wz_[b], wz_[c]});
    if (tzmin_[k] >= 0.0) continue;  // above the original surface: no later stage reads it
    const double ux = wx_[b] - wx_[a], uy = wy_[b] - wy_[a], uz = wz_[b] - wz_[a];
    const double vx = wx_[c] - wx_[a], vy = wy_[c] - wy_[a], vz = wz_[c] - wz_[a];
    const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
    const double inv = len > 0.0 ? 1.0 / len : 0.0;
    tnx_[k] = nx * inv;
    tny_[k] = ny * inv;
    tnz_[k] = nz * inv;
    tarea_[k] = 0.5 * len;
  }
}

// Stage 2: z-buffer of the body's lower surface. For a closed mesh the first surface a
// vertical ray from below meets is a downward-facing triangle, so rasterising only those
// (barycentric interpolation of z at each node inside the projected triangle) gives the
// exact ray–mesh hit of every node, touching only the cells under the submerged part.
void ScmTerrain::rasterize() {
  if (++epoch_ == 0) {  // wrapped: invalidate every stamp
    std::fill(stamp_.begin(), stamp_.end(), 0u);
    epoch_ = 1;
  }
  touched_count_ = 0;
  int rasterized = 0;
  const double surface_top = 0.0;  // node heights never exceed the original surface
  const std::size_t nt = ta_.size();
  for (std::size_t k = 0; k < nt; ++k) {
    if (!(tnz_[k] < kDownNormalZ) || tzmin_[k] >= surface_top) continue;
    const auto a = sz(ta_[k]), b = sz(tb_[k]), c = sz(tc_[k]);
    const double ax = wx_[a], ay = wy_[a], az = wz_[a];
    const double bx = wx_[b], by = wy_[b], bz = wz_[b];
    const double cx = wx_[c], cy = wy_[c], cz = wz_[c];
    const double area2 = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay);
    if (area2 == 0.0) continue;
    const double inv_area2 = 1.0 / area2;
    const int i0 = std::max(0, static_cast<int>(std::ceil((std::min({ax, bx, cx}) - x0_) * inv_spacing_)));
    const int i1 = std::min(nx_ - 1, static_cast<int>(std::floor((std::max({ax, bx, cx}) - x0_) * inv_spacing_)));
    const int j0 = std::max(0, static_cast<int>(std::ceil((std::min({ay, by, cy}) - y0_) * inv_spacing_)));
    const int j1 = std::min(ny_ - 1, static_cast<int>(std::floor((std::max({ay, by, cy}) - y0_) * inv_spacing_)));
    if (i0 > i1 || j0 > j1) continue;
    ++rasterized;
    for (int j = j0; j <= j1; ++j) {
      const double py = y0_ + j * grid_.spacing_m;
      for (int i = i0; i <= i1; ++i) {
        const double px = x0_ + i * grid_.spacing_m;
        // Barycentric weights of p in the projected triangle.
        const double w0 = ((bx - px) * (cy - py) - (cx - px) * (by - py)) * inv_area2;
        const double w1 = ((cx - px) * (ay - py) - (ax - px) * (cy - py)) * inv_area2;
        const double w2 = 1.0 - w0 - w1;
        if (w0 < -kEdgeEps || w1 < -kEdgeEps || w2 < -kEdgeEps) continue;
        const double z = w0 * az + w1 * bz + w2 * cz;
        const std::size_t n = sz(j * nx_ + i);
        if (stamp_[n] != epoch_) {
          stamp_[n] = epoch_;
          zbody_[n] = z;
          touched_[sz(touched_count_++)] = static_cast<std::int32_t>(n);
        } else if (z < zbody_[n]) {
          zbody_[n] = z;
        }
      }
    }
  }
  stats_.triangles_rasterized = rasterized;
  stats_.touched_nodes = touched_count_;
}

// Stage 3: a node is in contact when the body's lower surface is below the plastic
// surface, i.e. the elastic trial K_e·(s − s_plastic) is positive (s = −z_body).
void ScmTerrain::classify() {
  int contacts = 0;
  for (int q = 0; q < touched_count_; ++q) {
    const std::size_t n = sz(touched_[sz(q)]);
    const bool contact = -zbody_[n] > s_plastic_[n];
    patch_[n] = contact ? -2 : -1;  // −2: contact, not yet assigned to a patch
    contacts += contact ? 1 : 0;
  }
  stats_.contact_nodes = contacts;
}

// Stage 4: patches of contact nodes (8-connected flood fill) and their size b from
// 1/b = perimeter / (2·area) (REFERENCES.md, Soil 3: square W → b = W/2, circle → radius,
// long strip → width). Area = nodes·δ² (what carries the load); the perimeter is the length
// of the marching-squares contour through the mid-edges of boundary cells, which, unlike a
// 4-connected staircase count (√2 too long at 45°), converges for edges at any angle.
// An N×N square gives 4Nδ − 4(1 − 1/√2)δ, i.e. b = (W/2)(1 + 0.29/N).
void ScmTerrain::patches() {
  int npatch = 0;
  double best_area = 0.0;
  stats_.last_patch_b_m = 0.0;
  auto inside = [&](int i, int j) {
    if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return false;
    const std::size_t n = sz(j * nx_ + i);
    return stamp_[n] == epoch_ && patch_[n] != -1;
  };
  const double diag = grid_.spacing_m * std::sqrt(0.5);
  for (int q = 0; q < touched_count_; ++q) {
    const int seed = touched_[sz(q)];
    if (patch_[sz(seed)] != -2) continue;
    const int id = npatch++;
    // Breadth-first fill; stack_ holds the patch's nodes in [0, tail).
    int head = 0, tail = 0;
    stack_[sz(tail++)] = seed;
    patch_[sz(seed)] = id;
    while (head < tail) {
      const int n = stack_[sz(head++)];
      const int i = n % nx_, j = n / nx_;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          if ((di == 0 && dj == 0) || !inside(i + di, j + dj)) continue;
          const int m = (j + dj) * nx_ + (i + di);
          if (patch_[sz(m)] == -2) {
            patch_[sz(m)] = id;
            stack_[sz(tail++)] = m;
          }
        }
    }
    // Contour length: each 2×2 cell once, counted by its first inside corner (ll, lr, ul, ur).
    double perimeter = 0.0;
    for (int q2 = 0; q2 < tail; ++q2) {
      const int n = stack_[sz(q2)];
      const int i = n % nx_, j = n / nx_;
      for (int corner = 0; corner < 4; ++corner) {
        const int ci = i - (corner & 1), cj = j - (corner >> 1);  // cell's lower-left node
        const bool in[4] = {inside(ci, cj), inside(ci + 1, cj), inside(ci, cj + 1),
                            inside(ci + 1, cj + 1)};
        int first = 0;
        while (!in[first]) ++first;
        if (first != corner) continue;
        const int count = int(in[0]) + int(in[1]) + int(in[2]) + int(in[3]);
        if (count == 1 || count == 3) perimeter += diag;
        else if (count == 2) perimeter += (in[0] == in[3]) ? 2.0 * diag : grid_.spacing_m;
      }
    }
    const double area = tail * node_area_;
    const double inv_b = perimeter / (2.0 * area);
    patch_inv_b_[sz(id)] = inv_b;
    if (area > best_area) {
      best_area = area;
      stats_.last_patch_b_m = 1.0 / inv_b;
    }
  }
  stats_.patches = npatch;
}

// Stage 5: SCM pressure and shear per contact node (REFERENCES.md, Soil 2–6).
void ScmTerrain::forces(const BodyState& state, double dt_s, Wrench& wrench) {
  const SoilParams& p = params_;
  const double ke = p.elastic_modulus_pa_per_m;
  const Vec3& v0 = state.linear_velocity_mps;
  const Vec3& w = state.angular_velocity_radps;
  double fx = 0, fy = 0, fz = 0, mx = 0, my = 0, mz = 0;
  double max_p = 0.0, max_s = 0.0, area = 0.0;
  for (int q = 0; q < touched_count_; ++q) {
    const std::size_t n = sz(touched_[sz(q)]);
    const int id = patch_[n];
    if (id < 0) continue;
    const double s = -zbody_[n];
    // Elastic trial; Bekker yield p = (k_c/b + k_φ)·sⁿ (Bekker 1969; Wong eq. 2.1).
    double sigma = ke * (s - s_plastic_[n]);
    if (sigma > sigma_yield_[n]) {
      const double bekker = (p.k_c * patch_inv_b_[sz(id)] + p.k_phi) * std::pow(s, p.n);
      if (bekker < sigma) {
        sigma = bekker;
        s_plastic_[n] = s - sigma / ke;  // plastic flow: surface follows
      }
      sigma_yield_[n] = sigma;
    }
    const double px = x0_ + (static_cast<int>(n) % nx_) * grid_.spacing_m;
    const double py = y0_ + (static_cast<int>(n) / nx_) * grid_.spacing_m;
    const double pz = zbody_[n];
    const double rx = px - origin_.x(), ry = py - origin_.y(), rz = pz - origin_.z();
    // Body velocity at the node: v = v0 + ω × r.
    const double vx = v0.x() + w.y() * rz - w.z() * ry;
    const double vy = v0.y() + w.z() * rx - w.x() * rz;
    const double vz = v0.z() + w.x() * ry - w.y() * rx;
    sigma = std::max(0.0, sigma - p.damping_pa_s_per_m * vz);  // damping σ −= R·v_n
    // Janosi–Hanamoto shear (Janosi & Hanamoto 1961): τ = τ_max(1 − e^(−j/K)),
    // τ_max = c + σ·tan φ (Mohr–Coulomb); slip j restarts when contact was lost.
    if (last_contact_step_[n] + 1 != step_index_) slip_[n] = 0.0;
    const double vt = std::sqrt(vx * vx + vy * vy);
    slip_[n] += vt * dt_s;
    double tx = 0.0, ty = 0.0;
    if (vt > 1e-12) {
      const double tau = (p.cohesion_pa + sigma * tan_phi_) *
                         (1.0 - std::exp(-slip_[n] / p.shear_modulus_m));
      tx = -tau * vx / vt;
      ty = -tau * vy / vt;
    }
    const double Fx = node_area_ * tx, Fy = node_area_ * ty, Fz = node_area_ * sigma;
    fx += Fx, fy += Fy, fz += Fz;
    mx += ry * Fz - rz * Fy;
    my += rz * Fx - rx * Fz;
    mz += rx * Fy - ry * Fx;
    sigma_[n] = sigma;
    last_contact_step_[n] = step_index_;
    max_p = std::max(max_p, sigma);
    max_s = std::max(max_s, s);
    area += node_area_;
  }
  wrench.force_n += Vec3(fx, fy, fz);
  wrench.torque_nm += Vec3(mx, my, mz);
  stats_.max_pressure_pa = max_p;
  stats_.max_sinkage_m = max_s;
  stats_.contact_area_m2 = area;
}

// Stage 6 (not part of SCM, which loads downward faces only): Rankine passive earth
// pressure on submerged faces moving into the soil (Terzaghi 1943; Wong ch. 2.6 bulldozing),
//   p(d) = γ·d·K_p + 2·c·√K_p,  K_p = tan²(45° + φ/2),
// acting on the horizontal part of the face normal, ramped in by tanh(v_n / 5 mm/s).
// p is linear in depth, so ∫p dA = A·p(d_centroid) over the part below z = 0: exact.
void ScmTerrain::lateral(const BodyState& state, Wrench& wrench) {
  const SoilParams& p = params_;
  const double kp = std::pow(std::tan(units::deg_to_rad(45.0 + 0.5 * p.friction_angle_deg)), 2);
  const double gamma = p.density_kg_per_m3 * units::kGravity;
  const double c_term = 2.0 * p.cohesion_pa * std::sqrt(kp);
  const Vec3& v0 = state.linear_velocity_mps;
  const Vec3& w = state.angular_velocity_radps;
  Vec3 f = Vec3::Zero(), m = Vec3::Zero();
  const std::size_t nt = ta_.size();
  for (std::size_t k = 0; k < nt; ++k) {
    if (tzmin_[k] >= 0.0) continue;
    const double hx = tnx_[k], hy = tny_[k];
    const double h2 = hx * hx + hy * hy;
    if (h2 < 1e-12) continue;
    // Clip the triangle to z ≤ 0 (Sutherland–Hodgman against one plane, ≤ 4 vertices).
    const std::size_t idx[3] = {sz(ta_[k]), sz(tb_[k]), sz(tc_[k])};
    Vec3 poly[4];
    int np = 0;
    for (int e = 0; e < 3; ++e) {
      const Vec3 a(wx_[idx[e]], wy_[idx[e]], wz_[idx[e]]);
      const std::size_t nb = idx[(e + 1) % 3];
      const Vec3 b(wx_[nb], wy_[nb], wz_[nb]);
      if (a.z() <= 0.0) poly[np++] = a;
      if ((a.z() <= 0.0) != (b.z() <= 0.0)) {
        const double t = a.z() / (a.z() - b.z());
        poly[np++] = a + t * (b - a);
      }
    }
    if (np < 3) continue;
    double area = 0.0;
    Vec3 centroid = Vec3::Zero();
    for (int e = 1; e + 1 < np; ++e) {
      const double ak = 0.5 * (poly[e] - poly[0]).cross(poly[e + 1] - poly[0]).norm();
      area += ak;
      centroid += ak * (poly[0] + poly[e] + poly[e + 1]) / 3.0;
    }
    if (area <= 0.0) continue;
    centroid /= area;
    const Vec3 r = centroid - origin_;
    const Vec3 v = v0 + w.cross(r);
    const double inv_h = 1.0 / std::sqrt(h2);
    const double vn = (v.x() * hx + v.y() * hy) * inv_h;
    if (vn <= 0.0) continue;
    const double pressure = (gamma * kp * (-centroid.z()) + c_term) * std::tanh(vn / kLateralRefSpeed);
    const Vec3 fk(-pressure * area * hx, -pressure * area * hy, 0.0);
    f += fk;
    m += r.cross(fk);
  }
  wrench.force_n += f;
  wrench.torque_nm += m;
}

StepStatus ScmTerrain::step(const BodyState& state, double dt_s, Wrench& wrench) {
  wrench = Wrench{};
  ++step_index_;
  if (profiling_) {
    using clock = std::chrono::steady_clock;
    auto t0 = clock::now();
    auto lap = [&t0](double& acc) {
      const auto t1 = clock::now();
      acc += std::chrono::duration<double>(t1 - t0).count();
      t0 = t1;
    };
    transform(state), lap(times_.transform_s);
    rasterize(), lap(times_.rasterize_s);
    classify(), lap(times_.classify_s);
    patches(), lap(times_.patches_s);
    forces(state, dt_s, wrench), lap(times_.forces_s);
    if (params_.lateral_resistance) lateral(state, wrench), lap(times_.lateral_s);
    ++times_.steps;
  } else {
    transform(state);
    rasterize();
    classify();
    patches();
    forces(state, dt_s, wrench);
    if (params_.lateral_resistance) lateral(state, wrench);
  }
  StepStatus st;
  if (!wrench.force_n.allFinite() || !wrench.torque_nm.allFinite()) {
    st.ok = false;
    st.reason = "soil: non-finite contact wrench (body pose or velocity not finite?)";
  }
  return st;
}

bool ScmTerrain::height_field(HeightField& out) const {
  out.nx = nx_;
  out.ny = ny_;
  out.x0_m = x0_;
  out.y0_m = y0_;
  out.spacing_m = grid_.spacing_m;
  const std::size_t n = s_plastic_.size();
  out.height_m.resize(n);
  out.pressure_pa.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const bool now = last_contact_step_[k] == step_index_;
    out.pressure_pa[k] = now ? sigma_[k] : 0.0;
    // Under the body the surface is at the body (plastic + elastic sinkage).
    out.height_m[k] = now ? std::min(-s_plastic_[k], zbody_[k]) : -s_plastic_[k];
  }
  return true;
}

double ScmTerrain::max_plastic_sinkage_m() const {
  return *std::max_element(s_plastic_.begin(), s_plastic_.end());
}

double ScmTerrain::total_plastic_volume_m3() const {
  double v = 0.0;
  for (double s : s_plastic_) v += s;
  return v * node_area_;
}

}  // namespace tarsus::soil
