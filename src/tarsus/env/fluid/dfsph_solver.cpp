#include "tarsus/env/fluid/dfsph_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

#include "tarsus/core/core_share.hpp"

namespace tarsus::fluid {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

inline std::size_t sz(std::int64_t i) { return static_cast<std::size_t>(i); }

// Up to kChunk points of a cell row closer than the support, in row order.
constexpr int kChunk = 64;
struct Candidates {
  std::int32_t s[kChunk];
  double dx[kChunk], dy[kChunk], dz[kChunk], r2[kChunk];
  double w[kChunk], g[kChunk];  // W(r) and ∇W/r of each (kernel_values)
};

// W and ∇W/r of the first m candidates, branch-free: built for AVX2 (4 per vector) and for
// the x86-64 baseline (2) and picked when the program loads; the same IEEE operations in
// the same order as CubicSplineKernel::W and grad_factor either way (no fused
// multiply-add: -ffp-contract=off), so the same bits.
[[gnu::target_clones("avx2", "default")]]
void kernel_values(const CubicSplineKernel& kernel, int m, Candidates& c) {
#pragma omp simd
  for (int k = 0; k < m; ++k) kernel.w_and_grad(std::sqrt(c.r2[k]), c.w[k], c.g[k]);
}

// Writes every point s of [s0, s1) (at most kChunk) to the next slot and advances past it
// only when r² < h2: the points within the support, in order, with no branch on the test.
inline int within_support(double xi, double yi, double zi, const double* x, const double* y,
                          const double* z, std::int32_t s0, std::int32_t s1, double h2,
                          Candidates& c) {
  int m = 0;
  for (std::int32_t s = s0; s < s1; ++s) {
    const double dx = xi - x[sz(s)], dy = yi - y[sz(s)], dz = zi - z[sz(s)];
    const double r2 = dx * dx + dy * dy + dz * dz;
    c.s[m] = s;
    c.dx[m] = dx;
    c.dy[m] = dy;
    c.dz[m] = dz;
    c.r2[m] = r2;
    m += r2 < h2 ? 1 : 0;
  }
  return m;
}

}  // namespace

// ---------------------------------------------------------------------------------------
// CellGrid

void CellGrid::init(const Vec3& lo, const Vec3& hi, double cell_m) {
  lo_ = lo;
  inv_cell_ = 1.0 / cell_m;
  cell_m_ = cell_m;
  nx_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) * inv_cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) * inv_cell_)));
  nz_ = std::max(1, static_cast<int>(std::ceil((hi.z() - lo.z()) * inv_cell_)));
  start_.assign(sz(std::int64_t{nx_} * ny_ * nz_ + 1), 0);
}

void CellGrid::reserve(std::size_t n) {
  cell_.reserve(n);
  sorted_.reserve(n);
}

void CellGrid::cell_coords(double x, double y, double z, int& i, int& j, int& k) const {
  auto clampi = [](double v, int n) {
    const int c = static_cast<int>(std::floor(v));
    return c < 0 ? 0 : (c >= n ? n - 1 : c);
  };
  i = clampi((x - lo_.x()) * inv_cell_, nx_);
  j = clampi((y - lo_.y()) * inv_cell_, ny_);
  k = clampi((z - lo_.z()) * inv_cell_, nz_);
}

int CellGrid::cell_of(double x, double y, double z) const {
  int i, j, k;
  cell_coords(x, y, z, i, j, k);
  return index(i, j, k);
}

