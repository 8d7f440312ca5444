#pragma once
// Divergence-free SPH (Bender & Koschier 2015, "Divergence-Free Smoothed Particle
// Hydrodynamics"; 2017 TVCG version, Alg. 1–3) with Akinci et al. 2012 boundary particles.
//
// One step (STYLE 3) is the recipe
//   boundary      body particles posed (kinematic), culled to the domain
//   window        the fluid to solve: within FluidParams::active_margin_m of the body's
//                 box (all of it without a margin or a body); the rest is held at rest
//   neighbours    cell lists (counting sort, cell = support H), per-particle lists with
//                 cached kernel gradients (fluid–fluid and fluid–boundary), and in the
//                 same sweep the density ρ_i/ρ0 = Σ_j V0 W_ij + Σ_b V_b W_ib and the
//                 DFSPH factor α_i (eq. 8 with volumes)
//   divergence    divergence-free solver: Dρ/Dt → 0 (Alg. 2)
//   forces        gravity + laminar viscosity (Morris/Monaghan form, 2(d+2)ν Σ …)
//   pressure      constant-density solver: ρ* → ρ0 (Alg. 3)
//   integrate     x += Δt·v, body pose advanced, safety net for escaped particles
// Densities are ratios ρ/ρ0 and pressures are stored as κ = p/ρ0 (m²/s²): the velocity
// update of both solvers is Δv_i = −Δt Σ_j V0 (κ_i + κ_j) ∇W_ij − Δt Σ_b V_b κ_i ∇W_ib.
// The force on the body is the opposite of what its boundary particles do to the fluid
// (Akinci 2012, eq. 10), accumulated over every solver iteration as an impulse.
//
// Determinism: every pass is a per-particle gather writing only particle i; reductions
// (errors, maxima, body impulse) are serial in index order, so results do not depend on
// the thread count. Arrays are sized by set_fluid/set_*boundary/set_body; step() does
// not allocate.
#include <cstdint>
#include <vector>

#include "tarsus/core/vec.hpp"
#include "tarsus/env/fluid/fluid_params.hpp"
#include "tarsus/env/fluid/sph_kernel.hpp"

namespace tarsus::fluid {

struct StepStats {
  double dt_s = 0.0;
  int density_iterations = 0;
  int divergence_iterations = 0;
  double density_error = 0.0;     // final mean compression
  double divergence_error = 0.0;  // final mean Δt·Dρ/Dt / ρ0
  double max_speed_mps = 0.0;
  int truncated_neighbours = 0;   // particles whose neighbour list overflowed (should be 0)
  int escaped = 0;                // particles put back into the domain by the safety net
  int active = 0;                 // fluid particles solved (the active window; all without one)
  bool finite = true;
};

// Accumulated wall time per stage (s).
struct StageTimes {
  double boundary_s = 0, neighbours_s = 0, density_s = 0, divergence_s = 0, forces_s = 0,
         pressure_s = 0, integrate_s = 0;
  double total() const {
    return boundary_s + neighbours_s + density_s + divergence_s + forces_s + pressure_s +
           integrate_s;
  }
};

// A uniform cell list over a box (cell size = support radius; points outside are clamped
// into the border cells, which keeps every pair closer than H in adjacent cells).
class CellGrid {
 public:
  void init(const Vec3& lo, const Vec3& hi, double cell_m);
  // Serial stable counting sort of the n points: cell_start(c)..cell_start(c+1) index sorted().
  void build(const double* x, const double* y, const double* z, std::size_t n);
  int cell_of(double x, double y, double z) const;
  void cell_coords(double x, double y, double z, int& i, int& j, int& k) const;
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int nz() const { return nz_; }
  int index(int i, int j, int k) const { return (k * ny_ + j) * nx_ + i; }
  // The lower faces of cell column i, row j and layer k (lo + i·cell …). A point of a cell
  // other than the last lies below its upper face, of one other than the first above its
  // lower face (up to rounding); the edge cells also hold the points clamped into them.
  double face_x(int i) const { return lo_.x() + i * cell_m_; }
  double face_y(int j) const { return lo_.y() + j * cell_m_; }
  double face_z(int k) const { return lo_.z() + k * cell_m_; }
  std::int32_t cell_start(int c) const { return start_[static_cast<std::size_t>(c)]; }
  const std::vector<std::int32_t>& sorted() const { return sorted_; }
  // Reserves for n points (build() then does not allocate up to n).
  void reserve(std::size_t n);

