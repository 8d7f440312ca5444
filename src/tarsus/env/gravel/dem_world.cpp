#include "tarsus/env/gravel/dem_world.hpp"

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstring>
#include <istream>
#include <ostream>
#include <stdexcept>

#include "tarsus/core/core_share.hpp"
#include "tarsus/env/gravel/closest_point.hpp"

namespace tarsus::gravel {
namespace {

constexpr int kWalls = 5;  // floor, x_min, x_max, y_min, y_max
constexpr int kHist = 6;   // floats of history per contact: ξ (3), M_r (3)
constexpr double kPi = 3.14159265358979323846;

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Centre offset x_i − x_j and r_i + r_j of a pair (the sweeps over pairs).
template <typename Pos>  // DemWorld::GrainPos
inline double pair_offset(const Pos& a, const Pos& b, double& dx, double& dy, double& dz) {
  dx = a.x - b.x;
  dy = a.y - b.y;
  dz = a.z - b.z;
  return a.r + b.r;
}

inline void cross(const double a[3], const double b[3], double out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

}  // namespace

DemWorld::DemWorld(const DemMaterial& material, const DemBox& box, const DemSettings& settings)
    : mat_(material), box_(box), set_(settings) {
  pair_law_ = make_contact_law(mat_.youngs_modulus_pa, mat_.poisson_ratio, mat_.restitution,
                               mat_.friction, mat_.rolling_friction);
  wall_law_ = make_contact_law(mat_.youngs_modulus_pa, mat_.poisson_ratio, mat_.restitution,
                               mat_.wall_friction, mat_.rolling_friction);
}

// 1/m and 1/I of a solid sphere of the material's density (I = 0.4 m r²).
void DemWorld::grain_inverses(double r, double& inv_m, double& inv_i) const {
  const double m = mat_.density_kg_per_m3 * 4.0 / 3.0 * kPi * r * r * r;
  inv_m = 1.0 / m;
  inv_i = 1.0 / (0.4 * m * r * r);
}

int DemWorld::add_particle(const Vec3& p, double radius_m, const Vec3& v) {
  x0_.push_back(p.x()); y0_.push_back(p.y()); z0_.push_back(p.z());
  double inv_m, inv_i;
  grain_inverses(radius_m, inv_m, inv_i);
  load_.push_back(GrainLoad{0.0, 0.0, 0.0, 0.0, 0.0, 0.0, inv_m, inv_i});
  pos_.push_back(GrainPos{p.x(), p.y(), p.z(), radius_m});
  kin_.push_back(GrainKin{v.x(), v.y(), v.z(), 0.0, 0.0, 0.0, radius_m, inv_m});
  awake_.push_back(1);
  awake_next_.push_back(1);
  fixed_.push_back(0);
  quiet_s_.push_back(0.0f);
  wall_hist_.resize(wall_hist_.size() + kWalls * kHist, 0.0f);
  body_hist_.resize(body_hist_.size() + 3, 0.0f);
  wall_touch_.push_back(1);
  r_max_ = std::max(r_max_, radius_m);
  r_min_ = std::min(r_min_, radius_m);
  // Keep the contact history of the grains already there (a pour adds grains to a heap
  // whose springs must survive): the new grain gets an empty row, the list is rebuilt at
  // the next step and merges the old rows. Forces of the others stay valid.
  if (row_start_.size() == size()) {
    row_start_.push_back(row_start_.back());
    list_valid_ = false;
    incremental_ok_ = false;  // the new grain has no pairs yet: the next build is full
    active_dirty_ = true;
    awake_list_.push_back(int(size() - 1));
  } else {
    clear_pairs();
  }
  return int(size() - 1);
}

int DemWorld::add_fixed_particle(const Vec3& p, double radius_m) {
  const int i = add_particle(p, radius_m);
  fixed_[i] = 1;
  awake_[i] = 0;
  awake_next_[i] = 0;
  if (!awake_list_.empty() && awake_list_.back() == i) awake_list_.pop_back();
  active_dirty_ = true;
  return i;
}

void DemWorld::set_velocity(std::size_t i, const Vec3& v) {
  kin_[i].vx = v.x(); kin_[i].vy = v.y(); kin_[i].vz = v.z();
}
void DemWorld::set_angular_velocity(std::size_t i, const Vec3& w) {
  kin_[i].wx = w.x(); kin_[i].wy = w.y(); kin_[i].wz = w.z();
}

double DemWorld::rayleigh_time_s() const {
  const double g = mat_.youngs_modulus_pa / (2.0 * (1.0 + mat_.poisson_ratio));
  return kPi * r_min_ * std::sqrt(mat_.density_kg_per_m3 / g) /
         (0.1631 * mat_.poisson_ratio + 0.8766);
}

double DemWorld::contact_time_s(double v) const {
  const double m = mat_.density_kg_per_m3 * 4.0 / 3.0 * kPi * r_min_ * r_min_ * r_min_;
  const double meff = 0.5 * m, reff = 0.5 * r_min_;
  const double es = pair_law_.e_star_pa;
  return 2.87 * std::pow(meff * meff / (reff * es * es * v), 0.2);
}

void DemWorld::clear_pairs() {
  list_valid_ = false;
  incremental_ok_ = false;
  forces_valid_ = false;
  active_dirty_ = true;
  row_start_.assign(size() + 1, 0);
  pair_i_.clear(); pair_j_.clear(); hist_.clear();
  col_start_.assign(size() + 1, 0);
  col_pair_.clear();
  awake_list_.clear();
  for (std::size_t i = 0; i < size(); ++i) if (awake_[i]) awake_list_.push_back(int(i));
}

// ---- body ---------------------------------------------------------------------------

void DemWorld::set_body(const TriangleMesh& mesh) {
  vert_ = mesh.vertices;
  tri_ = mesh.triangles;
  tri_normal_.resize(tri_.size());
  body_local_lo_ = Vec3::Constant(1e30);
  body_local_hi_ = Vec3::Constant(-1e30);
  for (const Vec3& v : vert_) {
    body_local_lo_ = body_local_lo_.cwiseMin(v);
    body_local_hi_ = body_local_hi_.cwiseMax(v);
  }
  for (std::size_t t = 0; t < tri_.size(); ++t) {
    const Vec3& a = vert_[tri_[t][0]];
    const Vec3 n = (vert_[tri_[t][1]] - a).cross(vert_[tri_[t][2]] - a);
    const double len = n.norm();
    tri_normal_[t] = len > 0.0 ? Vec3(n / len) : Vec3::Zero();
  }
  // Static grid in the mesh frame: each cell lists the triangles within r_max of it. Cells
  // of r_max, and a triangle goes only into the cells of its inflated box whose centre is
  // within r_max + the half-diagonal of it (no point of a farther cell can be within r_max
  // of it): a long shaft triangle no longer fills every cell of its box. The triangles of a
  // cell keep index order, so the contacts found are the same as with the box test.
  const double inflate = std::max(r_max_, 1e-4);
  bcell_ = std::max(inflate, 2e-3);  // ≥ 2 mm: the grid of a fine material stays small
  const double reach = inflate + 0.5 * std::sqrt(3.0) * bcell_;
  bgrid_lo_ = body_local_lo_ - Vec3::Constant(inflate);
  const Vec3 ext = body_local_hi_ - body_local_lo_ + Vec3::Constant(2.0 * inflate);
  bnx_ = std::max(1, int(std::ceil(ext.x() / bcell_)));
  bny_ = std::max(1, int(std::ceil(ext.y() / bcell_)));
  bnz_ = std::max(1, int(std::ceil(ext.z() / bcell_)));
  const std::size_t ncell = std::size_t(bnx_) * bny_ * bnz_;
  std::vector<std::vector<int>> lists(ncell);
  auto clampi = [](int v, int n) { return std::min(std::max(v, 0), n - 1); };
  for (std::size_t t = 0; t < tri_.size(); ++t) {
    Vec3 lo = vert_[tri_[t][0]], hi = lo;
    for (int k = 1; k < 3; ++k) {
      lo = lo.cwiseMin(vert_[tri_[t][k]]);
      hi = hi.cwiseMax(vert_[tri_[t][k]]);
    }
    lo -= Vec3::Constant(inflate) + bgrid_lo_;
    hi += Vec3::Constant(inflate) - bgrid_lo_;
    const int x0 = clampi(int(std::floor(lo.x() / bcell_)), bnx_);
    const int x1 = clampi(int(std::floor(hi.x() / bcell_)), bnx_);
    const int y0 = clampi(int(std::floor(lo.y() / bcell_)), bny_);
    const int y1 = clampi(int(std::floor(hi.y() / bcell_)), bny_);
    const int z0 = clampi(int(std::floor(lo.z() / bcell_)), bnz_);
    const int z1 = clampi(int(std::floor(hi.z() / bcell_)), bnz_);
    const Vec3& a = vert_[tri_[t][0]];
    const Vec3& b = vert_[tri_[t][1]];
    const Vec3& c = vert_[tri_[t][2]];
    for (int cz = z0; cz <= z1; ++cz)
      for (int cy = y0; cy <= y1; ++cy)
        for (int cx = x0; cx <= x1; ++cx) {
          const Vec3 centre = bgrid_lo_ + bcell_ * Vec3(cx + 0.5, cy + 0.5, cz + 0.5);
          if ((closest_point_on_triangle(centre, a, b, c) - centre).squaredNorm() > reach * reach)
            continue;
          lists[(std::size_t(cz) * bny_ + cy) * bnx_ + cx].push_back(int(t));
        }
  }
  bcell_start_.assign(ncell + 1, 0);
  bcell_tris_.clear();
  for (std::size_t c = 0; c < ncell; ++c) {
    bcell_tris_.insert(bcell_tris_.end(), lists[c].begin(), lists[c].end());
    bcell_start_[c + 1] = int(bcell_tris_.size());
  }
  candidates_.reserve(size());
  cand_out_.reserve(6 * size());
  cand_touch_.reserve(size());
  std::fill(body_hist_.begin(), body_hist_.end(), 0.0f);
  update_body_bounds();
}

void DemWorld::clear_body() {
  vert_.clear(); tri_.clear(); tri_normal_.clear();
  bcell_start_.clear(); bcell_tris_.clear();
  body_wrench_ = Wrench{};
  body_contacts_ = 0;
}

void DemWorld::set_body_state(const BodyState& state) {
  body_ = state;
  update_body_bounds();
}

void DemWorld::update_body_bounds() {
  if (tri_.empty()) return;
  body_world_lo_ = Vec3::Constant(1e30);
  body_world_hi_ = Vec3::Constant(-1e30);
  for (int c = 0; c < 8; ++c) {
    const Vec3 corner((c & 1) ? body_local_hi_.x() : body_local_lo_.x(),
                      (c & 2) ? body_local_hi_.y() : body_local_lo_.y(),
                      (c & 4) ? body_local_hi_.z() : body_local_lo_.z());
    const Vec3 w = body_.pose * corner;
    body_world_lo_ = body_world_lo_.cwiseMin(w);
    body_world_hi_ = body_world_hi_.cwiseMax(w);
  }
}

double DemWorld::wake_margin_m() const {
  return set_.wake_margin_m > 0.0 ? set_.wake_margin_m : 3.0 * r_max_;
}

bool DemWorld::near_body(std::size_t i) const {
  if (tri_.empty()) return false;
  const double m = pos_[i].r + wake_margin_m();
  return pos_[i].x > body_world_lo_.x() - m && pos_[i].x < body_world_hi_.x() + m &&
         pos_[i].y > body_world_lo_.y() - m && pos_[i].y < body_world_hi_.y() + m &&
         pos_[i].z > body_world_lo_.z() - m && pos_[i].z < body_world_hi_.z() + m;
}

// ---- neighbour list -------------------------------------------------------------------

void DemWorld::cell_of(double x, double y, double z, int& cx, int& cy, int& cz) const {
  cx = std::min(std::max(int((x - box_.x_min) / cell_), 0), gx_ - 1);
  cy = std::min(std::max(int((y - box_.y_min) / cell_), 0), gy_ - 1);
  cz = std::min(std::max(int((z - box_.z_floor) / cell_), 0), gz_ - 1);
}

bool DemWorld::list_needs_rebuild() const {
  if (!list_valid_) return true;
  if (moved_valid_) return moved_past_skin_;
  const double lim = 0.25 * skin_ * skin_;  // (skin/2)²
  const int na = int(awake_list_.size());
  int over = 0;
#pragma omp parallel for schedule(static) num_threads(core::omp_team_size()) reduction(max : over) if(na >= set_.parallel_min_items)
  for (int k = 0; k < na; ++k) {
    const int i = awake_list_[k];
    const double dx = pos_[i].x - x0_[i], dy = pos_[i].y - y0_[i], dz = pos_[i].z - z0_[i];
    if (dx * dx + dy * dy + dz * dz > lim) over = 1;
  }
  return over != 0;
}

// Every grain j of the 27 cells around grain i's cell, in cell and then item order, that
// skip(j) lets through and that lies within the list cut-off r_i + r_j + skin of i.
template <typename Skip, typename OnPair>
void DemWorld::for_each_near(int i, Skip&& skip, OnPair&& on_pair) const {
  const int ci = particle_cell_[i];
  const int a = ci % gx_, b = (ci / gx_) % gy_, c = ci / (gx_ * gy_);
  for (int dc = -1; dc <= 1; ++dc) {
    const int cc = c + dc;
    if (cc < 0 || cc >= gz_) continue;
    for (int db = -1; db <= 1; ++db) {
      const int bb = b + db;
      if (bb < 0 || bb >= gy_) continue;
      for (int da = -1; da <= 1; ++da) {
        const int aa = a + da;
        if (aa < 0 || aa >= gx_) continue;
        const int cell = (cc * gy_ + bb) * gx_ + aa;
        for (int k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
          const int j = cell_items_[k];
          if (skip(j)) continue;
          const double dx = pos_[i].x - pos_[j].x, dy = pos_[i].y - pos_[j].y,
                       dz = pos_[i].z - pos_[j].z;
          const double cut = pos_[i].r + pos_[j].r + skin_;
          if (dx * dx + dy * dy + dz * dz < cut * cut) on_pair(j);
        }
      }
    }
  }
}

void DemWorld::build_neighbour_list() {
  const int n = int(size());
  // Skin 0.2 d: the forces do not depend on it (the contacts found, their order and history
  // are the same for any skin). A thinner skin means fewer pairs to sweep and more builds;
  // with incremental builds (only the grains that moved search) 0.2 d is the cheaper.
  skin_ = set_.skin_m > 0.0 ? set_.skin_m : 0.4 * r_max_;
  cell_ = 2.0 * r_max_ + skin_;
  gx_ = std::max(1, int((box_.x_max - box_.x_min) / cell_));
  gy_ = std::max(1, int((box_.y_max - box_.y_min) / cell_));
  gz_ = std::max(1, int((box_.z_ceiling - box_.z_floor) / cell_));
  // Cells at least cell_ wide: the 27-cell stencil covers the cut-off.
  const double cx_w = (box_.x_max - box_.x_min) / gx_;
  const double cy_w = (box_.y_max - box_.y_min) / gy_;
  const double cz_w = (box_.z_ceiling - box_.z_floor) / gz_;
  cell_ = std::min({cx_w, cy_w, cz_w});
  const std::size_t ncell = std::size_t(gx_) * gy_ * gz_;

  // Counting sort of particles into cells.
  particle_cell_.resize(n);
  cell_start_.assign(ncell + 1, 0);
  for (int i = 0; i < n; ++i) {
    int a, b, c;
    cell_of(pos_[i].x, pos_[i].y, pos_[i].z, a, b, c);
    particle_cell_[i] = (c * gy_ + b) * gx_ + a;
    ++cell_start_[particle_cell_[i] + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_items_.resize(n);
  {
    std::vector<int>& fill = row_count_;  // reused scratch
    fill.assign(cell_start_.begin(), cell_start_.end() - 1);
    for (int i = 0; i < n; ++i) cell_items_[fill[particle_cell_[i]]++] = i;
  }

  // Keep the old list for history carry-over.
  old_row_start_.swap(row_start_);
  old_pair_j_.swap(pair_j_);
  old_hist_.swap(hist_);
  const bool have_old = int(old_row_start_.size()) == n + 1;
  // Incremental when the old list is a complete list of these grains with this cut-off.
  const bool incremental = set_.incremental_lists && incremental_ok_ && have_old &&
                           skin_ == list_skin_ && cell_ == list_cell_ &&
                           int(old_pair_j_.size()) == old_row_start_[n];
  if (incremental && incremental_rows()) {
    ++timers_.incremental_builds;
    finish_list();
    return;
  }

  row_count_.assign(n + 1, 0);
  auto visit = [&](int i, auto&& on_pair) {
    for_each_near(i, [i](int j) { return j <= i; }, on_pair);
  };
#pragma omp parallel for schedule(dynamic, 256) num_threads(core::omp_team_size()) if(n >= set_.parallel_min_items)
  for (int i = 0; i < n; ++i) {
    int count = 0;
    visit(i, [&](int) { ++count; });
    row_count_[i + 1] = count;
  }
  row_start_.assign(n + 1, 0);
  for (int i = 0; i < n; ++i) row_start_[i + 1] = row_start_[i] + row_count_[i + 1];
  const int npairs = row_start_[n];
  pair_j_.resize(npairs);
  pair_i_.resize(npairs);
  hist_.assign(std::size_t(npairs) * kHist, 0.0f);
#pragma omp parallel for schedule(dynamic, 256) num_threads(core::omp_team_size()) if(n >= set_.parallel_min_items)
  for (int i = 0; i < n; ++i) {
    int w = row_start_[i];
    visit(i, [&](int j) { pair_j_[w++] = j; });
    // Rows sorted by j (insertion sort: rows are short).
    for (int a = row_start_[i] + 1; a < row_start_[i + 1]; ++a) {
      const int v = pair_j_[a];
      int b = a - 1;
      while (b >= row_start_[i] && pair_j_[b] > v) { pair_j_[b + 1] = pair_j_[b]; --b; }
      pair_j_[b + 1] = v;
    }
    for (int p = row_start_[i]; p < row_start_[i + 1]; ++p) pair_i_[p] = i;
    if (have_old) {  // merge with the old sorted row to carry the history over
      int q = old_row_start_[i];
      const int qe = old_row_start_[i + 1];
      for (int p = row_start_[i]; p < row_start_[i + 1]; ++p) {
        while (q < qe && old_pair_j_[q] < pair_j_[p]) ++q;
        if (q < qe && old_pair_j_[q] == pair_j_[p]) {
          std::memcpy(&hist_[std::size_t(p) * kHist], &old_hist_[std::size_t(q) * kHist],
                      sizeof(float) * kHist);
        }
      }
    }
    x0_[i] = pos_[i].x; y0_[i] = pos_[i].y; z0_[i] = pos_[i].z;
  }
  finish_list();
}

// The transpose, the flags and what the next build needs to go incremental.
void DemWorld::finish_list() {
  const int n = int(size());
  const int npairs = row_start_[n];
  // Transpose (serial, pair order): the pairs in which each particle is the second.
  col_start_.assign(n + 1, 0);
  for (int p = 0; p < npairs; ++p) ++col_start_[pair_j_[p] + 1];
  for (int i = 0; i < n; ++i) col_start_[i + 1] += col_start_[i];
  col_pair_.resize(npairs);
  row_count_.assign(col_start_.begin(), col_start_.end() - 1);
  for (int p = 0; p < npairs; ++p) col_pair_[row_count_[pair_j_[p]]++] = p;

  touch_.assign(npairs, 1);  // unknown yet: the first pass clears the history of what is open
  list_valid_ = true;
  active_dirty_ = true;
  incremental_ok_ = true;
  list_skin_ = skin_;
  list_cell_ = cell_;
  ++timers_.list_builds;
}

// The new list from the old one (sorted rows, same cut-off, same grains): a grain that has
// not moved since the last build (x == x0 exactly: every sleeper) keeps its pairs with the
// other unmoved grains as they were; only the grains that moved search the grid. The rows,
// their order and the carried history are those of a full build (bit-identical), at a cost
// of O(n + pairs + moved × stencil) instead of O(n × stencil): in a stride most of the bed
// sleeps. Returns false (nothing changed) when so many moved that a full build is cheaper.
bool DemWorld::incremental_rows() {
  const int n = int(size());
  moved_.assign(n, 0);
  int nmoved = 0;
  for (int i = 0; i < n; ++i) {
    const bool m = pos_[i].x != x0_[i] || pos_[i].y != y0_[i] || pos_[i].z != z0_[i];
    moved_[i] = char(m);
    nmoved += m;
  }
  if (nmoved > n / 4) return false;
  // Pairs with a moved grain, (i < j), each once: a moved grain m emits its pairs with the
  // unmoved grains and with the moved grains above it.
  fresh_.clear();
  for (int m = 0; m < n; ++m) {
    if (!moved_[m]) continue;
    for_each_near(
        m, [&](int j) { return j == m || (moved_[j] && j < m); },
        [&](int j) { fresh_.push_back(m < j ? std::pair{m, j} : std::pair{j, m}); });
  }
  // Fresh pairs by row (counting sort), each row sorted by j.
  fresh_start_.assign(n + 1, 0);
  for (const auto& q : fresh_) ++fresh_start_[q.first + 1];
  for (int i = 0; i < n; ++i) fresh_start_[i + 1] += fresh_start_[i];
  fresh_j_.resize(fresh_.size());
  row_count_.assign(fresh_start_.begin(), fresh_start_.end() - 1);
  for (const auto& q : fresh_) fresh_j_[row_count_[q.first]++] = q.second;
  for (int i = 0; i < n; ++i)
    std::sort(fresh_j_.begin() + fresh_start_[i], fresh_j_.begin() + fresh_start_[i + 1]);
  // Rows: the kept old pairs (both unmoved) merged with the fresh ones; a fresh pair that was
  // in the old list takes its history along.
  row_start_.assign(n + 1, 0);
  for (int i = 0; i < n; ++i) {
    int kept = 0;
    if (!moved_[i])
      for (int q = old_row_start_[i]; q < old_row_start_[i + 1]; ++q)
        kept += !moved_[old_pair_j_[q]];
    row_start_[i + 1] = row_start_[i] + kept + (fresh_start_[i + 1] - fresh_start_[i]);
  }
  const int npairs = row_start_[n];
  pair_j_.resize(npairs);
  pair_i_.resize(npairs);
  hist_.assign(std::size_t(npairs) * kHist, 0.0f);
  for (int i = 0; i < n; ++i) {
    int w = row_start_[i];
    int q = old_row_start_[i];
    const int qe = old_row_start_[i + 1];
    int f = fresh_start_[i];
    const int fe = fresh_start_[i + 1];
    auto take_old = [&](int qq) {
      pair_j_[w] = old_pair_j_[qq];
      std::memcpy(&hist_[std::size_t(w) * kHist], &old_hist_[std::size_t(qq) * kHist],
                  sizeof(float) * kHist);
      ++w;
    };
    while (q < qe || f < fe) {
      const int jo = q < qe ? old_pair_j_[q] : INT_MAX;
      const int jf = f < fe ? fresh_j_[f] : INT_MAX;
      if (jo < jf) {  // an old pair not fresh: kept if both are unmoved, else gone
        if (!moved_[i] && !moved_[jo]) take_old(q);
        ++q;
      } else if (jf < jo) {  // a new pair
        pair_j_[w++] = jf;
        ++f;
      } else {  // fresh and old: the history carries over
        take_old(q);
        ++q;
        ++f;
      }
    }
    for (int p = row_start_[i]; p < row_start_[i + 1]; ++p) pair_i_[p] = i;
    if (moved_[i]) { x0_[i] = pos_[i].x; y0_[i] = pos_[i].y; z0_[i] = pos_[i].z; }
  }
  return true;
}

// The pairs with at least one awake grain, in pair order. O(n + pairs of awake grains): only
// the rows of awake grains and of the sleepers next to one (found through the awake grains'
// columns) are read, not the whole list (most of a bed sleeps through a stride).
void DemWorld::rebuild_active_pairs() {
  active_pairs_.clear();
  const int n = int(size());
  const int npairs = int(pair_j_.size());
  const bool indexed = int(row_start_.size()) == n + 1 && int(col_start_.size()) == n + 1 &&
                       row_start_[n] == npairs && col_start_[n] == npairs;
  if (!set_.sleep) {
    active_pairs_.resize(npairs);
    for (int p = 0; p < npairs; ++p) active_pairs_[p] = p;
  } else if (!indexed) {  // a list being extended (add_particle): scan every pair
    for (int p = 0; p < npairs; ++p)
      if (awake_[pair_i_[p]] || awake_[pair_j_[p]]) active_pairs_.push_back(p);
  } else {
    row_mark_.resize(n, 0);
    active_pairs_.resize(npairs);
    // Local pointers: the char stores would otherwise reload every member's data pointer.
    char* __restrict mark = row_mark_.data();
    const char* __restrict awake = awake_.data();
    const int* __restrict rows = row_start_.data();
    const int* __restrict cols = col_start_.data();
    const int* __restrict col_pair = col_pair_.data();
    const int* __restrict pi = pair_i_.data();
    const int* __restrict pj = pair_j_.data();
    int* __restrict act = active_pairs_.data();
    for (int i = 0; i < n; ++i) {
      if (!awake[i]) continue;
      mark[i] = 1;
      for (int a = cols[i]; a < cols[i + 1]; ++a) mark[pi[col_pair[a]]] = 1;
    }
    int na = 0;
    for (int i = 0; i < n; ++i) {
      if (!mark[i]) continue;
      mark[i] = 0;
      if (awake[i]) {
        for (int p = rows[i]; p < rows[i + 1]; ++p) act[na++] = p;
      } else {
        for (int p = rows[i]; p < rows[i + 1]; ++p) {
          act[na] = p;
          na += awake[pj[p]] != 0;
        }
      }
    }
    active_pairs_.resize(na);
  }
  // Their grains side by side: the sweep of find_contacts reads them without indirection.
  active_ij_.resize(2 * active_pairs_.size());
  for (std::size_t k = 0; k < active_pairs_.size(); ++k) {
    active_ij_[2 * k] = pair_i_[active_pairs_[k]];
    active_ij_[2 * k + 1] = pair_j_[active_pairs_[k]];
  }
  awake_list_.clear();
  for (std::size_t i = 0; i < size(); ++i) if (awake_[i]) awake_list_.push_back(int(i));
  active_dirty_ = false;
  near_dirty_ = true;
}

// ---- near list: the active pairs that can touch before an awake grain moves skin/2 ----

// Without kick_drift's flags (the forces of a first step), filter again: a filtering is
// never wrong, only work.
bool DemWorld::near_list_stale() const {
  return near_dirty_ || !moved_valid_ || moved_past_near_skin_;
}

// Keeps the active pairs whose gap is below the contact skin, and every pair that touched
// last time (find_contacts clears its history when it opens). A pair left out has a gap of
// at least the skin, and stays apart until one of its grains has moved half of it.
void DemWorld::build_near_list() {
  const int na = int(active_pairs_.size());
  near_pairs_.resize(active_pairs_.size());
  near_ij_.resize(2 * active_pairs_.size());
  int* __restrict out = near_pairs_.data();
  int* __restrict out_ij = near_ij_.data();
  const int* __restrict active = active_pairs_.data();
  const int* __restrict ij = active_ij_.data();
  const GrainPos* __restrict pos = pos_.data();
  const char* __restrict touch = touch_.data();
  const double s = near_skin_;
  int nn = 0;
  for (int k = 0; k < na; ++k) {
    const int p = active[k];
    const int i = ij[2 * std::size_t(k)], j = ij[2 * std::size_t(k) + 1];
    double dx, dy, dz;
    const double rs = pair_offset(pos[i], pos[j], dx, dy, dz) + s;
    const bool keep = (dx * dx + dy * dy + dz * dz < rs * rs) | (touch[p] != 0);
    out[nn] = p;
    out_ij[2 * std::size_t(nn)] = i;
    out_ij[2 * std::size_t(nn) + 1] = j;
    nn += keep;
  }
  near_pairs_.resize(nn);
  near_ij_.resize(2 * std::size_t(nn));
  near_x_.resize(3 * size());
  for (const int i : awake_list_) {
    near_x_[3 * std::size_t(i)] = pos_[i].x;
    near_x_[3 * std::size_t(i) + 1] = pos_[i].y;
    near_x_[3 * std::size_t(i) + 2] = pos_[i].z;
  }
  near_dirty_ = false;
  ++timers_.near_builds;
}

// ---- forces -------------------------------------------------------------------------

// The pairs in contact, in pair order, into contact_pairs_ (returns how many), found by
// sweeping the near list (or every active pair without one; *swept = pairs tested);
// touch_ is updated and the history of a contact that opened is cleared. Branch-free on
// the common path, so the contact kernel that follows runs without mispredictions.
int DemWorld::find_contacts(int* swept) {
  const double skin = set_.contact_skin_m > 0.0    ? set_.contact_skin_m
                      : set_.contact_skin_m == 0.0 ? 0.05 * r_max_
                                                   : 0.0;
  if (skin != near_skin_) near_dirty_ = true;
  near_skin_ = skin;
  const bool near = near_skin_ > 0.0;
  if (near && near_list_stale()) build_near_list();
  const std::vector<int>& sweep = near ? near_pairs_ : active_pairs_;
  const std::vector<int>& sweep_ij = near ? near_ij_ : active_ij_;
  const int na = int(sweep.size());
  *swept = na;
  if (contact_pairs_.size() < active_pairs_.size()) {
    contact_pairs_.resize(active_pairs_.size());
    contact_i_.resize(active_pairs_.size());
    contact_j_.resize(active_pairs_.size());
    contact_dx_.resize(active_pairs_.size());
    contact_dy_.resize(active_pairs_.size());
    contact_dz_.resize(active_pairs_.size());
  }
  // Local restrict pointers: the char and float stores below would otherwise make the
  // compiler reload every member array's data pointer in each iteration.
  int* __restrict out = contact_pairs_.data();
  int* __restrict out_i = contact_i_.data();
  int* __restrict out_j = contact_j_.data();
  double* __restrict out_dx = contact_dx_.data();
  double* __restrict out_dy = contact_dy_.data();
  double* __restrict out_dz = contact_dz_.data();
  const int* __restrict active = sweep.data();
  const int* __restrict ij = sweep_ij.data();
  const GrainPos* __restrict pos = pos_.data();
  char* __restrict touch = touch_.data();
  float* __restrict hist = hist_.data();
  int nc = 0;
  for (int k = 0; k < na; ++k) {
    const int p = active[k];
    const int i = ij[2 * std::size_t(k)], j = ij[2 * std::size_t(k) + 1];
    double dx, dy, dz;
    const double rs = pair_offset(pos[i], pos[j], dx, dy, dz);
    const double d2 = dx * dx + dy * dy + dz * dz;
    const bool in = (d2 < rs * rs) & (d2 != 0.0);
    // Written for every pair, kept (nc advances) for those in contact: no branch.
    out[nc] = p;
    out_i[nc] = i;
    out_j[nc] = j;
    out_dx[nc] = dx;
    out_dy[nc] = dy;
    out_dz[nc] = dz;
    nc += in;
    if (touch[p] & !in) {  // clear once when the contact opens
      float* h = &hist[std::size_t(p) * kHist];
      for (int c = 0; c < kHist; ++c) h[c] = 0.0f;
    }
    touch[p] = char(in);
  }
  return nc;
}

// Contacts are evaluated in blocks: a scalar gather of each contact's inputs into
// structure-of-arrays scratch, then contact_block(), a branch-free loop the compiler
// vectorises (the square roots and divisions of neighbouring contacts run side by side
// instead of one long dependency chain per contact), then a scalar scatter. Every lane
// does the arithmetic of hertz_mindlin_force() and rolling_torque() (hertz_mindlin.hpp)
// in the same order, so the results are bit-identical to the scalar kernel.
constexpr int kBlock = 32;

struct ContactBlock {
  // in: centre offset i − j, r_i + r_j, R*, m*, r_i, r_j, v_i − v_j, r_i ω_i + r_j ω_j,
  // ω_i − ω_j; history in and out (ξ, M_r)
  double dx[kBlock], dy[kBlock], dz[kBlock], rs[kBlock], reff[kBlock], meff[kBlock];
  double ri[kBlock], rj[kBlock];
  double dvx[kBlock], dvy[kBlock], dvz[kBlock];
  double wsx[kBlock], wsy[kBlock], wsz[kBlock];
  double wrx[kBlock], wry[kBlock], wrz[kBlock];
  double h[kHist][kBlock];  // float history widened (exact); narrowed again on scatter
  // out: force on i, torques on i and j
  double fx[kBlock], fy[kBlock], fz[kBlock];
  double tix[kBlock], tiy[kBlock], tiz[kBlock], tjx[kBlock], tjy[kBlock], tjz[kBlock];
};

namespace {

// kRolling: μ_r > 0 (rolling_torque's "μ_r ≤ 0: no torque" hoisted out of the loop).
// Built twice, for AVX2 (4 contacts per vector) and for the x86-64 baseline (2), and
// picked when the program loads: the same IEEE operations either way, so the same bits
// (no fused multiply-add: -ffp-contract=off).
// Radii and effective values of a one-size bed (kOneSize): the same for every contact, so
// the gather does not store them per contact.
struct OneSize {
  double rs = 0, reff = 0, meff = 0, r = 0;
};

template <bool kRolling, bool kOneSize>
[[gnu::target_clones("avx2", "default")]]
void contact_block(const ContactLaw& law, double dt, int nb, ContactBlock& b, const OneSize& one) {
  const double e2 = 2.0 * law.e_star_pa, t_over_n = law.t_over_n, beta = law.damping_beta;
  const double sq_t_over_n = law.sqrt_t_over_n, mu = law.friction, mu_r = law.rolling;
#pragma omp simd
  for (int k = 0; k < nb; ++k) {
    const double dx = b.dx[k], dy = b.dy[k], dz = b.dz[k];
    const double d2 = dx * dx + dy * dy + dz * dz;
    const double d = std::sqrt(d2);
    const double inv_d = 1.0 / d;
    const double n0 = dx * inv_d, n1 = dy * inv_d, n2 = dz * inv_d;
    const double delta = (kOneSize ? one.rs : b.rs[k]) - d;
    const double reff = kOneSize ? one.reff : b.reff[k];
    // v_r = v_i − v_j − (r_i ω_i + r_j ω_j) × n
    const double ws0 = b.wsx[k], ws1 = b.wsy[k], ws2 = b.wsz[k];
    const double wxn0 = ws1 * n2 - ws2 * n1, wxn1 = ws2 * n0 - ws0 * n2, wxn2 = ws0 * n1 - ws1 * n0;
    const double vr0 = b.dvx[k] - wxn0, vr1 = b.dvy[k] - wxn1, vr2 = b.dvz[k] - wxn2;
    // hertz_mindlin_force
    const double sn = e2 * std::sqrt(reff * delta);
    const double st = t_over_n * sn;
    const double gn = beta * std::sqrt(sn * (kOneSize ? one.meff : b.meff[k]));
    const double gt = sq_t_over_n * gn;
    const double vn = vr0 * n0 + vr1 * n1 + vr2 * n2;
    const double vt0 = vr0 - vn * n0, vt1 = vr1 - vn * n1, vt2 = vr2 - vn * n2;
    double fn = (2.0 / 3.0) * sn * delta - gn * vn;
    fn = fn < 0.0 ? 0.0 : fn;
    double s0 = b.h[0][k], s1 = b.h[1][k], s2 = b.h[2][k];
    const double ss = s0 * s0 + s1 * s1 + s2 * s2;
    const double sd = s0 * n0 + s1 * n1 + s2 * n2;
    const double p0 = s0 - sd * n0, p1 = s1 - sd * n1, p2 = s2 - sd * n2;
    const double sp = p0 * p0 + p1 * p1 + p2 * p2;
    const double scale = std::sqrt(ss / sp);  // used only where ss > 0 and sp > 0
    const bool keep_len = sp > 0.0;
    const bool rotate = ss > 0.0;
    // Every candidate is computed; the selects pick (no arithmetic inside a branch).
    const double q0 = p0 * scale, q1 = p1 * scale, q2 = p2 * scale;
    s0 = rotate ? (keep_len ? q0 : p0) : s0;
    s1 = rotate ? (keep_len ? q1 : p1) : s1;
    s2 = rotate ? (keep_len ? q2 : p2) : s2;
    s0 += vt0 * dt;
    s1 += vt1 * dt;
    s2 += vt2 * dt;
    double ft0 = -st * s0 - gt * vt0, ft1 = -st * s1 - gt * vt1, ft2 = -st * s2 - gt * vt2;
    const double ftt = ft0 * ft0 + ft1 * ft1 + ft2 * ft2;
    const double fmax = mu * fn;
    const bool slide = ftt > fmax * fmax;
    const double ratio = fmax / std::sqrt(ftt);  // used only where sliding (ftt > 0)
    const double c0 = ft0 * ratio, c1 = ft1 * ratio, c2 = ft2 * ratio;
    ft0 = slide ? c0 : ft0;
    ft1 = slide ? c1 : ft1;
    ft2 = slide ? c2 : ft2;
    const bool st_pos = st > 0.0;
    const double u0 = -(ft0 + gt * vt0) / st, u1 = -(ft1 + gt * vt1) / st, u2 = -(ft2 + gt * vt2) / st;
    s0 = slide ? (st_pos ? u0 : 0.0) : s0;
    s1 = slide ? (st_pos ? u1 : 0.0) : s1;
    s2 = slide ? (st_pos ? u2 : 0.0) : s2;
    b.h[0][k] = s0;
    b.h[1][k] = s1;
    b.h[2][k] = s2;
    const double f0 = fn * n0 + ft0, f1 = fn * n1 + ft1, f2 = fn * n2 + ft2;
    // n × f, then rolling_torque (EPSD2) with k_n = S_n
    const double nxf0 = n1 * f2 - n2 * f1, nxf1 = n2 * f0 - n0 * f2, nxf2 = n0 * f1 - n1 * f0;
    const bool roll = kRolling && !(fn <= 0.0);
    const double kr = 2.25 * sn * mu_r * mu_r * reff * reff;
    double m0 = b.h[3][k] - kr * b.wrx[k] * dt;
    double m1 = b.h[4][k] - kr * b.wry[k] * dt;
    double m2 = b.h[5][k] - kr * b.wrz[k] * dt;
    const double mm = m0 * m0 + m1 * m1 + m2 * m2;
    const double mmax = mu_r * reff * fn;
    const bool cap = mm > mmax * mmax;
    const double mratio = mmax / std::sqrt(mm);  // used only where capped (mm > 0)
    const double a0 = m0 * mratio, a1 = m1 * mratio, a2 = m2 * mratio;
    m0 = roll ? (cap ? a0 : m0) : 0.0;
    m1 = roll ? (cap ? a1 : m1) : 0.0;
    m2 = roll ? (cap ? a2 : m2) : 0.0;
    b.h[3][k] = m0;
    b.h[4][k] = m1;
    b.h[5][k] = m2;
    b.fx[k] = f0;
    b.fy[k] = f1;
    b.fz[k] = f2;
    const double ri = kOneSize ? one.r : b.ri[k], rj = kOneSize ? one.r : b.rj[k];
    b.tix[k] = -ri * nxf0 + m0;
    b.tiy[k] = -ri * nxf1 + m1;
    b.tiz[k] = -ri * nxf2 + m2;
    b.tjx[k] = -rj * nxf0 - m0;
    b.tjy[k] = -rj * nxf1 - m1;
    b.tjz[k] = -rj * nxf2 - m2;
  }
}

template <bool kOneSize>
void contact_block_for(const ContactLaw& law, double dt, int nb, ContactBlock& b,
                       const OneSize& one) {
  if (law.rolling > 0.0) contact_block<true, kOneSize>(law, dt, nb, b, one);
  else contact_block<false, kOneSize>(law, dt, nb, b, one);
}

}  // namespace

// The inputs of contacts k0 … k0 + nb − 1 found by find_contacts into the block.
// kOneSize: every grain has the radius and mass of grain 0 (R*, m* are constants).
template <bool kOneSize>
void DemWorld::gather_block(int k0, int nb, ContactBlock& b) const {
  const int* cp = contact_pairs_.data() + k0;
  const int* ci = contact_i_.data() + k0;
  const int* cj = contact_j_.data() + k0;
  for (int k = 0; k < nb; ++k) {
    const int p = cp[k];
    const int i = ci[k], j = cj[k];
    b.dx[k] = contact_dx_[std::size_t(k0 + k)];
    b.dy[k] = contact_dy_[std::size_t(k0 + k)];
    b.dz[k] = contact_dz_[std::size_t(k0 + k)];
    const GrainKin& gi = kin_[i];
    const GrainKin& gj = kin_[j];
    const double ri = gi.r, rj = gj.r;
    if (!kOneSize) {  // a one-size bed's are constants (OneSize)
      const double rs = ri + rj;
      b.rs[k] = rs;
      b.ri[k] = ri;
      b.rj[k] = rj;
      b.reff[k] = ri * rj / rs;
      b.meff[k] = 1.0 / (gi.inv_m + gj.inv_m);
    }
    // Contact velocities: the half-step velocities (see kick_drift).
    b.dvx[k] = gi.vx - gj.vx;
    b.dvy[k] = gi.vy - gj.vy;
    b.dvz[k] = gi.vz - gj.vz;
    const double wix = gi.wx, wiy = gi.wy, wiz = gi.wz;
    const double wjx = gj.wx, wjy = gj.wy, wjz = gj.wz;
    b.wsx[k] = ri * wix + rj * wjx;
    b.wsy[k] = ri * wiy + rj * wjy;
    b.wsz[k] = ri * wiz + rj * wjz;
    b.wrx[k] = wix - wjx;
    b.wry[k] = wiy - wjy;
    b.wrz[k] = wiz - wjz;
    const float* h = &hist_[std::size_t(p) * kHist];
    for (int c = 0; c < kHist; ++c) b.h[c][k] = double(h[c]);
  }
}

bool DemWorld::parallel_loop(int items) const {
  return items >= set_.parallel_min_items && core::omp_team_size() > 1;  // 1 without OpenMP
}

// Pair forces on top of the wall and body forces already in f, t (awake grains).
// One thread: each contact adds its force to both grains at once, in pair order.
// Several: each pair in contact writes its own slot (no shared writes), then every awake
// grain gathers its transposed column and then its row, each in pair order, skipping pairs
// apart: the same additions in the same order as the serial pass, so the result is
// bit-identical for any thread count.
void DemWorld::pair_forces(double dt) {
  if (r_min_ == r_max_) pair_forces<true>(dt);
  else pair_forces<false>(dt);
}

template <bool kOneSize>
void DemWorld::pair_forces(double dt) {
  int swept = 0;
  const int nc = find_contacts(&swept);
  timers_.awake_visits += long(awake_list_.size());
  timers_.pair_visits += swept;
  timers_.contact_visits += nc;
  const int* cp = contact_pairs_.data();
  const ContactLaw law = pair_law_;
  OneSize one;
  if (kOneSize && !pos_.empty()) {
    one.r = pos_[0].r;
    one.rs = one.r + one.r;
    one.reff = 0.5 * pos_[0].r;
    one.meff = 0.5 / kin_[0].inv_m;
  }
  const int nblocks = (nc + kBlock - 1) / kBlock;
  if (!parallel_loop(nc)) {
    ContactBlock b;
    for (int q = 0; q < nblocks; ++q) {
      const int k0 = q * kBlock, nb = std::min(kBlock, nc - k0);
      gather_block<kOneSize>(k0, nb, b);
      contact_block_for<kOneSize>(law, dt, nb, b, one);
      for (int k = 0; k < nb; ++k) {
        const int p = cp[k0 + k];
        float* h = &hist_[std::size_t(p) * kHist];
        for (int c = 0; c < kHist; ++c) h[c] = float(b.h[c][k]);
        const int i = contact_i_[std::size_t(k0 + k)], j = contact_j_[std::size_t(k0 + k)];
        GrainLoad& li = load_[i];
        li.fx += b.fx[k]; li.fy += b.fy[k]; li.fz += b.fz[k];
        li.tx += b.tix[k]; li.ty += b.tiy[k]; li.tz += b.tiz[k];
        GrainLoad& lj = load_[j];
        lj.fx -= b.fx[k]; lj.fy -= b.fy[k]; lj.fz -= b.fz[k];
        lj.tx += b.tjx[k]; lj.ty += b.tjy[k]; lj.tz += b.tjz[k];
      }
    }
    return;
  }
  // Slots of the pairs in contact are written below; gather() reads only those (touch_).
  const std::size_t np = pair_j_.size();
  if (pf_.size() != 3 * np) {
    pf_.resize(3 * np);
    pti_.resize(3 * np);
    ptj_.resize(3 * np);
  }
#pragma omp parallel for schedule(static) num_threads(core::omp_team_size())
  for (int q = 0; q < nblocks; ++q) {
    ContactBlock b;
    const int k0 = q * kBlock, nb = std::min(kBlock, nc - k0);
    gather_block<kOneSize>(k0, nb, b);
    contact_block_for<kOneSize>(law, dt, nb, b, one);
    for (int k = 0; k < nb; ++k) {
      const std::size_t p = std::size_t(cp[k0 + k]);
      float* h = &hist_[p * kHist];
      for (int c = 0; c < kHist; ++c) h[c] = float(b.h[c][k]);
      pf_[3 * p] = b.fx[k]; pf_[3 * p + 1] = b.fy[k]; pf_[3 * p + 2] = b.fz[k];
      pti_[3 * p] = b.tix[k]; pti_[3 * p + 1] = b.tiy[k]; pti_[3 * p + 2] = b.tiz[k];
      ptj_[3 * p] = b.tjx[k]; ptj_[3 * p + 1] = b.tjy[k]; ptj_[3 * p + 2] = b.tjz[k];
    }
  }
  gather();
}

void DemWorld::wall_forces(double dt) {
  const int na = int(awake_list_.size());
  const ContactLaw law = wall_law_;
#pragma omp parallel for schedule(static) num_threads(core::omp_team_size()) if(na >= set_.parallel_min_items)
  for (int k = 0; k < na; ++k) {
    const int i = awake_list_[k];
    const double r = pos_[i].r;
    double e[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    // Distance from each wall along its inward normal.
    const GrainPos& o = pos_[i];
    const double dist[kWalls] = {o.z - box_.z_floor, o.x - box_.x_min, box_.x_max - o.x,
                                 o.y - box_.y_min, box_.y_max - o.y};
    if (dist[0] >= r && dist[1] >= r && dist[2] >= r && dist[3] >= r && dist[4] >= r &&
        !wall_touch_[i]) {  // the common case: far from every wall, history already clear
      GrainLoad& l = load_[i];
      l.fx = l.fy = l.fz = l.tx = l.ty = l.tz = 0.0;
      continue;
    }
    wall_touch_[i] = 0;
    const GrainKin& q = kin_[i];
    const double vi[3] = {q.vx, q.vy, q.vz};  // as in pair_forces
    const double wi[3] = {q.wx, q.wy, q.wz};
    static constexpr double normals[kWalls][3] = {
        {0, 0, 1}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
    for (int w = 0; w < kWalls; ++w) {
      float* h = &wall_hist_[(std::size_t(i) * kWalls + w) * kHist];
      if (dist[w] >= r) {
        for (int c = 0; c < kHist; ++c) h[c] = 0.0f;
        continue;
      }
      wall_touch_[i] = 1;
      const double* n = normals[w];
      const double delta = r - dist[w];
      const double rw[3] = {r * wi[0], r * wi[1], r * wi[2]};
      double wxn[3];
      cross(rw, n, wxn);
      const double vr[3] = {vi[0] - wxn[0], vi[1] - wxn[1], vi[2] - wxn[2]};
      double f[3], kn = 0.0;
      const double fn =
          hertz_mindlin_force(law, r, 1.0 / kin_[i].inv_m, delta, n, vr, h, dt, f, &kn);
      double nxf[3];
      cross(n, f, nxf);
      double mr[3];
      rolling_torque(law, r, fn, kn, n, wi, h + 3, dt, mr);
      for (int c = 0; c < 3; ++c) {
        e[c] += f[c];
        e[3 + c] += -r * nxf[c] + mr[c];
      }
    }
    GrainLoad& l = load_[i];
    l.fx = e[0]; l.fy = e[1]; l.fz = e[2];
    l.tx = e[3]; l.ty = e[4]; l.tz = e[5];
  }
}

void DemWorld::body_forces(double dt) {
  body_wrench_ = Wrench{};
  body_contacts_ = 0;
  if (tri_.empty()) return;
  // Candidates: awake particles within r of the body's world box (index order).
  candidates_.clear();
  for (int i : awake_list_) {
    const double r = pos_[i].r;
    if (pos_[i].x > body_world_lo_.x() - r && pos_[i].x < body_world_hi_.x() + r &&
        pos_[i].y > body_world_lo_.y() - r && pos_[i].y < body_world_hi_.y() + r &&
        pos_[i].z > body_world_lo_.z() - r && pos_[i].z < body_world_hi_.z() + r)
      candidates_.push_back(i);
  }
  const int nc = int(candidates_.size());
  cand_out_.assign(std::size_t(nc) * 6, 0.0);
  cand_touch_.assign(nc, 0);
  const Mat3 rot = body_.pose.linear();
  const Vec3 org = body_.pose.translation();
  const Vec3 vb = body_.linear_velocity_mps, wb = body_.angular_velocity_radps;
  const ContactLaw law = wall_law_;
#pragma omp parallel for schedule(dynamic, 16) num_threads(core::omp_team_size()) if(nc >= set_.parallel_min_items)
  for (int k = 0; k < nc; ++k) {
    const int i = candidates_[k];
    const double r = pos_[i].r;
    const Vec3 pw(pos_[i].x, pos_[i].y, pos_[i].z);
    const Vec3 pl = rot.transpose() * (pw - org);
    const Vec3 g = (pl - bgrid_lo_) / bcell_;
    const int cx = int(std::floor(g.x())), cy = int(std::floor(g.y())), cz = int(std::floor(g.z()));
    if (cx < 0 || cy < 0 || cz < 0 || cx >= bnx_ || cy >= bny_ || cz >= bnz_) {
      body_hist_[3 * std::size_t(i)] = body_hist_[3 * std::size_t(i) + 1] =
          body_hist_[3 * std::size_t(i) + 2] = 0.0f;
      continue;
    }
    const int cell = (cz * bny_ + cy) * bnx_ + cx;
    // Distinct contacts (closest points shared by neighbouring triangles are merged).
    constexpr int kMax = 8;
    Vec3 q_list[kMax];
    double depth[kMax];
    int nq = 0;
    for (int a = bcell_start_[cell]; a < bcell_start_[cell + 1]; ++a) {
      const int t = bcell_tris_[a];
      const Vec3 q = closest_point_on_triangle(pl, vert_[tri_[t][0]], vert_[tri_[t][1]],
                                               vert_[tri_[t][2]]);
      const Vec3 dq = pl - q;
      const double d2 = dq.squaredNorm();
      if (d2 >= r * r) continue;
      if (dq.dot(tri_normal_[t]) < 0.0) continue;  // centre behind this face
      bool dup = false;
      for (int b = 0; b < nq; ++b)
        if ((q_list[b] - q).squaredNorm() < 1e-12 * r * r) { dup = true; break; }
      if (dup || nq == kMax) continue;
      q_list[nq] = q;
      depth[nq] = r - std::sqrt(d2);
      ++nq;
    }
    float* h = &body_hist_[3 * std::size_t(i)];
    if (nq == 0) { h[0] = h[1] = h[2] = 0.0f; continue; }
    // One contact per surface: contacts whose normals agree within kSameSurfaceCos (near
    // coplanar triangles: a grain over a face near its edge also finds the edge of the
    // next face, at a slightly smaller depth, and would be pushed twice) keep only the
    // deepest. Contacts in a concave corner (normals apart) all stay. Greedy, deepest
    // first (ties in triangle order): deterministic.
    constexpr double kSameSurfaceCos = 0.97;  // 14°
    if (nq > 1) {
      int order[kMax];
      for (int b = 0; b < nq; ++b) order[b] = b;
      std::stable_sort(order, order + nq, [&](int a, int b) { return depth[a] > depth[b]; });
      Vec3 kept_n[kMax], kept_q[kMax];
      double kept_d[kMax];
      int nk = 0;
      for (int oi = 0; oi < nq; ++oi) {
        const int b = order[oi];
        const Vec3 nb = (pl - q_list[b]).normalized();
        bool same = false;
        for (int c = 0; c < nk; ++c)
          if (nb.dot(kept_n[c]) > kSameSurfaceCos) { same = true; break; }
        if (same) continue;
        kept_n[nk] = nb;
        kept_q[nk] = q_list[b];
        kept_d[nk] = depth[b];
        ++nk;
      }
      for (int c = 0; c < nk; ++c) { q_list[c] = kept_q[c]; depth[c] = kept_d[c]; }
      nq = nk;
    }
    const int deepest = 0;  // after the merge the deepest comes first (or nq == 1)
    const double m = 1.0 / kin_[i].inv_m;
    double* out = &cand_out_[6 * std::size_t(k)];
    for (int b = 0; b < nq; ++b) {
      const Vec3 qw = rot * q_list[b] + org;
      Vec3 nw = pw - qw;
      const double dn = nw.norm();
      nw = dn > 0.0 ? Vec3(nw / dn) : Vec3(rot.col(2));
      const double n[3] = {nw.x(), nw.y(), nw.z()};
      // Particle surface velocity at the contact minus the body's velocity there.
      const GrainKin& q = kin_[i];
      const Vec3 wp(q.wx, q.wy, q.wz);
      const Vec3 vp = Vec3(q.vx, q.vy, q.vz) - r * wp.cross(nw);
      const Vec3 vbody = vb + wb.cross(qw - org);
      const double vr[3] = {vp.x() - vbody.x(), vp.y() - vbody.y(), vp.z() - vbody.z()};
      float scratch[3] = {0.0f, 0.0f, 0.0f};  // secondary contacts: no history
      double f[3];
      hertz_mindlin_force(law, r, m, depth[b], n, vr, b == deepest ? h : scratch, dt, f);
      const Vec3 fv(f[0], f[1], f[2]);
      const Vec3 tp = (-r * nw).cross(fv);
      // Written by this particle only: no race.
      GrainLoad& l = load_[i];
      l.fx += f[0]; l.fy += f[1]; l.fz += f[2];
      l.tx += tp[0]; l.ty += tp[1]; l.tz += tp[2];
      const Vec3 tb = (qw - org).cross(-fv);
      for (int c = 0; c < 3; ++c) { out[c] -= f[c]; out[3 + c] += tb[c]; }
    }
    cand_touch_[k] = 1;
  }
  // Fixed-order reduction of the body wrench.
  for (int k = 0; k < nc; ++k) {
    if (!cand_touch_[k]) continue;
    const double* out = &cand_out_[6 * std::size_t(k)];
    body_wrench_.force_n += Vec3(out[0], out[1], out[2]);
    body_wrench_.torque_nm += Vec3(out[3], out[4], out[5]);
    ++body_contacts_;
  }
}

// f, t of every awake grain (walls and body already in) += its pair slots: the transposed
// column first, then the row, each in pair order (= the order of the serial pass).
void DemWorld::gather() {
  const int na = int(awake_list_.size());
#pragma omp parallel for schedule(static) num_threads(core::omp_team_size()) if(na >= set_.parallel_min_items)
  for (int k = 0; k < na; ++k) {
    const int i = awake_list_[k];
    GrainLoad& l = load_[i];
    double f[3] = {l.fx, l.fy, l.fz}, t[3] = {l.tx, l.ty, l.tz};
    for (int a = col_start_[i]; a < col_start_[i + 1]; ++a) {
      const int p = col_pair_[a];
      if (!touch_[p]) continue;
      for (int c = 0; c < 3; ++c) {
        f[c] -= pf_[3 * std::size_t(p) + c];
        t[c] += ptj_[3 * std::size_t(p) + c];
      }
    }
    for (int p = row_start_[i]; p < row_start_[i + 1]; ++p) {
      if (!touch_[p]) continue;
      for (int c = 0; c < 3; ++c) {
        f[c] += pf_[3 * std::size_t(p) + c];
        t[c] += pti_[3 * std::size_t(p) + c];
      }
    }
    l.fx = f[0]; l.fy = f[1]; l.fz = f[2];
    l.tx = t[0]; l.ty = t[1]; l.tz = t[2];
  }
}

void DemWorld::compute_forces(double dt) {
  auto t0 = Clock::now();
  if (list_needs_rebuild()) build_neighbour_list();
  if (active_dirty_) rebuild_active_pairs();
  timers_.neighbours_s += since(t0);
  t0 = Clock::now();
  wall_forces(dt);  // walls, then body, set f and t of the awake grains
  body_forces(dt);
  timers_.walls_body_s += since(t0);
  t0 = Clock::now();
  pair_forces(dt);  // pairs add to them
  timers_.pairs_s += since(t0);
  forces_valid_ = true;
  moved_valid_ = false;
}

// ---- integration --------------------------------------------------------------------

// The contact kernels use the half-step velocity of velocity Verlet (after the first kick),
// as LIGGGHTS nve/sphere does: the velocity as kick_drift leaves it. It is NOT extrapolated
// to the end of the step with last step's acceleration (v + ½dt·a, as before 2026-12-12):
// that explicit extrapolation of the damping force made the heavily damped
// tangential/rotational mode of a loaded contact (rotational inertia 0.4·m·r²) unstable: at
// t_c/12 a sphere held by friction under 7 N slid away and a bed at rest under its own
// weight boiled at 14 mm/s (docs/gravel.md, Time step). The restitution of a bounce hardly
// changes (−7.2 % instead of −6.1 % at t_c/12).
//
// Half kick and drift.
void DemWorld::kick_drift(double dt) {
  const int na = int(awake_list_.size());
  const double h = 0.5 * dt;
  const Vec3 g = set_.gravity_mps2;
  // Also flags whether a grain moved past half of either skin, while its position is at
  // hand (the list checks of compute_forces read the flags instead of another pass).
  const double lim = 0.25 * skin_ * skin_, lim_near = 0.25 * near_skin_ * near_skin_;
  const bool near = near_x_.size() == 3 * size();
  const double* __restrict nx = near_x_.data();
  int over = 0, over_near = 0;
#pragma omp parallel for schedule(static) num_threads(core::omp_team_size()) reduction(max : over, over_near) if(na >= set_.parallel_min_items)
  for (int k = 0; k < na; ++k) {
    const int i = awake_list_[k];
    const GrainLoad& l = load_[i];
    const double ax = h * (l.fx * l.inv_m + g.x());
    const double ay = h * (l.fy * l.inv_m + g.y());
    const double az = h * (l.fz * l.inv_m + g.z());
    const double bx = h * l.tx * l.inv_i;
    const double by = h * l.ty * l.inv_i;
    const double bz = h * l.tz * l.inv_i;
    GrainKin& q = kin_[i];
    q.vx += ax; q.vy += ay; q.vz += az;
    q.wx += bx; q.wy += by; q.wz += bz;
    GrainPos& o = pos_[i];
    const double x = o.x + dt * q.vx, y = o.y + dt * q.vy, z = o.z + dt * q.vz;
    o.x = x; o.y = y; o.z = z;
    const double dx = x - x0_[i], dy = y - y0_[i], dz = z - z0_[i];
    over = std::max(over, int(dx * dx + dy * dy + dz * dz > lim));
    if (near) {
      const double ex = x - nx[3 * i], ey = y - nx[3 * i + 1], ez = z - nx[3 * i + 2];
      over_near = std::max(over_near, int(ex * ex + ey * ey + ez * ez > lim_near));
    }
  }
  moved_past_skin_ = over != 0;
  moved_past_near_skin_ = !near || over_near != 0;
  moved_valid_ = true;
}

void DemWorld::kick(double dt) {
  const int na = int(awake_list_.size());
  const double h = 0.5 * dt;
  const Vec3 g = set_.gravity_mps2;
#pragma omp parallel for schedule(static) num_threads(core::omp_team_size()) if(na >= set_.parallel_min_items)
  for (int k = 0; k < na; ++k) {
    const int i = awake_list_[k];
    const GrainLoad& l = load_[i];
    kin_[i].vx += h * (l.fx * l.inv_m + g.x());
    kin_[i].vy += h * (l.fy * l.inv_m + g.y());
    kin_[i].vz += h * (l.fz * l.inv_m + g.z());
    kin_[i].wx += h * l.tx * l.inv_i;
    kin_[i].wy += h * l.ty * l.inv_i;
    kin_[i].wz += h * l.tz * l.inv_i;
  }
}

// Sleep/wake every bookkeeping_interval_s of simulated time (elapsed_s since the last
// update). Costs O(awake + active pairs) plus one cheap box test per sleeper when a body is
// present: a sleeper can only be woken by an awake grain it touches (an active pair) or by
// the body's box coming near.
void DemWorld::bookkeeping(double elapsed_s) {
  const int n = int(size());
  const double vs2 = set_.sleep_speed_mps * set_.sleep_speed_mps;
  const double vw2 = set_.wake_speed_mps * set_.wake_speed_mps;
  const float quiet_needed = float(set_.sleep_time_s);
  std::copy(awake_.begin(), awake_.end(), awake_next_.begin());
  // Awake grains: quiet long enough and away from the body → asleep.
  const int na = int(awake_list_.size());
  int changed = 0;
#pragma omp parallel for schedule(static) num_threads(core::omp_team_size()) reduction(+ : changed) if(na >= set_.parallel_min_items)
  for (int k = 0; k < na; ++k) {
    const int i = awake_list_[k];
    const GrainKin& q = kin_[i];
    const double v2 = q.vx * q.vx + q.vy * q.vy + q.vz * q.vz;
    const double w2 = (q.wx * q.wx + q.wy * q.wy + q.wz * q.wz) * pos_[i].r * pos_[i].r;
    if (v2 < vs2 && w2 < vs2) quiet_s_[i] += float(elapsed_s);
    else quiet_s_[i] = 0.0f;
    if (quiet_s_[i] >= quiet_needed && !near_body(i)) { awake_next_[i] = 0; ++changed; }
  }
  // The force test needs the top of the bed (the at-rest load grows with depth).
  const double g = set_.gravity_mps2.norm();
  double z_top = -1e30;
  if (set_.wake_force_factor > 0.0)
    for (int i = 0; i < n; ++i) z_top = std::max(z_top, pos_[i].z + pos_[i].r);
  // Sleepers touched by an awake grain faster than wake_speed, or pressed by one harder than
  // the force test allows, wake (flags only: the result does not depend on the order,
  // serial pass over the active pairs).
  for (const int p : active_pairs_) {
    const int i = pair_i_[p], j = pair_j_[p];
    if (awake_[i] == awake_[j]) continue;
    const int a = awake_[i] ? i : j, sl = awake_[i] ? j : i;
    if (fixed_[sl] || awake_next_[sl]) continue;
    const GrainKin& qa = kin_[a];
    const bool fast = qa.vx * qa.vx + qa.vy * qa.vy + qa.vz * qa.vz > vw2;
    if (!fast && !(set_.wake_force_factor > 0.0)) continue;
    const double dx = pos_[i].x - pos_[j].x, dy = pos_[i].y - pos_[j].y, dz = pos_[i].z - pos_[j].z;
    const double rs = pos_[i].r + pos_[j].r;
    const double d2 = dx * dx + dy * dy + dz * dz;
    if (d2 >= rs * rs) continue;
    if (!fast) {
      const double delta = rs - std::sqrt(d2);
      const double rstar = pos_[i].r * pos_[j].r / rs;
      const double f_el = 4.0 / 3.0 * pair_law_.e_star_pa * std::sqrt(rstar) * delta *
                          std::sqrt(delta);
      const double depth = std::max(0.0, z_top - pos_[sl].z);
      const double f_rest = g / kin_[sl].inv_m * (1.0 + depth / (2.0 * pos_[sl].r));
      if (f_el <= set_.wake_force_factor * f_rest) continue;
    }
    awake_next_[sl] = 1;
    quiet_s_[sl] = 0.0f;
    ++changed;
  }
  // Sleepers near the body wake. Only the grid cells around the body's box are visited: a
  // sleeper is within skin/2 of where the last list build put it in the grid (it was
  // checked every step while it moved), and cell_of clamps both the grains and the corners.
  if (!tri_.empty()) {
    const double m = r_max_ + wake_margin_m() + 0.5 * skin_;
    int a0, b0, c0, a1, b1, c1;
    cell_of(body_world_lo_.x() - m, body_world_lo_.y() - m, body_world_lo_.z() - m, a0, b0, c0);
    cell_of(body_world_hi_.x() + m, body_world_hi_.y() + m, body_world_hi_.z() + m, a1, b1, c1);
    for (int c = c0; c <= c1; ++c)
      for (int b = b0; b <= b1; ++b)
        for (int a = a0; a <= a1; ++a) {
          const int cell = (c * gy_ + b) * gx_ + a;
          for (int k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
            const int i = cell_items_[k];
            if (awake_[i] || awake_next_[i] || fixed_[i] || !near_body(std::size_t(i))) continue;
            awake_next_[i] = 1;
            quiet_s_[i] = 0.0f;
            ++changed;
          }
        }
  }
  if (changed == 0) return;
  for (int i = 0; i < n; ++i) {
    if (awake_[i] != awake_next_[i]) {  // asleep: at rest; woken: starts without force
      if (awake_[i]) {
        GrainKin& q = kin_[i];
        q.vx = q.vy = q.vz = q.wx = q.wy = q.wz = 0.0;
      }
      GrainLoad& l = load_[i];
      l.fx = l.fy = l.fz = l.tx = l.ty = l.tz = 0.0;
    }
    awake_[i] = awake_next_[i];
  }
  active_dirty_ = true;
}

void DemWorld::step(double dt) {
  if (!forces_valid_) compute_forces(dt);
  auto t0 = Clock::now();
  kick_drift(dt);
  timers_.gather_integrate_s += since(t0);
  compute_forces(dt);
  t0 = Clock::now();
  kick(dt);
  timers_.gather_integrate_s += since(t0);
  // The body moves with its velocity (pose advanced for the next step).
  if (!tri_.empty()) {
    const Vec3 w = body_.angular_velocity_radps;
    const double wn = w.norm();
    Eigen::Isometry3d next = body_.pose;
    next.translation() += body_.linear_velocity_mps * dt;
    if (wn > 0.0) next.linear() = Eigen::AngleAxisd(wn * dt, w / wn).toRotationMatrix() * next.linear();
    body_.pose = next;
    update_body_bounds();
  }
  ++timers_.steps;
  since_bookkeeping_s_ += dt;
  if (set_.sleep && list_valid_ &&
      since_bookkeeping_s_ >= set_.bookkeeping_interval_s * (1.0 - 1e-9)) {
    t0 = Clock::now();
    bookkeeping(since_bookkeeping_s_);
    since_bookkeeping_s_ = 0.0;
    if (active_dirty_) rebuild_active_pairs();
    timers_.bookkeeping_s += since(t0);
  }
}

// ---- queries ------------------------------------------------------------------------

double DemWorld::kinetic_energy_j() const {
  double e = 0.0;
  for (std::size_t i = 0; i < size(); ++i) {
    const double m = 1.0 / kin_[i].inv_m, in = 1.0 / load_[i].inv_i;
    e += 0.5 * m * (kin_[i].vx * kin_[i].vx + kin_[i].vy * kin_[i].vy + kin_[i].vz * kin_[i].vz) +
         0.5 * in * (kin_[i].wx * kin_[i].wx + kin_[i].wy * kin_[i].wy + kin_[i].wz * kin_[i].wz);
  }
  return e;
}

double DemWorld::potential_energy_j() const {
  double e = 0.0;
  for (std::size_t i = 0; i < size(); ++i)
    e -= (1.0 / kin_[i].inv_m) * set_.gravity_mps2.dot(position(i));
  return e;
}

double DemWorld::elastic_energy_j() const {
  double e = 0.0;
  for (std::size_t p = 0; p < pair_j_.size(); ++p) {
    const int i = pair_i_[p], j = pair_j_[p];
    const double d = (position(i) - position(j)).norm();
    const double delta = pos_[i].r + pos_[j].r - d;
    if (delta > 0.0)
      e += hertz_elastic_energy(pair_law_, pos_[i].r * pos_[j].r / (pos_[i].r + pos_[j].r), delta);
  }
  for (std::size_t i = 0; i < size(); ++i) {
    const GrainPos& o = pos_[i];
    const double dist[kWalls] = {o.z - box_.z_floor, o.x - box_.x_min, box_.x_max - o.x,
                                 o.y - box_.y_min, box_.y_max - o.y};
    for (double dw : dist)
      if (dw < pos_[i].r) e += hertz_elastic_energy(wall_law_, pos_[i].r, pos_[i].r - dw);
  }
  return e;
}

double DemWorld::max_speed_mps() const {
  double v2 = 0.0;
  for (std::size_t i = 0; i < size(); ++i)
    v2 = std::max(v2, kin_[i].vx * kin_[i].vx + kin_[i].vy * kin_[i].vy + kin_[i].vz * kin_[i].vz);
  return std::sqrt(v2);
}

int DemWorld::contact_count() const {
  int c = 0;
  for (std::size_t p = 0; p < pair_j_.size(); ++p) {
    const int i = pair_i_[p], j = pair_j_[p];
    const double rs = pos_[i].r + pos_[j].r;
    if ((position(i) - position(j)).squaredNorm() < rs * rs) ++c;
  }
  return c;
}

bool DemWorld::finite() const {
  for (std::size_t i = 0; i < size(); ++i)
    if (!std::isfinite(pos_[i].x + pos_[i].y + pos_[i].z + kin_[i].vx + kin_[i].vy + kin_[i].vz))
      return false;
  return true;
}

std::uint64_t DemWorld::state_hash() const {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](double v) {
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    for (int k = 0; k < 8; ++k) {
      h ^= (b >> (8 * k)) & 0xffu;
      h *= 1099511628211ull;
    }
  };
  for (std::size_t i = 0; i < size(); ++i) {
    const GrainPos& o = pos_[i];
    const GrainKin& q = kin_[i];
    mix(o.x); mix(o.y); mix(o.z); mix(q.vx); mix(q.vy); mix(q.vz);
    mix(q.wx); mix(q.wy); mix(q.wz);
  }
  return h;
}

void DemWorld::wake_all() {
  for (std::size_t i = 0; i < size(); ++i) {
    if (!awake_[i]) {
      GrainLoad& l = load_[i];
      l.fx = l.fy = l.fz = l.tx = l.ty = l.tz = 0.0;
    }
    awake_[i] = fixed_[i] ? 0 : 1;
  }
  std::fill(quiet_s_.begin(), quiet_s_.end(), 0.0f);
  active_dirty_ = true;
  rebuild_active_pairs();
}

void DemWorld::sleep_all() {
  std::fill(awake_.begin(), awake_.end(), char(0));
  for (GrainKin& q : kin_) q.vx = q.vy = q.vz = q.wx = q.wy = q.wz = 0.0;
  for (GrainLoad& l : load_) l.fx = l.fy = l.fz = l.tx = l.ty = l.tz = 0.0;
  active_dirty_ = true;
  rebuild_active_pairs();
}

void DemWorld::translate(const Vec3& d) {
  near_dirty_ = true;
  for (std::size_t i = 0; i < size(); ++i) {
    pos_[i].x += d.x(); pos_[i].y += d.y(); pos_[i].z += d.z();
    x0_[i] += d.x(); y0_[i] += d.y(); z0_[i] += d.z();
  }
  box_.x_min += d.x(); box_.x_max += d.x();
  box_.y_min += d.y(); box_.y_max += d.y();
  box_.z_floor += d.z(); box_.z_ceiling += d.z();
}

void DemWorld::remove_where(const std::vector<char>& remove) {
  std::size_t w = 0;
  for (std::size_t i = 0; i < size(); ++i) {
    if (remove[i]) continue;
    for (auto* a : {&x0_, &y0_, &z0_}) (*a)[w] = (*a)[i];
    pos_[w] = pos_[i];
    kin_[w] = kin_[i];
    load_[w] = load_[i];
    awake_[w] = awake_[i];
    fixed_[w] = fixed_[i];
    quiet_s_[w] = quiet_s_[i];
    for (int c = 0; c < kWalls * kHist; ++c)
      wall_hist_[w * kWalls * kHist + c] = wall_hist_[i * kWalls * kHist + c];
    ++w;
  }
  for (auto* a : {&x0_, &y0_, &z0_}) a->resize(w);
  pos_.resize(w);
  kin_.resize(w);
  load_.resize(w);
  awake_.resize(w);
  fixed_.resize(w);
  awake_next_ = awake_;
  quiet_s_.resize(w);
  wall_hist_.resize(w * kWalls * kHist);
  body_hist_.assign(3 * w, 0.0f);
  wall_touch_.assign(w, 1);
  r_max_ = 0.0; r_min_ = 1e30;
  for (const GrainPos& g : pos_) { r_max_ = std::max(r_max_, g.r); r_min_ = std::min(r_min_, g.r); }
  old_row_start_.clear();
  clear_pairs();
}

void DemWorld::sort_spatially() {
  const int n = int(size());
  if (n == 0) return;
  if (!list_valid_) build_neighbour_list();
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return particle_cell_[a] < particle_cell_[b]; });
  auto permute = [&](auto& v, int width) {
    auto copy = v;
    for (int k = 0; k < n; ++k)
      for (int c = 0; c < width; ++c) v[std::size_t(k) * width + c] = copy[std::size_t(order[k]) * width + c];
  };
  for (auto* a : {&x0_, &y0_, &z0_}) permute(*a, 1);
  permute(pos_, 1);
  permute(kin_, 1);
  permute(load_, 1);
  permute(awake_, 1);
  permute(fixed_, 1);
  permute(quiet_s_, 1);
  permute(wall_hist_, kWalls * kHist);
  permute(body_hist_, 3);
  std::fill(wall_touch_.begin(), wall_touch_.end(), char(1));
  old_row_start_.clear();
  clear_pairs();
}

// ---- state I/O ----------------------------------------------------------------------

namespace {
template <typename T>
void put(std::ostream& o, const std::vector<T>& v) {
  const std::uint64_t n = v.size();
  o.write(reinterpret_cast<const char*>(&n), sizeof n);
  o.write(reinterpret_cast<const char*>(v.data()), std::streamsize(n * sizeof(T)));
}
template <typename T>
void get(std::istream& in, std::vector<T>& v, std::uint64_t expect) {
  std::uint64_t n = 0;
  in.read(reinterpret_cast<char*>(&n), sizeof n);
  if (!in || n != expect) throw std::runtime_error("gravel state: bad array length");
  v.resize(n);
  in.read(reinterpret_cast<char*>(v.data()), std::streamsize(n * sizeof(T)));
  if (!in) throw std::runtime_error("gravel state: truncated");
}
}  // namespace

void DemWorld::write_state(std::ostream& out) const {
  const std::uint64_t n = size();
  out.write(reinterpret_cast<const char*>(&n), sizeof n);
  // One array per component (the format of the packed-struct-free versions; bed files stay
  // valid).
  std::vector<double> c(n);
  auto column = [&](auto get_value) {
    for (std::size_t i = 0; i < n; ++i) c[i] = get_value(i);
    put(out, c);
  };
  column([&](std::size_t i) { return pos_[i].x; });
  column([&](std::size_t i) { return pos_[i].y; });
  column([&](std::size_t i) { return pos_[i].z; });
  column([&](std::size_t i) { return kin_[i].vx; });
  column([&](std::size_t i) { return kin_[i].vy; });
  column([&](std::size_t i) { return kin_[i].vz; });
  column([&](std::size_t i) { return kin_[i].wx; });
  column([&](std::size_t i) { return kin_[i].wy; });
  column([&](std::size_t i) { return kin_[i].wz; });
  column([&](std::size_t i) { return pos_[i].r; });
  put(out, awake_);
  put(out, quiet_s_);
  put(out, wall_hist_);
  const double boxv[6] = {box_.x_min, box_.x_max, box_.y_min, box_.y_max, box_.z_floor,
                          box_.z_ceiling};
  out.write(reinterpret_cast<const char*>(boxv), sizeof boxv);
  // Contact history as a CSR list (valid list only; else empty).
  const bool have = list_valid_;
  std::vector<int> rs = have ? row_start_ : std::vector<int>(n + 1, 0);
  put(out, rs);
  put(out, have ? pair_j_ : std::vector<int>{});
  put(out, have ? hist_ : std::vector<float>{});
}

void DemWorld::read_state(std::istream& in) {
  std::uint64_t n = 0;
  in.read(reinterpret_cast<char*>(&n), sizeof n);
  if (!in || n > (1u << 26)) throw std::runtime_error("gravel state: bad particle count");
  std::vector<double> col[9];
  for (auto& a : col) get(in, a, n);
  std::vector<double> radii;
  get(in, radii, n);
  get(in, awake_, n);
  get(in, quiet_s_, n);
  get(in, wall_hist_, n * kWalls * kHist);
  double boxv[6];
  in.read(reinterpret_cast<char*>(boxv), sizeof boxv);
  if (!in) throw std::runtime_error("gravel state: truncated box");
  box_ = DemBox{boxv[0], boxv[1], boxv[2], boxv[3], boxv[4], boxv[5]};
  std::vector<int> rs, pj;
  std::vector<float> hs;
  get(in, rs, n + 1);
  std::uint64_t np = 0;
  {
    const auto pos = in.tellg();
    in.read(reinterpret_cast<char*>(&np), sizeof np);
    in.seekg(pos);
  }
  if (rs[n] < 0 || std::uint64_t(rs[n]) != np) throw std::runtime_error("gravel state: bad pairs");
  get(in, pj, np);
  get(in, hs, np * kHist);
  for (double r : radii)
    if (!(r > 0.0)) throw std::runtime_error("gravel state: bad radius");
  for (int v : pj)
    if (v < 0 || std::uint64_t(v) >= n) throw std::runtime_error("gravel state: bad pair index");
  r_max_ = 0.0; r_min_ = 1e30;
  load_.resize(n);
  pos_.resize(n);
  kin_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double r = radii[i];
    double inv_m, inv_i;
    grain_inverses(r, inv_m, inv_i);
    r_max_ = std::max(r_max_, r); r_min_ = std::min(r_min_, r);
    load_[i] = GrainLoad{0.0, 0.0, 0.0, 0.0, 0.0, 0.0, inv_m, inv_i};
    pos_[i] = GrainPos{col[0][i], col[1][i], col[2][i], r};
    kin_[i] = GrainKin{col[3][i], col[4][i], col[5][i], col[6][i], col[7][i], col[8][i], r, inv_m};
  }
  x0_ = col[0]; y0_ = col[1]; z0_ = col[2];
  awake_next_ = awake_;
  fixed_.assign(n, 0);
  body_hist_.assign(3 * n, 0.0f);
  wall_touch_.assign(n, 1);
  clear_pairs();
  // The loaded list seeds the history carry-over of the first build.
  row_start_ = rs; pair_j_ = pj; hist_ = hs;
  build_neighbour_list();
  rebuild_active_pairs();
}

}  // namespace tarsus::gravel