void CellGrid::build(const double* x, const double* y, const double* z, std::size_t n) {
  cell_.resize(n);
  sorted_.resize(n);
  std::fill(start_.begin(), start_.end(), 0);
  for (std::size_t p = 0; p < n; ++p) {
    const int c = cell_of(x[p], y[p], z[p]);
    cell_[p] = c;
    ++start_[sz(c) + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  // Stable scatter: within a cell, points keep index order (deterministic neighbour order).
  for (std::size_t p = 0; p < n; ++p) {
    const std::size_t c = sz(cell_[p]);
    sorted_[sz(start_[c])] = static_cast<std::int32_t>(p);
    ++start_[c];
  }
  for (std::size_t c = start_.size() - 1; c > 0; --c) start_[c] = start_[c - 1];
  start_[0] = 0;
}

double lattice_sum(double support_m, double spacing_m, bool plane) {
  const CubicSplineKernel kernel(support_m);
  const int reach = static_cast<int>(std::ceil(support_m / spacing_m));
  double sum = 0.0;
  for (int a = -reach; a <= reach; ++a)
    for (int b = -reach; b <= reach; ++b)
      for (int c = plane ? 0 : -reach; c <= (plane ? 0 : reach); ++c)
        sum += kernel.W(spacing_m * std::sqrt(static_cast<double>(a * a + b * b + c * c)));
  return sum;
}

std::vector<double> akinci_volumes(const std::vector<Vec3>& pts, double support_m,
                                   double spacing_m) {
  const CubicSplineKernel kernel(support_m);
  const double gamma = lattice_sum(support_m, spacing_m, true) /
                       lattice_sum(support_m, spacing_m, false);
  std::vector<double> vol(pts.size(), 0.0);
  if (pts.empty()) return vol;
  Vec3 lo = pts[0], hi = pts[0];
  for (const Vec3& p : pts) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  std::vector<double> x(pts.size()), y(pts.size()), z(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    x[i] = pts[i].x();
    y[i] = pts[i].y();
    z[i] = pts[i].z();
  }
  CellGrid grid;
  grid.init(lo, hi + Vec3::Constant(support_m), support_m);
  grid.build(x.data(), y.data(), z.data(), pts.size());
  const double h2 = support_m * support_m;
#pragma omp parallel for schedule(static) num_threads(core::omp_team_size())
  for (std::int64_t ii = 0; ii < static_cast<std::int64_t>(pts.size()); ++ii) {
    const std::size_t i = sz(ii);
    int ci, cj, ck;
    grid.cell_coords(x[i], y[i], z[i], ci, cj, ck);
    double sum = 0.0;
    for (int k = std::max(0, ck - 1); k <= std::min(grid.nz() - 1, ck + 1); ++k)
      for (int j = std::max(0, cj - 1); j <= std::min(grid.ny() - 1, cj + 1); ++j)
        for (int i2 = std::max(0, ci - 1); i2 <= std::min(grid.nx() - 1, ci + 1); ++i2) {
          const int c = grid.index(i2, j, k);
          for (std::int32_t s = grid.cell_start(c); s < grid.cell_start(c + 1); ++s) {
            const std::size_t q = sz(grid.sorted()[sz(s)]);
            const double dx = x[i] - x[q], dy = y[i] - y[q], dz = z[i] - z[q];
            const double r2 = dx * dx + dy * dy + dz * dz;
            if (r2 < h2) sum += kernel.W(std::sqrt(r2));
          }
        }
    vol[i] = gamma / sum;  // sum ≥ W(0) > 0 (self)
  }
  return vol;
}

// ---------------------------------------------------------------------------------------
// DfsphSolver: setup

int DfsphSolver::fluid_neighbour_capacity(double s) {
  const double f = std::max(1.0, s / 2.0);
  return static_cast<int>(std::ceil(64.0 * f * f * f / 8.0)) * 8;
}

int DfsphSolver::boundary_neighbour_capacity(double s) {
  const double f = std::max(1.0, s / 2.0);
  return static_cast<int>(std::ceil(48.0 * f * f / 8.0)) * 8;
}

DfsphSolver::DfsphSolver(const FluidParams& params, const Vec3& domain_lo, const Vec3& domain_hi)
    : params_(params), kernel_(params.support_factor * params.spacing_m),
      // The safety net acts at the wall particles' plane (offset behind the fluid's extent).
      lo_(domain_lo - Vec3::Constant(params.boundary_offset * params.spacing_m)),
      hi_(domain_hi + Vec3::Constant(params.boundary_offset * params.spacing_m)) {
  // Particle volume V0 = 1 / Σ_lattice W: a particle inside a cubic lattice of spacing d0
  // is then exactly at rest density (d0³ would give ρ/ρ0 ≈ 1.15 for H = 2 d0 and the column
  // would burst at the first step; SPlisHSPlasH uses 0.8·d0³ for the same reason).
  v0_ = 1.0 / lattice_sum(kernel_.h, params_.spacing_m, false);
  mass_ = params_.density_kg_per_m3 * v0_;
  nu_ = params_.viscosity_pa_s / params_.density_kg_per_m3 + params_.artificial_viscosity_m2_per_s;
  fluid_grid_.init(lo_, hi_, kernel_.h);
  boundary_grid_.init(lo_, hi_, kernel_.h);
  max_fluid_ = fluid_neighbour_capacity(params_.support_factor);
  max_boundary_ = boundary_neighbour_capacity(params_.support_factor);
}

void DfsphSolver::set_fluid(const std::vector<Vec3>& pos) {
  const std::size_t n = pos.size();
  for (auto* v : {&px_, &py_, &pz_, &vx_, &vy_, &vz_, &rho_, &factor_, &adv_, &kappa_,
                  &kappa_sum_, &kappa_density_, &ax_, &ay_, &az_, &jfx_, &jfy_, &jfz_, &jtx_,
                  &jty_, &jtz_})
    v->assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    px_[i] = pos[i].x();
    py_[i] = pos[i].y();
    pz_[i] = pos[i].z();
  }
  touches_body_.assign(n, 0);
  awake_.assign(n, 1);
  surface_z_ = n ? *std::max_element(pz_.begin(), pz_.end()) : 0.0;
  active_.resize(n);
  for (std::size_t i = 0; i < n; ++i) active_[i] = static_cast<std::int32_t>(i);
  for (auto* v : {&sx_, &sy_, &sz__}) v->assign(n, 0.0);
  nf_count_.assign(n, 0);
  nb_count_.assign(n, 0);
  nf_idx_.assign(n * max_fluid_, 0);
  nb_idx_.assign(n * max_boundary_, 0);
  for (auto* v : {&nf_gx_, &nf_gy_, &nf_gz_}) v->assign(n * max_fluid_, 0.0f);
  for (auto* v : {&nb_gx_, &nb_gy_, &nb_gz_}) v->assign(n * max_boundary_, 0.0f);
  fluid_grid_.reserve(n);
}

void DfsphSolver::set_static_boundary(const std::vector<Vec3>& pos) {
  const std::vector<double> vol = akinci_volumes(pos, kernel_.h, params_.spacing_m);
  n_static_ = pos.size();
  static_x_.resize(n_static_);
  static_y_.resize(n_static_);
  static_z_.resize(n_static_);
  static_vol_ = vol;
  for (std::size_t i = 0; i < n_static_; ++i) {
    static_x_[i] = pos[i].x();
    static_y_[i] = pos[i].y();
    static_z_[i] = pos[i].z();
  }
  set_body(body_local_);  // re-sizes the combined arrays
}

void DfsphSolver::set_body(const std::vector<Vec3>& local) {
  if (&local != &body_local_) {
    body_local_ = local;
    body_vol_ = akinci_volumes(body_local_, kernel_.h, params_.spacing_m);
  }
  const std::size_t n = n_static_ + body_local_.size();
  for (auto* v : {&bx_, &by_, &bz_, &bvx_, &bvy_, &bvz_, &bvol_, &sbx_, &sby_, &sbz_})
    v->assign(n, 0.0);
  for (std::size_t i = 0; i < n_static_; ++i) {
    bx_[i] = static_x_[i];
    by_[i] = static_y_[i];
    bz_[i] = static_z_[i];
    bvol_[i] = static_vol_[i];
  }
  n_boundary_active_ = n_static_;
  boundary_grid_.reserve(n);
}

void DfsphSolver::set_body_motion(const Eigen::Isometry3d& pose, const Vec3& v, const Vec3& w) {
  body_pose_ = pose;
  body_v_ = v;
  body_w_ = w;
}

void DfsphSolver::scale_velocities(double f) {
  for (std::size_t i = 0; i < px_.size(); ++i) {
    vx_[i] *= f;
    vy_[i] *= f;
    vz_[i] *= f;
  }
}

std::uint64_t DfsphSolver::state_hash() const {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const std::vector<double>& a) {
    for (double v : a) {
      std::uint64_t bits;
      std::memcpy(&bits, &v, sizeof bits);
      for (int b = 0; b < 8; ++b) {
        h ^= (bits >> (8 * b)) & 0xffu;
        h *= 1099511628211ull;
      }
    }
  };
  for (const auto* a : {&px_, &py_, &pz_, &vx_, &vy_, &vz_}) mix(*a);
  return h;
}

