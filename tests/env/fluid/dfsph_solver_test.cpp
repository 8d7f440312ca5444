#include "tarsus/env/fluid/dfsph_solver.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "tarsus/core/rng.hpp"
#include "tarsus/env/fluid/particle_sampling.hpp"
#include "tarsus/env/fluid/tank.hpp"

namespace tarsus::fluid {
namespace {

TEST(CellGrid, FindsEveryPairCloserThanTheCell) {
  // Random points (some outside the box: clamped) vs brute force.
  std::vector<double> x(400), y(400), z(400);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = -0.02 + 0.14 * static_cast<double>((i * 7919) % 1000) / 1000.0;
    y[i] = 0.1 * static_cast<double>((i * 104729) % 997) / 997.0;
    z[i] = 0.1 * static_cast<double>((i * 1299709) % 991) / 991.0;
  }
  CellGrid g;
  const double h = 0.015;
  g.init(Vec3::Zero(), Vec3(0.1, 0.1, 0.1), h);
  g.build(x.data(), y.data(), z.data(), x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    int ci, cj, ck;
    g.cell_coords(x[i], y[i], z[i], ci, cj, ck);
    std::size_t found = 0, brute = 0;
    for (int k = std::max(0, ck - 1); k <= std::min(g.nz() - 1, ck + 1); ++k)
      for (int j = std::max(0, cj - 1); j <= std::min(g.ny() - 1, cj + 1); ++j)
        for (int a = std::max(0, ci - 1); a <= std::min(g.nx() - 1, ci + 1); ++a) {
          const int c = g.index(a, j, k);
          for (auto s = g.cell_start(c); s < g.cell_start(c + 1); ++s) {
            const auto q = static_cast<std::size_t>(g.sorted()[static_cast<std::size_t>(s)]);
            const double r2 = std::pow(x[i] - x[q], 2) + std::pow(y[i] - y[q], 2) +
                              std::pow(z[i] - z[q], 2);
            found += r2 < h * h ? 1 : 0;
          }
        }
    for (std::size_t q = 0; q < x.size(); ++q) {
      const double r2 =
          std::pow(x[i] - x[q], 2) + std::pow(y[i] - y[q], 2) + std::pow(z[i] - z[q], 2);
      brute += r2 < h * h ? 1 : 0;
    }
    EXPECT_EQ(found, brute) << i;
  }
}

TEST(Akinci, PlaneVolumesAreUniformAndPositive) {
  FluidParams p;
  const auto pts = sample_box_surface(Vec3(0, 0, 0), Vec3(0.1, 0.1, 0.05), p.spacing_m, true);
  const double h = 2.0 * p.spacing_m;
  const auto vol = akinci_volumes(pts, h, p.spacing_m);
  for (double v : vol) EXPECT_GT(v, 0.0);
  // The floor's centre (a flat wall) gets the fluid particle volume V0 = 1/Σ_lattice W.
  std::size_t c = 0;
  for (std::size_t i = 0; i < pts.size(); ++i)
    if ((pts[i] - Vec3(0.05, 0.05, 0)).norm() < (pts[c] - Vec3(0.05, 0.05, 0)).norm()) c = i;
  EXPECT_NEAR(vol[c], 1.0 / lattice_sum(h, p.spacing_m, false), 1e-9);
}

// The neighbour sweep computes the density (fused with the list build): it must equal the
// brute-force Σ V0 W over all fluid pairs plus Σ V_b W over the wall particles, and list
// every fluid pair within the support, also for the
// widest kernel a preset may ask for (H = 3 d0, ~113 neighbours: the lists were a fixed 64
// long and silently dropped the rest).
TEST(Dfsph, DensityOfTheNeighbourSweepMatchesBruteForce) {
  for (const double support : {2.0, 3.0}) {
    FluidParams p;
    p.spacing_m = 0.01;
    p.support_factor = support;
    const Vec3 lo(0, 0, 0), hi(0.06, 0.05, 0.05);
    DfsphSolver s(p, lo, Vec3(0.06, 0.05, 0.1));
    std::vector<Vec3> fluid = fill_block(lo, hi, p.spacing_m);
    for (std::size_t i = 0; i < fluid.size(); ++i)  // off the lattice, deterministically
      fluid[i] += 1e-3 * Vec3(std::sin(1.0 * i), std::cos(2.0 * i), std::sin(3.0 * i));
    const std::vector<Vec3> walls = container_walls(p, lo, Vec3(0.06, 0.05, 0.1));
    s.set_fluid(fluid);
    s.set_static_boundary(walls);
    s.step(1e-4);  // rho_ is of the positions at the start of the step (the fluid vector)
    EXPECT_EQ(s.last_stats().truncated_neighbours, 0) << "H = " << support << " d0";
    const CubicSplineKernel w(s.support_m());
    const std::vector<double> vol = akinci_volumes(walls, s.support_m(), p.spacing_m);
    const double h2 = s.support_m() * s.support_m();
    for (std::size_t i = 0; i < fluid.size(); ++i) {
      // Every pair with r² < H² is in the list (the sweep skips rows and cells by a bound
      // on their faces; a pair just inside the support adds almost nothing to ρ, so the
      // count checks what the density cannot).
      int within = 0;
      for (std::size_t q = 0; q < fluid.size(); ++q) {
        const double dx = fluid[i].x() - fluid[q].x(), dy = fluid[i].y() - fluid[q].y(),
                     dz = fluid[i].z() - fluid[q].z();
        within += q != i && dx * dx + dy * dy + dz * dz < h2 ? 1 : 0;
      }
      ASSERT_EQ(s.fluid_neighbours(i), within) << "particle " << i << ", H = " << support << " d0";
      double d = 0.0;
      for (const Vec3& q : fluid) d += s.particle_volume_m3() * w.W((fluid[i] - q).norm());
      for (std::size_t b = 0; b < walls.size(); ++b) d += vol[b] * w.W((fluid[i] - walls[b]).norm());
      ASSERT_NEAR(s.density_ratio(i), d, 1e-9) << "particle " << i << ", H = " << support << " d0";
    }
  }
}

// The same with a body whose particles reach 1.9 cm (almost H) beyond the domain's
// +x side: those beyond the grid are clamped into its last cells, which the sweep's row
// skipping must not rely on. All fluid is solved (no window), so every density is fresh.
TEST(Dfsph, DensityMatchesBruteForceWithABodyBeyondTheGrid) {
  FluidParams p;
  p.spacing_m = 0.01;
  p.support_factor = 2.0;
  p.active_margin_m = 0.0;
  const Vec3 lo(0, 0, 0), hi(0.06, 0.05, 0.05);
  DfsphSolver s(p, lo, Vec3(0.06, 0.05, 0.1));
  std::vector<Vec3> fluid = fill_block(lo, hi, p.spacing_m);
  for (std::size_t i = 0; i < fluid.size(); ++i)
    fluid[i] += 1e-3 * Vec3(std::sin(1.0 * i), std::cos(2.0 * i), std::sin(3.0 * i));
  std::vector<Vec3> body;
  for (double y = 0.004; y < 0.05; y += 0.01)
    for (double z = 0.003; z < 0.05; z += 0.01)
      for (double x = 0.059; x < 0.08; x += 0.01) body.push_back(Vec3(x, y, z));
  s.set_fluid(fluid);
  s.set_body(body);
  s.set_body_motion(Eigen::Isometry3d::Identity(), Vec3::Zero(), Vec3::Zero());
  s.step(1e-4);
  ASSERT_EQ(s.last_stats().truncated_neighbours, 0);
  const CubicSplineKernel w(s.support_m());
  const std::vector<double> vol = akinci_volumes(body, s.support_m(), p.spacing_m);
  int near_body = 0;
  for (std::size_t i = 0; i < fluid.size(); ++i) {
    double d = 0.0;
    for (const Vec3& q : fluid) d += s.particle_volume_m3() * w.W((fluid[i] - q).norm());
    double from_body = 0.0;
    for (std::size_t b = 0; b < body.size(); ++b) from_body += vol[b] * w.W((fluid[i] - body[b]).norm());
    near_body += from_body > 0.0 ? 1 : 0;
    ASSERT_NEAR(s.density_ratio(i), d + from_body, 1e-9) << "particle " << i;
  }
  EXPECT_GE(near_body, 40);  // the two fluid columns nearest the body see it
}

TEST(Dfsph, EvenDtSplitsWhatRemainsIntoEqualStableSteps) {
  FluidParams p;  // max_dt_s 1 ms; fluid at rest, so stable_dt() = 1 ms
  p.spacing_m = 0.01;
  const Vec3 lo(0, 0, 0);
  DfsphSolver s(p, lo, Vec3(0.05, 0.05, 0.1));
  s.set_fluid(fill_block(lo, Vec3(0.05, 0.05, 0.05), p.spacing_m));
  ASSERT_DOUBLE_EQ(s.stable_dt(), 1e-3);
  EXPECT_DOUBLE_EQ(s.even_dt(1e-3), 1e-3);
  EXPECT_DOUBLE_EQ(s.even_dt(2.5e-3), 2.5e-3 / 3);
  EXPECT_EQ(s.even_steps(2.5e-3), 3);
  EXPECT_DOUBLE_EQ(s.even_dt(1e-3 + 1e-6), (1e-3 + 1e-6) / 2);  // not 1 ms, then 1 µs
  EXPECT_DOUBLE_EQ(s.even_dt(0.4e-3), 0.4e-3);
  EXPECT_DOUBLE_EQ(s.even_dt(1e-2, 4e-4), 1e-2 / 25);
}

// threads 0: the team changes every few steps (1, 2, 1, …), as it does when the
// evaluation beside this one finishes (core/core_share.hpp).
std::uint64_t dam_break_hash(int threads) {
  omp_set_num_threads(std::max(1, threads));
  FluidParams p;
  p.spacing_m = 0.01;
  const Vec3 lo(0, 0, 0);
  DfsphSolver s(p, lo, Vec3(0.3, 0.05, 0.2));
  s.set_fluid(fill_block(lo, Vec3(0.08, 0.05, 0.12), p.spacing_m));
  s.set_static_boundary(container_walls(p, lo, Vec3(0.3, 0.05, 0.15)));
  for (int i = 0; i < 40; ++i) {
    if (threads == 0) omp_set_num_threads(1 + (i / 3) % 2);
    s.step(s.stable_dt());
  }
  return s.state_hash();
}

TEST(Dfsph, SameResultForOneAndTwoThreads) {
  const std::uint64_t a = dam_break_hash(1);
  const std::uint64_t b = dam_break_hash(2);
  const std::uint64_t c = dam_break_hash(0);
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, c);
}

