// SPH water timings (docs/fluid.md): control steps of 1 ms with a leg-sized box
// (20 × 20 × 160 mm, foot 30 mm deep) swept at 0.1 m/s through the default tank
// (0.36 × 0.24 m, 70 mm deep, d0 = 5 mm). Reports the time per control step, the implied
// time for one 3000-step stride, particle count, mean sub-step and the stage split.
#include <benchmark/benchmark.h>

#include "tarsus/env/fluid/fluid_environment.hpp"
#include "tarsus/env/probes.hpp"

namespace {

void BM_FluidStride(benchmark::State& state) {
  using namespace tarsus;
  fluid::TankSpec tank;
  tank.size_y_m = static_cast<double>(state.range(0)) * 1e-3;
  fluid::FluidEnvironment env(fluid::fluid_preset("water"), tank);
  env.set_body(probes::make_box_mesh(Vec3(0.01, 0.01, 0.08)));
  BodyState s;
  s.pose.translation() = Vec3(-0.08, 0.0, 0.08 - 0.03);
  s.linear_velocity_mps = Vec3(0.1, 0.0, 0.0);
  Wrench w;
  const int steps = 100;
  for (auto _ : state) {
    env.reset();
    BodyState b = s;
    for (int i = 0; i < steps; ++i) {
      env.step(b, 1e-3, w);
      b.pose.translation() += 1e-3 * b.linear_velocity_mps;
    }
    benchmark::DoNotOptimize(w);
  }
  const auto& t = env.solver().stage_times();
  const double per_step = t.total() / steps;
  state.counters["particles"] = static_cast<double>(env.solver().fluid_count());
  state.counters["s_per_control_step"] = per_step;
  state.counters["stride_3000_s"] = 3000.0 * per_step;
  state.counters["mean_dt_ms"] = 1e3 * env.stats().mean_dt_s();
  state.counters["density_it"] =
      static_cast<double>(env.stats().density_iterations) / env.stats().sub_steps;
  state.counters["divergence_it"] =
      static_cast<double>(env.stats().divergence_iterations) / env.stats().sub_steps;
  state.counters["share_neighbours"] = t.neighbours_s / t.total();
  state.counters["share_density"] = t.density_s / t.total();
  state.counters["share_divergence"] = t.divergence_s / t.total();
  state.counters["share_forces"] = t.forces_s / t.total();
  state.counters["share_pressure"] = t.pressure_s / t.total();
}
// Tank width across the stride (mm): 240 (DESIGN §3) and 160 (narrow, see docs/fluid.md).
BENCHMARK(BM_FluidStride)->Arg(240)->Arg(160)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