double DfsphSolver::stable_dt() const {
  double vmax2 = 0.0;
  for (std::size_t i = 0; i < px_.size(); ++i)
    vmax2 = std::max(vmax2, vx_[i] * vx_[i] + vy_[i] * vy_[i] + vz_[i] * vz_[i]);
  double vmax = std::sqrt(vmax2);
  if (!body_local_.empty()) {
    double rmax = 0.0;
    for (const Vec3& p : body_local_) rmax = std::max(rmax, p.norm());
    vmax = std::max(vmax, body_v_.norm() + body_w_.norm() * rmax);
  }
  double dt = params_.max_dt_s;
  if (vmax > 0.0) dt = std::min(dt, params_.cfl * params_.spacing_m / vmax);
  // Viscous limit Δt ≤ 0.125 H²/ν (explicit diffusion); inactive for water.
  if (nu_ > 0.0) dt = std::min(dt, 0.125 * kernel_.h * kernel_.h / nu_);
  return std::max(dt, 1e-6);
}

int DfsphSolver::even_steps(double remaining_s, double cap_s) const {
  const double h = std::min(stable_dt(), cap_s);
  return std::max(1, static_cast<int>(std::ceil(remaining_s / h - 1e-9)));
}

double DfsphSolver::even_dt(double remaining_s, double cap_s) const {
  return remaining_s / even_steps(remaining_s, cap_s);
}

// ---------------------------------------------------------------------------------------
// Stages

void DfsphSolver::pose_body() {
  // Body particles at x_b = T·x_local, v_b = v + ω × (x_b − o); culled to the domain + H.
  const Vec3 o = body_pose_.translation();
  const Eigen::Matrix3d rot = body_pose_.linear();
  const double m = kernel_.h;
  std::size_t n = n_static_;
  body_posed_ = !body_local_.empty();
  for (std::size_t k = 0; k < body_local_.size(); ++k) {
    const Vec3 p = o + rot * body_local_[k];
    body_lo_ = k == 0 ? p : body_lo_.cwiseMin(p);
    body_hi_ = k == 0 ? p : body_hi_.cwiseMax(p);
    if (p.x() < lo_.x() - m || p.y() < lo_.y() - m || p.z() < lo_.z() - m ||
        p.x() > hi_.x() + m || p.y() > hi_.y() + m || p.z() > hi_.z() + m)
      continue;
    const Vec3 v = body_v_ + body_w_.cross(p - o);
    bx_[n] = p.x();
    by_[n] = p.y();
    bz_[n] = p.z();
    bvx_[n] = v.x();
    bvy_[n] = v.y();
    bvz_[n] = v.z();
    bvol_[n] = body_vol_[k];
    ++n;
  }
  n_boundary_active_ = n;
  boundary_grid_.build(bx_.data(), by_.data(), bz_.data(), n_boundary_active_);
}