 private:
  Vec3 lo_ = Vec3::Zero();
  double inv_cell_ = 1.0, cell_m_ = 1.0;
  int nx_ = 1, ny_ = 1, nz_ = 1;
  std::vector<std::int32_t> start_;   // (cells + 1)
  std::vector<std::int32_t> cell_;    // (n) cell of each point
  std::vector<std::int32_t> sorted_;  // (n) point indices by cell, stable
};

// Σ W(x) over a cubic lattice of the spacing through the origin (plane: its z = 0 layer).
double lattice_sum(double support_m, double spacing_m, bool plane);

// Akinci 2012 boundary volumes V_b = γ / Σ_k W(x_b − x_k) over the set's own particles,
// with γ = Σ_plane W / Σ_lattice W so that a flat wall sampled at the fluid spacing gets
// V_b = V0 and adds exactly the mirrored first fluid layer's density (plain Akinci, γ = 1,
// over-counts it by ~15 % with a single layer and the fluid starts compressed at walls).
std::vector<double> akinci_volumes(const std::vector<Vec3>& points, double support_m,
                                   double spacing_m);

class DfsphSolver {
 public:
  // Neighbour list capacities: 64 fluid and 48 boundary neighbours at H = 2 d0 (~33 and
  // ~10 at rest), scaled with the support's volume and area for wider kernels.
  static int fluid_neighbour_capacity(double support_factor);
  static int boundary_neighbour_capacity(double support_factor);

  // domain: the box the fluid may occupy (grid extent; escaped particles are put back).
  DfsphSolver(const FluidParams& params, const Vec3& domain_lo, const Vec3& domain_hi);

  void set_fluid(const std::vector<Vec3>& positions);  // velocities zero
  void set_static_boundary(const std::vector<Vec3>& positions);
  // Body particles in the body frame (volumes from the set itself); empty clears it.
  void set_body(const std::vector<Vec3>& local_positions);
  // Pose and (constant over the step) velocity of the body frame at the start of the next step.
  void set_body_motion(const Eigen::Isometry3d& pose, const Vec3& v_mps, const Vec3& w_radps);
  const Eigen::Isometry3d& body_pose() const { return body_pose_; }

  // Largest stable step: CFL cfl·d0/v_max (fluid and body speeds), capped at max_dt_s.
  double stable_dt() const;
  // The step that covers remaining_s in equal steps no longer than min(stable_dt(), cap_s).
  // Callers step by this, not by min(stable_dt(), remaining): a short remainder step kicks
  // every particle (the solver removes the residual density error ~1e-3 within the step,
  // Δv ∝ 1/Δt) and the warm start carries that step's inflated κ into the next one; at
  // d0 = 3.33 mm one remainder step of the tank's settle set the whole tank moving at 3 m/s.
  double even_dt(double remaining_s, double cap_s = 1.0) const;
  // How many such equal steps cover remaining_s (even_dt = remaining_s / even_steps).
  int even_steps(double remaining_s, double cap_s = 1.0) const;
  void step(double dt_s);
  const StepStats& last_stats() const { return stats_; }
  const StageTimes& stage_times() const { return times_; }
  void reset_stage_times() { times_ = {}; }

  // Impulse of the fluid on the body (N·s) and its moment about the body-frame origin
  // (N·m·s, world frame) accumulated since the last take_body_impulse().
  void take_body_impulse(Vec3& impulse_ns, Vec3& angular_impulse_nms);

