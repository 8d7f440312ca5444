// Soil Contact Model: one 3000-step stride (1 ms steps) of leg-sized boxes through dry sand
// on a 2.5 mm grid, along a stride-like path (DESIGN §3: coxa yaw ±30°, foot dips 30 mm
// mid-stride and rises 25 mm above the surface at the ends). Peer (REFERENCES.md): Chrono
// SCM 1.4 s for the 20×20×160 mm box, 3.3 s for 60×60×160 mm, one core.
// Run with --benchmark_repetitions=5 for medians; BM_SoilStageTimes prints where time goes.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>

#include "tarsus/core/units.hpp"
#include "tarsus/env/probes.hpp"
#include "tarsus/env/soil/scm_terrain.hpp"

namespace {

using tarsus::Vec3;

// Box with every face split into n×n quads (n = 1: 12 triangles), like a dense leg mesh.
tarsus::TriangleMesh subdivided_box(const Vec3& h, int n) {
  tarsus::TriangleMesh m;
  auto face = [&](const Vec3& o, const Vec3& u, const Vec3& v) {
    const int base = static_cast<int>(m.vertices.size());
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) m.vertices.push_back(o + u * (double(i) / n) + v * (double(j) / n));
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int a = base + j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
        m.triangles.push_back({a, b, d});
        m.triangles.push_back({a, d, c});
      }
  };
  const double x = h.x(), y = h.y(), z = h.z();
  face({-x, -y, -z}, {0, 2 * y, 0}, {2 * x, 0, 0});  // z− (u × v = −z)
  face({-x, -y, z}, {2 * x, 0, 0}, {0, 2 * y, 0});   // z+
  face({-x, -y, -z}, {2 * x, 0, 0}, {0, 0, 2 * z});  // y−
  face({-x, y, -z}, {0, 0, 2 * z}, {2 * x, 0, 0});   // y+
  face({-x, -y, -z}, {0, 0, 2 * z}, {0, 2 * y, 0});  // x−
  face({x, -y, -z}, {0, 2 * y, 0}, {0, 0, 2 * z});   // x+
  return m;
}

// Pose and velocity of the box (long axis vertical) at step k of 3000.
tarsus::BodyState stride_state(int k, double half_height) {
  const double T = 3.0, t = k * 1e-3, s = t / T, pi = tarsus::units::kPi;
  const double r = 0.17;                                // coxa axis to foot, m
  const double yaw = tarsus::units::deg_to_rad(30.0) * std::cos(pi * s);
  const double dyaw = -tarsus::units::deg_to_rad(30.0) * std::sin(pi * s) * pi / T;
  const double tip = -0.03 + 0.055 * (1.0 - std::sin(pi * s));
  const double dtip = -0.055 * std::cos(pi * s) * pi / T;
  tarsus::BodyState st;
  st.pose = Eigen::Isometry3d(Eigen::AngleAxisd(yaw, Vec3::UnitZ()));
  const Vec3 c(r * std::sin(yaw), -r * std::cos(yaw) + r, tip + half_height);
  st.pose.translation() = c;
  st.linear_velocity_mps = Vec3(r * std::cos(yaw) * dyaw, r * std::sin(yaw) * dyaw, dtip);
  st.angular_velocity_radps = Vec3(0, 0, dyaw);
  return st;
}

void run_stride(benchmark::State& state, const Vec3& half, int subdiv) {
  tarsus::soil::ScmTerrain terrain(tarsus::soil::soil_preset("dry-sand"));
  terrain.set_body(subdivided_box(half, subdiv));
  double fz = 0.0;
  for (auto _ : state) {
    terrain.reset();
    tarsus::Wrench w;
    for (int k = 0; k < 3000; ++k) {
      terrain.step(stride_state(k, half.z()), 1e-3, w);
      fz += w.force_n.z();
    }
  }
  benchmark::DoNotOptimize(fz);
  state.counters["triangles"] = 12.0 * subdiv * subdiv;
}

void BM_SoilStride_Box20(benchmark::State& s) { run_stride(s, {0.01, 0.01, 0.08}, 1); }
void BM_SoilStride_Box60(benchmark::State& s) { run_stride(s, {0.03, 0.03, 0.08}, 1); }
// ~2 400 triangles: a decimated leg mesh is of this order.
void BM_SoilStride_Box20Dense(benchmark::State& s) { run_stride(s, {0.01, 0.01, 0.08}, 14); }

BENCHMARK(BM_SoilStride_Box20)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SoilStride_Box60)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SoilStride_Box20Dense)->Unit(benchmark::kMillisecond);

// One profiled stride of the dense box; stage shares as counters.
void BM_SoilStageTimes(benchmark::State& state) {
  tarsus::soil::ScmTerrain terrain(tarsus::soil::soil_preset("dry-sand"));
  terrain.set_body(subdivided_box({0.01, 0.01, 0.08}, 14));
  terrain.set_profiling(true);
  for (auto _ : state) {
    terrain.reset();
    tarsus::Wrench w;
    for (int k = 0; k < 3000; ++k) terrain.step(stride_state(k, 0.08), 1e-3, w);
  }
  const auto& t = terrain.stage_times();
  const double total = t.transform_s + t.rasterize_s + t.classify_s + t.patches_s + t.forces_s +
                       t.lateral_s;
  state.counters["transform%"] = 100 * t.transform_s / total;
  state.counters["rasterize%"] = 100 * t.rasterize_s / total;
  state.counters["classify%"] = 100 * t.classify_s / total;
  state.counters["patches%"] = 100 * t.patches_s / total;
  state.counters["forces%"] = 100 * t.forces_s / total;
  state.counters["lateral%"] = 100 * t.lateral_s / total;
}
BENCHMARK(BM_SoilStageTimes)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