double DfsphSolver::held_kappa(std::size_t i) const {
  return params_.gravity_mps2 * std::max(0.0, surface_z_ - pz_[i]);
}

// The particles solved this step: those inside the body's box grown by the margin (all of
// them without a window or a body). One that leaves the window stops where it is, at rest:
// fluid at rest density for the fluid still solved, counted in its density, held in place
// (no term of its own in α_i), pushing with the hydrostatic pressure of its depth (see
// pressure_solve). One that enters starts from rest with that pressure as its warm start.
void DfsphSolver::update_window() {
  const std::size_t n = px_.size();
  const double m = params_.active_margin_m;
  active_.clear();
  if (m <= 0.0 || !body_posed_) {
    for (std::size_t i = 0; i < n; ++i) {
      awake_[i] = 1;
      active_.push_back(static_cast<std::int32_t>(i));
    }
  } else {
    const Vec3 lo = body_lo_ - Vec3::Constant(m), hi = body_hi_ + Vec3::Constant(m);
    for (std::size_t i = 0; i < n; ++i) {
      const bool in = px_[i] >= lo.x() && px_[i] <= hi.x() && py_[i] >= lo.y() &&
                      py_[i] <= hi.y() && pz_[i] >= lo.z() && pz_[i] <= hi.z();
      if (!in && awake_[i]) {  // held from now on, where it stands: its κ stays valid
        vx_[i] = vy_[i] = vz_[i] = 0.0;
        kappa_[i] = 0.0;
        kappa_density_[i] = held_kappa(i);  // also its warm start when it enters again
        touches_body_[i] = 0;
      }
      awake_[i] = in ? 1 : 0;
      if (in) active_.push_back(static_cast<std::int32_t>(i));
    }
  }
  stats_.active = static_cast<int>(active_.size());
}