// The active window (FluidParams::active_margin_m): a box standing in resting water, the
// fluid farther than the margin from it held. The held fluid stays where it is and the
// solved fluid around the box stays at rest at its level: held particles push with their
// hydrostatic pressure (with κ = 0 the solved fluid beside them lost half its pressure
// gradient and sank by millimetres).
constexpr double kWindowD0 = 0.01;
const Vec3 kTankHi(0.3, 0.12, 0.07);

DfsphSolver window_tank(double margin) {
  FluidParams p;
  p.spacing_m = kWindowD0;
  p.active_margin_m = margin;
  DfsphSolver s(p, Vec3::Zero(), Vec3(kTankHi.x(), kTankHi.y(), 0.15));
  s.set_static_boundary(container_walls(p, Vec3::Zero(), Vec3(kTankHi.x(), kTankHi.y(), 0.12)));
  s.set_body(sample_box_surface(Vec3(-0.02, -0.02, -0.04), Vec3(0.02, 0.02, 0.04), kWindowD0, false));
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Vec3(0.15, 0.06, 0.06);  // through the surface at 0.07
  s.set_body_motion(pose, Vec3::Zero(), Vec3::Zero());
  return s;
}

struct WindowRun {
  double near_dz = 0.0;     // mean vertical drift of the fluid within 3 cm of the box
  double held_moved = 0.0;  // largest displacement of a particle never solved
  double max_speed = 0.0;
  std::size_t active = 0;
};