  std::size_t fluid_count() const { return px_.size(); }
  // Whether particle i was solved in the last step (FluidParams::active_margin_m).
  bool active(std::size_t i) const { return awake_[i] != 0; }
  std::size_t boundary_count() const { return bx_.size(); }
  std::size_t static_boundary_count() const { return n_static_; }
  std::size_t body_particle_count() const { return body_local_.size(); }
  Vec3 position(std::size_t i) const { return {px_[i], py_[i], pz_[i]}; }
  Vec3 velocity(std::size_t i) const { return {vx_[i], vy_[i], vz_[i]}; }
  void set_velocity(std::size_t i, const Vec3& v) { vx_[i] = v.x(); vy_[i] = v.y(); vz_[i] = v.z(); }
  double density_ratio(std::size_t i) const { return rho_[i]; }
  // Fluid neighbours of particle i within the support in the last step.
  int fluid_neighbours(std::size_t i) const { return nf_count_[i]; }
  // Pressure of the last step, p = ρ0 Σ κ over both solvers' iterations (Pa).
  double pressure_pa(std::size_t i) const { return params_.density_kg_per_m3 * kappa_sum_[i]; }
  const FluidParams& params() const { return params_; }
  double particle_mass_kg() const { return mass_; }
  double particle_volume_m3() const { return v0_; }
  double support_m() const { return kernel_.h; }
  // Multiplies every fluid velocity by f (relaxation damping).
  void scale_velocities(double f);
  // FNV-1a hash of positions and velocities (determinism tests).
  std::uint64_t state_hash() const;

 private:
  void pose_body();
  void update_window();
  // κ = p/ρ0 of a held particle: hydrostatic below the surface of the fluid as set.
  double held_kappa(std::size_t i) const;
  void find_neighbours();
  void divergence_solve(double dt);
  void non_pressure_forces(double dt);
  void pressure_solve(double dt);
  void integrate(double dt);
  // Shared by both solvers: κ_i from the source term, velocity update, new source term.
  void apply_kappa(double dt);
  void density_advection(double dt);
  void divergence_advection();

  FluidParams params_;
  CubicSplineKernel kernel_;
  double v0_ = 0.0, mass_ = 0.0, nu_ = 0.0;
  Vec3 lo_, hi_;
  CellGrid fluid_grid_, boundary_grid_;

  // Fluid (n), SoA.
  std::vector<double> px_, py_, pz_, vx_, vy_, vz_;
  std::vector<double> rho_, factor_, adv_, kappa_, kappa_sum_, ax_, ay_, az_;
  std::vector<double> kappa_density_;  // (n) density solver's κ of the last step (warm start)
  // Per-particle impulse on the body in this step (n): force and moment parts.
  std::vector<double> jfx_, jfy_, jfz_, jtx_, jty_, jtz_;
  std::vector<std::uint8_t> touches_body_;
  // The active window: the particles solved this step, ascending (all of them without a
  // window); awake_ (n) flags them. A held particle is at rest and pushes with its
  // hydrostatic κ, kept in kappa_density_, in the density solver's warm-start pass only
  // (κ = 0 otherwise).
  std::vector<std::int32_t> active_;
  std::vector<std::uint8_t> awake_;
  Vec3 body_lo_ = Vec3::Zero(), body_hi_ = Vec3::Zero();  // posed body's box (world)
  bool body_posed_ = false;
  double surface_z_ = 0.0;  // highest fluid particle of set_fluid (the resting surface)
  std::vector<double> sx_, sy_, sz__;  // (n) positions in the fluid grid's cell order
  // Neighbour lists (n × cap) with cached ∇W (float).
  int max_fluid_ = 64, max_boundary_ = 48;  // list capacities (per particle)
  std::vector<std::int32_t> nf_count_, nb_count_;
  std::vector<std::int32_t> nf_idx_, nb_idx_;
  std::vector<float> nf_gx_, nf_gy_, nf_gz_, nb_gx_, nb_gy_, nb_gz_;

  // Boundary: static walls first, then active body particles.
  std::size_t n_static_ = 0;
  std::vector<double> bx_, by_, bz_, bvx_, bvy_, bvz_, bvol_;
  std::vector<double> sbx_, sby_, sbz_;  // active boundary positions in its grid's cell order
  std::vector<double> static_x_, static_y_, static_z_, static_vol_;
  std::vector<Vec3> body_local_;
  std::vector<double> body_vol_;
  Eigen::Isometry3d body_pose_ = Eigen::Isometry3d::Identity();
  Vec3 body_v_ = Vec3::Zero(), body_w_ = Vec3::Zero();
  std::size_t n_boundary_active_ = 0;

  Vec3 impulse_ = Vec3::Zero(), angular_impulse_ = Vec3::Zero();
  StepStats stats_;
  StageTimes times_;
};

}  // namespace tarsus::fluid