// Neighbour lists and density in one sweep. The grids' points are gathered in cell order
// (sx_/sbx_ …), so the three cells i−1, i, i+1 of a row are one contiguous range: 9 ranges
// per particle instead of 27 cells, read sequentially. Within a cell points keep index order,
// so the lists (and every sum over them) are in the same order as a cell-by-cell scan.
void DfsphSolver::find_neighbours() {
  const std::size_t n = px_.size();
  fluid_grid_.build(px_.data(), py_.data(), pz_.data(), n);
  const std::vector<std::int32_t>& fs = fluid_grid_.sorted();
  for (std::size_t s = 0; s < n; ++s) {
    const std::size_t q = sz(fs[s]);
    sx_[s] = px_[q];
    sy_[s] = py_[q];
    sz__[s] = pz_[q];
  }
  const std::vector<std::int32_t>& bs = boundary_grid_.sorted();
  for (std::size_t s = 0; s < n_boundary_active_; ++s) {
    const std::size_t q = sz(bs[s]);
    sbx_[s] = bx_[q];
    sby_[s] = by_[q];
    sbz_[s] = bz_[q];
  }
  const double h2 = kernel_.h * kernel_.h;
  const double w0 = kernel_.W0();
  const CellGrid& fg = fluid_grid_;
  const CellGrid& bg = boundary_grid_;
  int truncated = 0;
  const std::int64_t na = static_cast<std::int64_t>(active_.size());
  const std::uint8_t* awake = awake_.data();
  // A row, or its first or last cell, whose nearest face is at least the support away
  // holds no neighbour and is not scanned: ~¼ fewer candidates, the same list. The bound
  // is conservative: each face distance is shortened by 1e-9 H (a point's cell comes from a
  // rounded product) and the threshold is H²(1 + 1e-9), so a point skipped would have
  // failed r² < H² too. Only faces between two cells are used, which hold also for the
  // edge cells' clamped points.
  const double eps = 1e-9 * kernel_.h, h2_skip = h2 * (1.0 + 1e-9);
#pragma omp parallel num_threads(core::omp_team_size()) reduction(+ : truncated)
  {
  Candidates cand;
  std::vector<double> bw(sz(max_boundary_));  // W of each boundary neighbour, for the density
#pragma omp for schedule(static)
  for (std::int64_t a = 0; a < na; ++a) {
    const std::size_t i = sz(active_[sz(a)]);
    const double xi = px_[i], yi = py_[i], zi = pz_[i];
    int ci, cj, ck;
    fg.cell_coords(xi, yi, zi, ci, cj, ck);
    const int i_lo = std::max(0, ci - 1), i_hi = std::min(fg.nx() - 1, ci + 1);
    auto gap = [eps](double d) { return std::max(0.0, d - eps); };
    const double dxl = gap(xi - fg.face_x(ci)), dxh = gap(fg.face_x(ci + 1) - xi);
    const double dyl = gap(yi - fg.face_y(cj)), dyh = gap(fg.face_y(cj + 1) - yi);
    const double dzl = gap(zi - fg.face_z(ck)), dzh = gap(fg.face_z(ck + 1) - zi);
    const std::size_t fbase = i * max_fluid_, bbase = i * max_boundary_;
    int nf = 0, nb = 0;
    bool over = false;
    // Density ρ_i/ρ0 and the sums of the DFSPH factor over the fluid neighbours.
    double d = v0_ * w0;
    double gx = 0, gy = 0, gz = 0, s2 = 0;
    for (int k = std::max(0, ck - 1); k <= std::min(fg.nz() - 1, ck + 1); ++k)
      for (int j = std::max(0, cj - 1); j <= std::min(fg.ny() - 1, cj + 1); ++j) {
        const double ez = k < ck ? dzl : (k > ck ? dzh : 0.0);
        const double ey = j < cj ? dyl : (j > cj ? dyh : 0.0);
        const double eyz2 = ey * ey + ez * ez;
        if (eyz2 >= h2_skip) continue;
        const int r_lo = (ci > i_lo && dxl * dxl + eyz2 >= h2_skip) ? ci : i_lo;
        const int r_hi = (ci < i_hi && dxh * dxh + eyz2 >= h2_skip) ? ci : i_hi;
        const int c0 = fg.index(r_lo, j, k), c1 = fg.index(r_hi, j, k) + 1;
        const std::int32_t row_end = fg.cell_start(c1);
        for (std::int32_t s0 = fg.cell_start(c0); s0 < row_end; s0 += kChunk) {
          // Candidates within the support, kept in order without a branch per candidate
          // (only ~1 in 6 of the row's points is a neighbour, and a mispredicted branch
          // cost more than the distance itself).
          const int m = within_support(xi, yi, zi, sx_.data(), sy_.data(), sz__.data(), s0,
                                       std::min(row_end, s0 + kChunk), h2, cand);
          kernel_values(kernel_, m, cand);
          for (int c = 0; c < m; ++c) {
            const std::int32_t s = cand.s[c];
            const double dx = cand.dx[c], dy = cand.dy[c], dz = cand.dz[c];
            const std::int32_t q = fs[sz(s)];
            if (sz(q) == i) continue;
            if (nf == max_fluid_) {
              over = true;
              continue;
            }
            const double g = cand.g[c];
            const float fx = static_cast<float>(g * dx), fy = static_cast<float>(g * dy),
                        fz = static_cast<float>(g * dz);
            nf_idx_[fbase + sz(nf)] = q;
            nf_gx_[fbase + sz(nf)] = fx;
            nf_gy_[fbase + sz(nf)] = fy;
            nf_gz_[fbase + sz(nf)] = fz;
            ++nf;
            d += v0_ * cand.w[c];
            const double ax = v0_ * fx, ay = v0_ * fy, az = v0_ * fz;
            gx += ax;
            gy += ay;
            gz += az;
            // A held neighbour does not respond to κ_i (as a boundary particle).
            s2 += awake[q] ? ax * ax + ay * ay + az * az : 0.0;
          }
        }
        const int b0 = bg.index(r_lo, j, k), b1 = bg.index(r_hi, j, k) + 1;
        const std::int32_t brow_end = bg.cell_start(b1);
        for (std::int32_t s0 = bg.cell_start(b0); s0 < brow_end; s0 += kChunk) {
          const int m = within_support(xi, yi, zi, sbx_.data(), sby_.data(), sbz_.data(), s0,
                                       std::min(brow_end, s0 + kChunk), h2, cand);
          kernel_values(kernel_, m, cand);
          for (int c = 0; c < m; ++c) {
            if (nb == max_boundary_) {
              over = true;
              continue;
            }
            const double g = cand.g[c];
            nb_idx_[bbase + sz(nb)] = bs[sz(cand.s[c])];
            nb_gx_[bbase + sz(nb)] = static_cast<float>(g * cand.dx[c]);
            nb_gy_[bbase + sz(nb)] = static_cast<float>(g * cand.dy[c]);
            nb_gz_[bbase + sz(nb)] = static_cast<float>(g * cand.dz[c]);
            bw[sz(nb)] = cand.w[c];
            ++nb;
          }
        }
      }
    // Boundary part of the density and factor (after the fluid part, as Σ_j then Σ_b).
    std::uint8_t touches = 0;
    for (int k = 0; k < nb; ++k) {
      const std::size_t q = sz(nb_idx_[bbase + sz(k)]);
      d += bvol_[q] * bw[sz(k)];
      gx += bvol_[q] * nb_gx_[bbase + sz(k)];
      gy += bvol_[q] * nb_gy_[bbase + sz(k)];
      gz += bvol_[q] * nb_gz_[bbase + sz(k)];
      if (q >= n_static_) touches = 1;  // sees the body: its impulse is gathered here
    }
    rho_[i] = d;
    // α_i = 1 / (|Σ V∇W|² + Σ |V0∇W_ij|²)  (Bender & Koschier 2017, eq. 11 with volumes)
    const double denom = gx * gx + gy * gy + gz * gz + s2;
    factor_[i] = denom > 1e-9 ? 1.0 / denom : 0.0;
    touches_body_[i] = touches;
    nf_count_[i] = nf;
    nb_count_[i] = nb;
    truncated += over ? 1 : 0;
  }
  }
  stats_.truncated_neighbours = truncated;
}