WindowRun run_window(double margin, const std::vector<Vec3>& start) {
  DfsphSolver s = window_tank(margin);
  const Eigen::Isometry3d pose = s.body_pose();
  s.set_fluid(start);
  std::vector<char> solved(start.size(), 0);
  WindowRun r;
  for (int k = 0; k < 200; ++k) {
    s.set_body_motion(pose, Vec3::Zero(), Vec3::Zero());
    s.step(1e-3);
    r.max_speed = std::max(r.max_speed, s.last_stats().max_speed_mps);
    for (std::size_t i = 0; i < start.size(); ++i) solved[i] |= s.active(i) ? 1 : 0;
  }
  r.active = static_cast<std::size_t>(s.last_stats().active);
  double dz = 0.0;
  int near = 0;
  for (std::size_t i = 0; i < start.size(); ++i) {
    if (!solved[i]) r.held_moved = std::max(r.held_moved, (s.position(i) - start[i]).norm());
    if (std::abs(start[i].x() - 0.15) < 0.05 && std::abs(start[i].y() - 0.06) < 0.05) {
      dz += s.position(i).z() - start[i].z();
      ++near;
    }
  }
  r.near_dz = dz / near;
  return r;
}

TEST(Dfsph, ActiveWindowHoldsTheFarFluidAndKeepsTheNearFluidAtItsLevel) {
  std::vector<Vec3> fluid;  // the tank with the box carved out, relaxed with it in place
  for (const Vec3& x : fill_block(Vec3::Zero(), kTankHi, kWindowD0))
    if (std::abs(x.x() - 0.15) > 0.025 || std::abs(x.y() - 0.06) > 0.025) fluid.push_back(x);
  {
    DfsphSolver s = window_tank(0.0);
    s.set_fluid(fluid);
    relax(s, 0.4);
    for (std::size_t i = 0; i < fluid.size(); ++i) fluid[i] = s.position(i);
  }
  const WindowRun whole = run_window(0.0, fluid);
  const WindowRun window = run_window(0.03, fluid);
  EXPECT_EQ(whole.active, fluid.size());
  EXPECT_GT(window.active, 0u);
  EXPECT_LT(window.active, fluid.size() / 2);
  EXPECT_EQ(window.held_moved, 0.0);
  EXPECT_NEAR(window.near_dz, whole.near_dz, 3e-4)
      << "whole tank " << whole.near_dz << " m, window " << window.near_dz << " m";
  EXPECT_LT(window.max_speed, 2.0 * whole.max_speed + 0.01);
}

}  // namespace
}  // namespace tarsus::fluid
