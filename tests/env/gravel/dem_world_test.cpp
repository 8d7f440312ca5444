// Physics of the DEM core: Hertz force vs analytic, restitution, energy, determinism.
#include "tarsus/env/gravel/dem_world.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "tarsus/core/rng.hpp"
#include "tarsus/shape/mesh.hpp"

namespace tarsus::gravel {
namespace {

DemMaterial test_material(double e = 0.3) {
  DemMaterial m;
  m.restitution = e;
  return m;
}

TEST(HertzMindlin, ElasticForceMatchesHertz) {
  const ContactLaw c = make_contact_law(5e7, 0.3, 0.3, 0.6, 0.0);
  const double reff = 0.002, delta = 1e-5;
  const double n[3] = {0, 0, 1}, vr[3] = {0, 0, 0};
  float xi[3] = {0, 0, 0};
  double f[3];
  const double fn = hertz_mindlin_force(c, reff, 1e-3, delta, n, vr, xi, 1e-5, f);
  const double e_star = 5e7 / (2.0 * (1.0 - 0.09));
  const double expect = 4.0 / 3.0 * e_star * std::sqrt(reff) * std::pow(delta, 1.5);
  EXPECT_NEAR(fn, expect, 1e-12 * expect);
  EXPECT_NEAR(f[2], expect, 1e-12 * expect);
}

TEST(HertzMindlin, TangentialForceCappedByCoulomb) {
  const ContactLaw c = make_contact_law(5e7, 0.3, 0.3, 0.5, 0.0);
  const double n[3] = {0, 0, 1}, vr[3] = {1.0, 0, 0};
  float xi[3] = {0, 0, 0};
  double f[3];
  double fn = 0;
  for (int k = 0; k < 200; ++k) fn = hertz_mindlin_force(c, 0.002, 1e-3, 1e-5, n, vr, xi, 1e-4, f);
  EXPECT_NEAR(std::hypot(f[0], f[1]), 0.5 * fn, 1e-9);
  EXPECT_LT(f[0], 0.0);  // opposes the sliding
}

TEST(DemWorld, RestingSphereOverlapMatchesHertz) {
  DemMaterial m = test_material();
  DemBox box{-0.05, 0.05, -0.05, 0.05, 0.0, 0.1};
  DemWorld w(m, box, DemSettings{});
  const double r = 0.004;
  w.add_particle(Vec3(0, 0, r), r);
  const double dt = w.default_time_step_s();
  for (int k = 0; k < int(0.3 / dt); ++k) w.step(dt);
  const double mg = w.mass(0) * 9.81;
  const double delta = std::pow(mg / (4.0 / 3.0 * w.wall_law().e_star_pa * std::sqrt(r)), 2.0 / 3.0);
  EXPECT_NEAR(r - w.position(0).z(), delta, 0.005 * delta);
}

// The pair kernel: a grain resting on a fixed grain of the same
// size sits at the Hertz overlap of R* = r/2 under its weight.
TEST(DemWorld, GrainOnAGrainOverlapMatchesHertz) {
  DemMaterial m = test_material();
  DemWorld w(m, DemBox{-0.05, 0.05, -0.05, 0.05, 0.0, 0.1}, DemSettings{});
  const double r = 0.004;
  w.add_fixed_particle(Vec3(0, 0, 0.03), r);
  w.add_particle(Vec3(0, 0, 0.03 + 2.0 * r), r);
  const double dt = w.default_time_step_s();
  for (int k = 0; k < int(0.3 / dt); ++k) w.step(dt);
  const double mg = w.mass(1) * 9.81;
  const double delta =
      std::pow(mg / (4.0 / 3.0 * w.pair_law().e_star_pa * std::sqrt(0.5 * r)), 2.0 / 3.0);
  EXPECT_NEAR(2.0 * r - (w.position(1).z() - w.position(0).z()), delta, 0.005 * delta);
  EXPECT_NEAR(w.position(1).x(), 0.0, 1e-12);
}

// Sphere thrown at the floor without gravity: rebound speed / impact speed = e.
// dt_scale multiplies the default step.
double floor_restitution(double e, double v_in, double dt_scale) {
  DemSettings s;
  s.gravity_mps2 = Vec3::Zero();
  DemWorld w(test_material(e), DemBox{-0.05, 0.05, -0.05, 0.05, 0.0, 0.1}, s);
  const double r = 0.004;
  w.add_particle(Vec3(0, 0, r + 1e-4), r, Vec3(0, 0, -v_in));
  const double dt = dt_scale * w.default_time_step_s();
  for (int k = 0; k < 20000 && (w.velocity(0).z() < 0 || w.position(0).z() < r); ++k) w.step(dt);
  return w.velocity(0).z() / v_in;
}

TEST(DemWorld, FloorReboundGivesRestitution) {
  for (double e : {0.3, 0.6}) {
    for (double v : {0.1, 1.0}) {
      // Within 3 % at half the default step, 7 % at the default step (t_c/24; the error
      // is first order in dt: contact entry and exit inside a step).
      EXPECT_NEAR(floor_restitution(e, v, 0.5), e, 0.03 * e) << "e " << e << " v " << v;
      EXPECT_NEAR(floor_restitution(e, v, 1.0), e, 0.07 * e) << "e " << e << " v " << v;
    }
  }
  // Insensitive to the step: half the step gives the same rebound within 2 %.
  EXPECT_NEAR(floor_restitution(0.3, 0.5, 0.5), floor_restitution(0.3, 0.5, 1.0), 0.02 * 0.3);
}

TEST(DemWorld, HeadOnPairGivesRestitution) {
  DemSettings s;
  s.gravity_mps2 = Vec3::Zero();
  DemWorld w(test_material(0.3), DemBox{-0.05, 0.05, -0.05, 0.05, 0.0, 0.1}, s);
  const double r = 0.004;
  w.add_particle(Vec3(-r - 1e-4, 0, 0.05), r, Vec3(0.25, 0, 0));
  w.add_particle(Vec3(r + 1e-4, 0, 0.05), r, Vec3(-0.25, 0, 0));
  const double dt = 0.5 * w.default_time_step_s();
  for (int k = 0; k < 4000; ++k) w.step(dt);
  const double v_rel = w.velocity(1).x() - w.velocity(0).x();
  EXPECT_NEAR(v_rel / 0.5, 0.3, 0.03 * 0.3);
  EXPECT_NEAR(w.velocity(0).x() + w.velocity(1).x(), 0.0, 1e-12);  // momentum
}

// A small heap of random spheres falling into the box.
DemWorld make_heap(int n, double e, double mu, std::uint64_t seed, bool sleep = false,
                   bool threaded = false) {
  DemMaterial m = test_material(e);
  m.friction = mu;
  m.wall_friction = mu;
  m.rolling_friction = 0.1;
  DemSettings s;
  s.sleep = sleep;
  if (threaded) s.parallel_min_items = 0;  // exercise the threaded paths on a small heap
  DemWorld w(m, DemBox{-0.03, 0.03, -0.03, 0.03, 0.0, 0.2}, s);
  Rng rng(seed);
  const double d = 0.0095;
  int placed = 0;
  for (int k = 0; placed < n; ++k) {
    const int a = k % 6, b = (k / 6) % 6, c = k / 36;
    const Vec3 p(-0.025 + a * d + rng.uniform(-5e-4, 5e-4), -0.025 + b * d + rng.uniform(-5e-4, 5e-4),
                 0.005 + c * d);
    w.add_particle(p, 0.004 * (1.0 + rng.uniform(-0.05, 0.05)));
    ++placed;
  }
  return w;
}

TEST(DemWorld, EnergyNeverGrows) {
  DemWorld w = make_heap(150, 0.3, 0.5, 7);
  const double dt = w.default_time_step_s();
  double e_prev = w.kinetic_energy_j() + w.potential_energy_j() + w.elastic_energy_j();
  for (int block = 0; block < 30; ++block) {
    for (int k = 0; k < 200; ++k) w.step(dt);
    const double e = w.kinetic_energy_j() + w.potential_energy_j() + w.elastic_energy_j();
    // Tangential spring energy is left out; allow a tiny numerical slack.
    EXPECT_LE(e, e_prev + 1e-6 * std::abs(e_prev) + 1e-7) << "block " << block;
    e_prev = e;
  }
  EXPECT_TRUE(w.finite());
}

TEST(DemWorld, ElasticFrictionlessConservesEnergy) {
  DemWorld w = make_heap(60, 1.0, 0.0, 3);
  const double dt = 0.5 * w.default_time_step_s();
  const double e0 = w.kinetic_energy_j() + w.potential_energy_j() + w.elastic_energy_j();
  for (int k = 0; k < 12000; ++k) w.step(dt);
  const double e1 = w.kinetic_energy_j() + w.potential_energy_j() + w.elastic_energy_j();
  // No damping, no friction: conserved (rolling springs may hold a little energy).
  EXPECT_LE(e1, e0 + 1e-4 * std::abs(e0));
  EXPECT_GE(e1, e0 - 0.02 * std::abs(e0));
}

TEST(DemWorld, SameResultForOneAndTwoThreads) {
  std::uint64_t h[2];
  for (int t = 1; t <= 2; ++t) {
    omp_set_num_threads(t);
    DemWorld w = make_heap(200, 0.3, 0.6, 11, true, true);
    const double dt = w.default_time_step_s();
    for (int k = 0; k < 3000; ++k) w.step(dt);
    h[t - 1] = w.state_hash();
  }
  omp_set_num_threads(2);
  EXPECT_EQ(h[0], h[1]);
}

// An evaluation's team can change from one loop to the next (core/core_share.hpp: the
// cores freed when the evaluation beside it finishes): the same state as on one thread.
TEST(DemWorld, SameResultWhenTheTeamChangesBetweenSteps) {
  omp_set_num_threads(1);
  DemWorld one = make_heap(200, 0.3, 0.6, 11, true, true);
  DemWorld mixed = make_heap(200, 0.3, 0.6, 11, true, true);
  const double dt = one.default_time_step_s();
  for (int k = 0; k < 3000; ++k) one.step(dt);
  for (int k = 0; k < 3000; ++k) {
    omp_set_num_threads(1 + (k / 7) % 2);
    mixed.step(dt);
  }
  omp_set_num_threads(2);
  EXPECT_EQ(one.state_hash(), mixed.state_hash());
}

TEST(DemWorld, SettledHeapFallsAsleepAndStateRoundTrips) {
  DemWorld w = make_heap(120, 0.3, 0.6, 5, true);
  const double dt = w.default_time_step_s();
  for (int k = 0; k < int(1.0 / dt) && w.awake_count() > 0; ++k) w.step(dt);
  // All but a few sleep within 1 s; those few rock in their pockets without slipping at
  // |ω|·r near the 4 mm/s threshold (the EPSD2 spring has no damper, docs/gravel.md Open;
  // the unstable velocity extrapolation used before damped them numerically).
  EXPECT_LE(w.awake_count(), 5u);
  std::stringstream ss;
  w.write_state(ss);
  DemWorld v(w.material(), w.box(), w.settings());
  v.read_state(ss);
  EXPECT_EQ(v.size(), w.size());
  EXPECT_EQ(v.state_hash(), w.state_hash());
}

// A grain added mid-run (a pour) must not wipe the contact history of the others: a heap
// that gets a far-away grain evolves bit-identically to one that does not.
TEST(DemWorld, AddingAGrainKeepsContactHistory) {
  std::vector<Vec3> pos[2];
  for (int run = 0; run < 2; ++run) {
    DemWorld w = make_heap(100, 0.3, 0.6, 13);
    const double dt = w.default_time_step_s();
    for (int k = 0; k < 4000; ++k) {
      if (run == 1 && k == 2000) w.add_particle(Vec3(0.025, 0.025, 0.19), 0.004);
      w.step(dt);
    }
    for (std::size_t i = 0; i < 100; ++i) pos[run].push_back(w.position(i));
  }
  for (std::size_t i = 0; i < 100; ++i) EXPECT_EQ(pos[0][i], pos[1][i]) << "grain " << i;
}

// Regression, issue #5 (drag grew without bound as the step shrank): a sphere on the floor
// under a heavy load (gravity ×1000: F_n ≈ 6.9 N, as in the force chains ahead of a dragged
// plate), tilted so that the tangential load is 0.3·F_n < μ·F_n (μ 0.6, μ_r 0.5), must
// stick: its creep is the elastic tangential deflection (~0.19 mm), whatever the step.
// With the contact velocity extrapolated to the end of the step (v + ½dt·a) the damped
// tangential/rotational mode was unstable and the sphere slid 18 mm in 0.1 s at t_c/12.
double loaded_sphere_creep_m(double steps_per_contact_time) {
  DemMaterial m;
  m.friction = m.wall_friction = 0.6;
  m.rolling_friction = 0.5;
  DemSettings s;
  const double th = std::atan(0.3), g = 9.81e3;
  s.gravity_mps2 = Vec3(g * std::sin(th), 0.0, -g * std::cos(th));
  DemWorld w(m, DemBox{-1.0, 1.0, -0.05, 0.05, 0.0, 0.1}, s);
  const double r = 0.004;
  w.add_particle(Vec3(0, 0, r), r);
  const double dt = w.contact_time_s() / steps_per_contact_time;
  for (long k = 0, n = std::lround(0.1 / dt); k < n; ++k) w.step(dt);
  return w.position(0).x();
}

TEST(DemWorld, FrictionHoldsALoadedSphereAtAnyStep) {
  const double x12 = loaded_sphere_creep_m(12), x24 = loaded_sphere_creep_m(24),
               x48 = loaded_sphere_creep_m(48);
  EXPECT_GT(x48, 1e-4);
  EXPECT_LT(x48, 3e-4);
  EXPECT_NEAR(x12, x48, 0.05 * x48);
  EXPECT_NEAR(x24, x48, 0.05 * x48);
}

// The Verlet skin only decides which non-touching pairs are listed; with the contact
// history carried over correctly when the list is rebuilt, runs with 9 or 200 rebuilds
// agree bit for bit (checked while looking for the issue #5 defect).
TEST(DemWorld, ContactHistorySurvivesListRebuilds) {
  std::uint64_t h[3];
  long builds[3];
  const double skins[3] = {0.0002, 0.0016, 0.004};
  for (int k = 0; k < 3; ++k) {
    DemWorld w = make_heap(120, 0.3, 0.6, 5, true);
    w.settings().skin_m = skins[k];
    const double dt = w.default_time_step_s();
    for (int s = 0; s < int(0.3 / dt); ++s) w.step(dt);
    h[k] = w.state_hash();
    builds[k] = w.timers().list_builds;
  }
  EXPECT_GT(builds[0], 5 * builds[2]);
  EXPECT_EQ(h[0], h[1]);
  EXPECT_EQ(h[0], h[2]);
}

// A closed box mesh centred on the origin (outward normals).
TriangleMesh box_mesh(double hx, double hy, double hz) {
  TriangleMesh m;
  for (int c = 0; c < 8; ++c)
    m.vertices.push_back(Vec3((c & 1) ? hx : -hx, (c & 2) ? hy : -hy, (c & 4) ? hz : -hz));
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

// Incremental list builds (only the grains that moved since the last build search the
// grid; the sleepers keep their pairs) give the same list, order and history as full
// builds: a heap put to sleep, then a small box pushed into one corner of it (waking
// grains as it goes), ends bit-identical either way, and with 2 threads.
// The heap put to sleep, then the box pushed into one corner of it; `configure` sets the
// settings under test first. Returns the state hash and the run's timers.
template <typename Configure>
std::uint64_t heap_poked_by_box(bool threaded, Configure configure, DemTimers* timers) {
  DemWorld w = make_heap(150, 0.3, 0.6, 9, true, threaded);
  configure(w.settings());
  const double dt = w.default_time_step_s();
  for (int k = 0; k < int(0.2 / dt); ++k) w.step(dt);
  w.sleep_all();  // all asleep: what the box wakes is what the incremental builds handle
  w.set_body(box_mesh(0.003, 0.003, 0.01));
  BodyState b;
  b.pose.translation() = Vec3(-0.022, -0.022, 0.05);
  b.linear_velocity_mps = Vec3(0.0, 0.0, -0.05);
  w.set_body_state(b);
  for (int k = 0; k < int(0.12 / dt); ++k) w.step(dt);
  *timers = w.timers();
  return w.state_hash();
}

std::uint64_t heap_poked_by_box(bool incremental, bool threaded, long* incremental_builds) {
  DemTimers t;
  const std::uint64_t h = heap_poked_by_box(
      threaded,
      [&](DemSettings& s) {
        s.incremental_lists = incremental;
        s.skin_m = 4e-4;  // a thin skin: many builds while the box goes in
      },
      &t);
  *incremental_builds = t.incremental_builds;
  return h;
}

TEST(DemWorld, IncrementalListBuildsMatchFullBuilds) {
  long inc_full = 0, inc_on = 0, inc_threaded = 0;
  omp_set_num_threads(1);
  const std::uint64_t full = heap_poked_by_box(false, false, &inc_full);
  const std::uint64_t on = heap_poked_by_box(true, false, &inc_on);
  omp_set_num_threads(2);
  const std::uint64_t threaded = heap_poked_by_box(true, true, &inc_threaded);
  EXPECT_EQ(inc_full, 0);
  EXPECT_GT(inc_on, 10);
  EXPECT_EQ(full, on);
  EXPECT_EQ(full, threaded);
}

// The near list (pairs within the contact skin, swept every step) only decides which
// pairs are tested for contact: the same heap poked by the box ends bit-identical with it
// off, at its default, with a thin skin that re-filters often and a wide one, and with 2
// threads; the default sweeps fewer pairs than the whole active list.
std::uint64_t heap_poked_with_contact_skin(double contact_skin_m, bool threaded, DemTimers* t) {
  return heap_poked_by_box(threaded, [&](DemSettings& s) { s.contact_skin_m = contact_skin_m; }, t);
}

TEST(DemWorld, NearListGivesTheSameContactsAsTheActivePairs) {
  DemTimers off, def, thin, wide, thr;
  omp_set_num_threads(1);
  const std::uint64_t h_off = heap_poked_with_contact_skin(-1.0, false, &off);
  const std::uint64_t h_def = heap_poked_with_contact_skin(0.0, false, &def);
  const std::uint64_t h_thin = heap_poked_with_contact_skin(2e-5, false, &thin);
  const std::uint64_t h_wide = heap_poked_with_contact_skin(1.5e-3, false, &wide);
  omp_set_num_threads(2);
  const std::uint64_t h_thr = heap_poked_with_contact_skin(0.0, true, &thr);
  EXPECT_EQ(off.near_builds, 0);
  EXPECT_GT(thin.near_builds, def.near_builds);
  EXPECT_LT(def.pair_visits, off.pair_visits);
  EXPECT_EQ(def.contact_visits, off.contact_visits);
  EXPECT_EQ(h_off, h_def);
  EXPECT_EQ(h_off, h_thin);
  EXPECT_EQ(h_off, h_wide);
  EXPECT_EQ(h_off, h_thr);
}

// Sleeping, force test: a grain asleep on the floor, then an awake grain placed on it with
// an overlap whose elastic force is 40 times its own weight (a leg's stress arriving
// through the packing) wakes it when wake_force_factor is on, and only then; a light
// press (1.5× the at-rest load m·g·(1 + h/d)) does not. The speed test is switched off
// (wake_speed huge) so that only the force can wake it.
bool pressed_sleeper_wakes(double wake_force_factor, double press_over_weight) {
  DemSettings s;
  s.sleep = true;
  s.wake_speed_mps = 1e3;
  s.wake_force_factor = wake_force_factor;
  s.bookkeeping_interval_s = 0.0;  // every step: the test reads the press before it relaxes
  DemWorld w(DemMaterial{}, DemBox{-0.05, 0.05, -0.05, 0.05, 0.0, 0.1}, s);
  const double r = 0.004;
  w.add_particle(Vec3(0, 0, r - 2.08e-6), r);  // at its resting overlap
  const double dt = w.default_time_step_s();
  for (int k = 0; k < int(0.1 / dt) && w.awake(0); ++k) w.step(dt);
  if (w.awake(0)) return true;  // never slept: the test would mean nothing
  const double f = press_over_weight * w.mass(0) * 9.81;
  const double rstar = 0.5 * r;
  const double delta = std::pow(f / (4.0 / 3.0 * w.pair_law().e_star_pa * std::sqrt(rstar)), 2.0 / 3.0);
  w.add_particle(w.position(0) + Vec3(0, 0, 2 * r - delta), r);
  w.step(dt);
  return w.awake(0);
}

TEST(DemWorld, PressedSleeperWakesOnlyUnderTheForceTest) {
  EXPECT_TRUE(pressed_sleeper_wakes(5.0, 40.0));
  EXPECT_FALSE(pressed_sleeper_wakes(0.0, 40.0));
  // The at-rest load 1.5 diameters down is m·g·2.5; 1.5× that stays below the factor 5.
  EXPECT_FALSE(pressed_sleeper_wakes(5.0, 1.5 * 2.5));
}

// The sleep bookkeeping runs on simulated time: a resting grain falls asleep after
// sleep_time_s (within one bookkeeping interval) at the default step and at half of it.
TEST(DemWorld, SleepTimingDoesNotDependOnTheStep) {
  for (double f : {1.0, 0.5}) {
    DemSettings s;
    s.sleep = true;
    DemWorld w(DemMaterial{}, DemBox{-0.05, 0.05, -0.05, 0.05, 0.0, 0.1}, s);
    const double r = 0.004;
    w.add_particle(Vec3(0, 0, r - 2.08e-6), r);
    const double dt = f * w.default_time_step_s();
    double t = 0.0;
    while (w.awake(0) && t < 0.1) { w.step(dt); t += dt; }
    EXPECT_GE(t, s.sleep_time_s) << "step factor " << f;
    EXPECT_LE(t, s.sleep_time_s + 2.0 * s.bookkeeping_interval_s) << "step factor " << f;
  }
}

// A grain pressed onto a flat face made of two triangles, just beside their shared
// diagonal, touches the plane once: the body feels one Hertz contact (δ = 20 µm), not two
// (the second triangle's closest point, on the diagonal 0.07 mm away, is nearly as deep).
// In a concave corner (floor and wall of the body at 90°) both contacts stay.
double body_push_n(const TriangleMesh& mesh, const Vec3& centre) {
  DemSettings s;
  s.gravity_mps2 = Vec3::Zero();
  DemWorld w(DemMaterial{}, DemBox{-0.05, 0.05, -0.05, 0.05, -0.05, 0.05}, s);
  w.add_particle(centre, 0.004);
  w.set_body(mesh);
  w.set_body_state(BodyState{});
  w.step(1e-9);
  return w.body_wrench().force_n.norm();
}

TEST(DemWorld, OneContactPerFlatFaceOfTheBody) {
  const double a = 0.01, r = 0.004, delta = 2e-5;
  TriangleMesh plate;
  plate.vertices = {Vec3(-a, -a, 0), Vec3(a, -a, 0), Vec3(a, a, 0), Vec3(-a, a, 0)};
  plate.triangles = {{0, 1, 2}, {0, 2, 3}};
  DemWorld probe(DemMaterial{}, DemBox{}, DemSettings{});
  const double hertz = 4.0 / 3.0 * probe.wall_law().e_star_pa * std::sqrt(r) * delta * std::sqrt(delta);
  const double beside = body_push_n(plate, Vec3(5e-5, -5e-5, r - delta));
  EXPECT_NEAR(beside, hertz, 0.01 * hertz);
  EXPECT_NEAR(body_push_n(plate, Vec3(0.004, -0.004, r - delta)), hertz, 0.01 * hertz);
  // Concave corner: the floor z = 0 and a wall x = 0 facing +x; the grain touches both.
  TriangleMesh corner = plate;
  corner.vertices.insert(corner.vertices.end(), {Vec3(0, -a, 0), Vec3(0, a, 0), Vec3(0, a, 2 * a), Vec3(0, -a, 2 * a)});
  corner.triangles.push_back({4, 5, 6});
  corner.triangles.push_back({4, 6, 7});
  const double both = body_push_n(corner, Vec3(r - delta, 0.003, r - delta));
  EXPECT_NEAR(both, std::sqrt(2.0) * hertz, 0.02 * hertz);
}

}  // namespace
}  // namespace tarsus::gravel