// adv_i = Σ_j V0 (v_i − v_j)·∇W_ij + Σ_b V_b (v_i − v_b)·∇W_ib   (= −(Dρ/Dt)/ρ0·(−1))
void DfsphSolver::divergence_advection() {
  const std::int64_t na = static_cast<std::int64_t>(active_.size());
#pragma omp parallel for schedule(static) num_threads(core::omp_team_size())
  for (std::int64_t a = 0; a < na; ++a) {
    const std::size_t i = sz(active_[sz(a)]);
    const std::size_t fbase = i * max_fluid_, bbase = i * max_boundary_;
    double s = 0.0;
    for (int k = 0; k < nf_count_[i]; ++k) {
      const std::size_t q = sz(nf_idx_[fbase + sz(k)]);
      s += v0_ * ((vx_[i] - vx_[q]) * nf_gx_[fbase + sz(k)] +
                  (vy_[i] - vy_[q]) * nf_gy_[fbase + sz(k)] +
                  (vz_[i] - vz_[q]) * nf_gz_[fbase + sz(k)]);
    }
    for (int k = 0; k < nb_count_[i]; ++k) {
      const std::size_t q = sz(nb_idx_[bbase + sz(k)]);
      s += bvol_[q] * ((vx_[i] - bvx_[q]) * nb_gx_[bbase + sz(k)] +
                       (vy_[i] - bvy_[q]) * nb_gy_[bbase + sz(k)] +
                       (vz_[i] - bvz_[q]) * nb_gz_[bbase + sz(k)]);
    }
    adv_[i] = s;
  }
}

void DfsphSolver::density_advection(double dt) {
  divergence_advection();
  // ρ*_i/ρ0 = ρ_i/ρ0 + Δt·Dρ/Dt/ρ0, only compression is corrected (free surface).
  for (const std::int32_t i : active_) adv_[sz(i)] = std::max(rho_[sz(i)] + dt * adv_[sz(i)], 1.0) - 1.0;
}

// Velocity update Δv_i = −Δt [Σ_j V0 (κ_i + κ_j) ∇W_ij + Σ_b V_b κ_i ∇W_ib]; the opposite
// of the body part is the fluid's impulse on the body (Akinci 2012).
void DfsphSolver::apply_kappa(double dt) {
  const std::int64_t na = static_cast<std::int64_t>(active_.size());
  const Vec3 o = body_pose_.translation();
#pragma omp parallel for schedule(static) num_threads(core::omp_team_size())
  for (std::int64_t a = 0; a < na; ++a) {
    const std::size_t i = sz(active_[sz(a)]);
    const std::size_t fbase = i * max_fluid_, bbase = i * max_boundary_;
    const double ki = kappa_[i];
    double sx = 0, sy = 0, sz_ = 0;
    for (int k = 0; k < nf_count_[i]; ++k) {
      const std::size_t q = sz(nf_idx_[fbase + sz(k)]);
      const double c = v0_ * (ki + kappa_[q]);
      sx += c * nf_gx_[fbase + sz(k)];
      sy += c * nf_gy_[fbase + sz(k)];
      sz_ += c * nf_gz_[fbase + sz(k)];
    }
    if (ki != 0.0) {
      for (int k = 0; k < nb_count_[i]; ++k) {
        const std::size_t q = sz(nb_idx_[bbase + sz(k)]);
        const double c = bvol_[q] * ki;
        const double fx = c * nb_gx_[bbase + sz(k)], fy = c * nb_gy_[bbase + sz(k)],
                     fz = c * nb_gz_[bbase + sz(k)];
        sx += fx;
        sy += fy;
        sz_ += fz;
        if (q >= n_static_) {
          // Impulse on the body: +m Δt V_b κ_i ∇W_ib, moment about the body origin.
          const double jx = mass_ * dt * fx, jy = mass_ * dt * fy, jz = mass_ * dt * fz;
          const double rx = bx_[q] - o.x(), ry = by_[q] - o.y(), rz = bz_[q] - o.z();
          jfx_[i] += jx;
          jfy_[i] += jy;
          jfz_[i] += jz;
          jtx_[i] += ry * jz - rz * jy;
          jty_[i] += rz * jx - rx * jz;
          jtz_[i] += rx * jy - ry * jx;
        }
      }
    }
    vx_[i] -= dt * sx;
    vy_[i] -= dt * sy;
    vz_[i] -= dt * sz_;
  }
}

void DfsphSolver::divergence_solve(double dt) {
  const std::size_t n = active_.size();
  divergence_advection();
  // Too few neighbours (free surface, spray): no divergence correction (as SPlisHSPlasH).
  auto clamp_adv = [&] {
    for (const std::int32_t i : active_)
      adv_[sz(i)] = (nf_count_[sz(i)] + nb_count_[sz(i)] < 20) ? 0.0 : std::max(adv_[sz(i)], 0.0);
  };
  clamp_adv();
  const int max_it = static_cast<int>(params_.max_iterations);
  int it = 0;
  double err = 0.0;
  for (; it < max_it; ++it) {
    err = 0.0;
    for (const std::int32_t i : active_) err += adv_[sz(i)];
    err = n ? dt * err / static_cast<double>(n) : 0.0;
    if (err <= params_.divergence_tolerance && it >= 1) break;
    // κ^v_i = (Dρ/Dt)_i α_i / Δt  (Alg. 2)
    for (const std::int32_t ii : active_) {
      const std::size_t i = sz(ii);
      kappa_[i] = adv_[i] * factor_[i] / dt;
      kappa_sum_[i] += kappa_[i];
    }
    apply_kappa(dt);
    divergence_advection();
    clamp_adv();
  }
  stats_.divergence_iterations = it;
  stats_.divergence_error = err;
}

void DfsphSolver::non_pressure_forces(double dt) {
  const std::int64_t na = static_cast<std::int64_t>(active_.size());
  // Laminar viscosity (Morris et al. 1997 / Monaghan 2005): a_i = 2(d+2)ν Σ_j V_j
  // (v_ij·x_ij)/(|x_ij|² + 0.01H²) ∇W_ij, d = 3; boundary terms with v_b (no slip).
  // Walls and body see the same ν: at d0 = 5 mm their boundary layer is unresolved and
  // this term stands in for its friction (without it the dam-break front runs ~15 % ahead).
  const double c_visc = 10.0 * nu_;
  const double eps = 0.01 * kernel_.h * kernel_.h;
  const double g = params_.gravity_mps2;
  const Vec3 o = body_pose_.translation();
#pragma omp parallel for schedule(static) num_threads(core::omp_team_size())
  for (std::int64_t a = 0; a < na; ++a) {
    const std::size_t i = sz(active_[sz(a)]);
    const std::size_t fbase = i * max_fluid_, bbase = i * max_boundary_;
    double ax = 0, ay = 0, az = -g;
    if (c_visc > 0.0) {
      for (int k = 0; k < nf_count_[i]; ++k) {
        const std::size_t q = sz(nf_idx_[fbase + sz(k)]);
        const double dx = px_[i] - px_[q], dy = py_[i] - py_[q], dz = pz_[i] - pz_[q];
        const double dvx = vx_[i] - vx_[q], dvy = vy_[i] - vy_[q], dvz = vz_[i] - vz_[q];
        const double c = c_visc * v0_ * (dvx * dx + dvy * dy + dvz * dz) /
                         (dx * dx + dy * dy + dz * dz + eps);
        ax += c * nf_gx_[fbase + sz(k)];
        ay += c * nf_gy_[fbase + sz(k)];
        az += c * nf_gz_[fbase + sz(k)];
      }
      for (int k = 0; k < nb_count_[i]; ++k) {
        const std::size_t q = sz(nb_idx_[bbase + sz(k)]);
        const double dx = px_[i] - bx_[q], dy = py_[i] - by_[q], dz = pz_[i] - bz_[q];
        const double dvx = vx_[i] - bvx_[q], dvy = vy_[i] - bvy_[q], dvz = vz_[i] - bvz_[q];
        const double c = c_visc * bvol_[q] * (dvx * dx + dvy * dy + dvz * dz) /
                         (dx * dx + dy * dy + dz * dz + eps);
        const double fx = c * nb_gx_[bbase + sz(k)], fy = c * nb_gy_[bbase + sz(k)],
                     fz = c * nb_gz_[bbase + sz(k)];
        ax += fx;
        ay += fy;
        az += fz;
        if (q >= n_static_) {
          // The body receives −m a_ib.
          const double jx = -mass_ * dt * fx, jy = -mass_ * dt * fy, jz = -mass_ * dt * fz;
          const double rx = bx_[q] - o.x(), ry = by_[q] - o.y(), rz = bz_[q] - o.z();
          jfx_[i] += jx;
          jfy_[i] += jy;
          jfz_[i] += jz;
          jtx_[i] += ry * jz - rz * jy;
          jty_[i] += rz * jx - rx * jz;
          jtz_[i] += rx * jy - ry * jx;
        }
      }
    }
    ax_[i] = ax;
    ay_[i] = ay;
    az_[i] = az;
  }
  for (const std::int32_t ii : active_) {
    const std::size_t i = sz(ii);
    vx_[i] += dt * ax_[i];
    vy_[i] += dt * ay_[i];
    vz_[i] += dt * az_[i];
  }
}

void DfsphSolver::pressure_solve(double dt) {
  const std::size_t n = active_.size();
  // Warm start (Bender & Koschier 2017, §4.4): half of the last step's accumulated κ
  // (p/ρ0, independent of Δt) is applied first; the iterations then only correct the rest.
  for (const std::int32_t ii : active_) {
    const std::size_t i = sz(ii);
    kappa_[i] = 0.5 * kappa_density_[i];
    kappa_density_[i] = kappa_[i];
    kappa_sum_[i] += kappa_[i];
  }
  // A held particle pushes with the hydrostatic pressure of its depth, once per step (what
  // a solved particle at rest there applies over a step); κ = 0 in the corrections. With
  // κ = 0 the fluid beside the held wall lacked half its pressure gradient and sank (the
  // window's water level fell ~6 mm, and a plate's hydrostatic push with it); with the
  // pressure of its last solved step, the dynamic pressure near the leg stayed frozen in.
  const bool window = active_.size() < px_.size();
  if (window)
    for (std::size_t i = 0; i < px_.size(); ++i)
      if (!awake_[i]) kappa_[i] = kappa_density_[i];  // its hydrostatic κ (update_window)
  apply_kappa(dt);
  if (window)
    for (std::size_t i = 0; i < px_.size(); ++i)
      if (!awake_[i]) kappa_[i] = 0.0;
  density_advection(dt);
  const int max_it = static_cast<int>(params_.max_iterations);
  int it = 0;
  double err = 0.0;
  for (; it < max_it; ++it) {
    err = 0.0;
    for (const std::int32_t i : active_) err += adv_[sz(i)];
    err = n ? err / static_cast<double>(n) : 0.0;
    if (err <= params_.density_tolerance && it >= 2) break;
    // κ_i = (ρ*_i/ρ0 − 1) α_i / Δt²  (Alg. 3)
    const double inv_dt2 = 1.0 / (dt * dt);
    for (const std::int32_t ii : active_) {
      const std::size_t i = sz(ii);
      kappa_[i] = adv_[i] * factor_[i] * inv_dt2;
      kappa_sum_[i] += kappa_[i];
      kappa_density_[i] += kappa_[i];
    }
    apply_kappa(dt);
    density_advection(dt);
  }
  stats_.density_iterations = it;
  stats_.density_error = err;
}

void DfsphSolver::integrate(double dt) {
  int escaped = 0;
  bool finite = true;
  double vmax2 = 0.0;
  for (const std::int32_t ii : active_) {
    const std::size_t i = sz(ii);
    px_[i] += dt * vx_[i];
    py_[i] += dt * vy_[i];
    pz_[i] += dt * vz_[i];
    const double v2 = vx_[i] * vx_[i] + vy_[i] * vy_[i] + vz_[i] * vz_[i];
    if (!std::isfinite(v2) || !std::isfinite(px_[i] + py_[i] + pz_[i])) {
      finite = false;
      continue;
    }
    vmax2 = std::max(vmax2, v2);
    // Safety net: a particle that leaves the domain is put back with its outward velocity
    // removed (counted; should stay 0 with well-placed walls).
    bool out = false;
    auto fix = [&out](double& x, double& v, double lo, double hi) {
      if (x < lo) { x = lo; if (v < 0) v = 0; out = true; }
      if (x > hi) { x = hi; if (v > 0) v = 0; out = true; }
    };
    fix(px_[i], vx_[i], lo_.x(), hi_.x());
    fix(py_[i], vy_[i], lo_.y(), hi_.y());
    fix(pz_[i], vz_[i], lo_.z(), hi_.z());
    escaped += out ? 1 : 0;
  }
  stats_.escaped = escaped;
  stats_.finite = finite;
  stats_.max_speed_mps = std::sqrt(vmax2);
  // Body pose advanced kinematically: o += v Δt, R ← exp([ω]Δt) R.
  Eigen::Isometry3d next = body_pose_;
  next.translation() += dt * body_v_;
  const double wn = body_w_.norm();
  if (wn > 0.0)
    next.linear() = Eigen::AngleAxisd(wn * dt, body_w_ / wn).toRotationMatrix() * body_pose_.linear();
  body_pose_ = next;
  // Serial, index-ordered reduction of the body impulse.
  for (const std::int32_t ii : active_) {
    const std::size_t i = sz(ii);
    if (!touches_body_[i]) continue;
    impulse_ += Vec3(jfx_[i], jfy_[i], jfz_[i]);
    angular_impulse_ += Vec3(jtx_[i], jty_[i], jtz_[i]);
    jfx_[i] = jfy_[i] = jfz_[i] = jtx_[i] = jty_[i] = jtz_[i] = 0.0;
  }
}

void DfsphSolver::take_body_impulse(Vec3& impulse, Vec3& angular_impulse) {
  impulse = impulse_;
  angular_impulse = angular_impulse_;
  impulse_.setZero();
  angular_impulse_.setZero();
}

void DfsphSolver::step(double dt) {
  stats_.dt_s = dt;
  auto t = Clock::now();
  pose_body();
  update_window();
  times_.boundary_s += seconds_since(t);
  t = Clock::now();
  find_neighbours();  // and the density with the DFSPH factor
  std::fill(kappa_sum_.begin(), kappa_sum_.end(), 0.0);
  times_.neighbours_s += seconds_since(t);
  t = Clock::now();
  divergence_solve(dt);
  times_.divergence_s += seconds_since(t);
  t = Clock::now();
  non_pressure_forces(dt);
  times_.forces_s += seconds_since(t);
  t = Clock::now();
  pressure_solve(dt);
  times_.pressure_s += seconds_since(t);
  t = Clock::now();
  integrate(dt);
  times_.integrate_s += seconds_since(t);
}

}  // namespace tarsus::fluid
