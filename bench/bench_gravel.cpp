// Gravel DEM timings (docs/gravel.md):
//   BM_GravelBedAnchor   the bed of shared/anchors/liggghts-gravel-bed.in (1 s simulated),
//                        with and without sleeping; compare with bench/liggghts_compare.sh.
//   BM_GravelStride      one stride (3000 × 1 ms) of a leg-sized box through the default
//                        cached bed.
//   BM_GravelStockLeg/K  the figure: one whole evaluation (voxels, FEA screen,
//                        stride of 3000 × 1 ms, lane 0) of stock leg K of baselines/*.stl
//                        (0 cylinder, 1 square rod, 2 paddle, 3 fork) in the default gravel;
//                        target: median over the four legs ≤ 30 s of processor time.
// Run with OMP_NUM_THREADS=1 for the one-core figures. Counters: cpu_s (processor time,
// the one-core cost on a shared machine), per-stage seconds, particles.
#include <benchmark/benchmark.h>

#include <string>

#include "bench_legs.hpp"
#include "tarsus/env/gravel/probes.hpp"
#include "tarsus/shape/mesh_io.hpp"
#include "tarsus/shape/mesh_voxelize.hpp"
#include "tarsus/sim/evaluate.hpp"

namespace {

using namespace tarsus::gravel;

void add_timers(benchmark::State& state, const DemTimers& t) {
  state.counters["neighbours_s"] = t.neighbours_s;
  state.counters["pairs_s"] = t.pairs_s;
  state.counters["walls_body_gather_s"] = t.walls_body_s;
  state.counters["integrate_s"] = t.gather_integrate_s;
  state.counters["sleep_s"] = t.bookkeeping_s;
  state.counters["list_builds"] = double(t.list_builds);
}

void BM_GravelBedAnchor(benchmark::State& state) {
  BedBenchmarkOptions o;
  o.sleep = state.range(0) != 0;
  for (auto _ : state) {
    const BedBenchmarkResult r = bed_benchmark(o);
    state.SetIterationTime(r.wall_s);
    state.counters["particles"] = double(r.particles);
    state.counters["simulated_s"] = r.simulated_s;
    state.counters["cpu_s"] = r.cpu_s;
    state.counters["Mparticle_steps_per_cpu_s"] = double(r.particles) * r.steps / r.cpu_s / 1e6;
    state.counters["awake_at_end"] = double(r.awake_at_end);
    add_timers(state, r.timers);
  }
}
BENCHMARK(BM_GravelBedAnchor)->Arg(1)->Arg(0)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);

void BM_GravelStride(benchmark::State& state) {
  GravelEnvironmentOptions o;  // default bed: cached in the default cache dir
  GravelEnvironment env(o);
  for (auto _ : state) {
    env.reset();
    const StrideResult r = run_stride(env, 3000);
    state.SetIterationTime(r.wall_s);
    state.counters["cpu_s"] = r.cpu_s;
    state.counters["particles"] = double(r.particles);
    state.counters["mean_awake"] = r.mean_awake;
    state.counters["mean_force_n"] = r.mean_abs_force_n;
    add_timers(state, r.timers);
  }
}
BENCHMARK(BM_GravelStride)->Iterations(1)->Repetitions(3)->UseManualTime()->Unit(benchmark::kSecond);

void BM_GravelStockLeg(benchmark::State& state) {
  const char* const leg = tarsus::bench::kStockLegs[state.range(0)];
  const tarsus::TriangleMesh mesh =
      tarsus::read_mesh_file(tarsus::bench::stock_leg_path(leg));
  const tarsus::EvaluationConfig config;
  const tarsus::VoxelGrid grid = tarsus::voxelize_mesh(mesh, config.voxelize);
  GravelEnvironmentOptions o;  // default bed: cached in the default cache dir
  GravelEnvironment env(o);
  for (auto _ : state) {  // the stride resets the environment (fresh world, zero timers)
    const double c0 = tarsus::bench::cpu_seconds();
    const tarsus::GenomeEvaluation ev = tarsus::evaluate_leg_detailed(grid, &mesh, config, env);
    const double cpu = tarsus::bench::cpu_seconds() - c0;
    state.SetIterationTime(cpu);
    state.SetLabel(leg);
    state.counters["cpu_s"] = cpu;
    state.counters["sim_s"] = ev.record.time_sim_s;
    state.counters["fitness"] = ev.record.fitness;
    const DemTimers& t = env.world().timers();
    const double steps = t.steps > 0 ? double(t.steps) : 1.0;
    state.counters["awake"] = double(t.awake_visits) / steps;
    state.counters["contacts"] = double(t.contact_visits) / steps;
    add_timers(state, t);
  }
}
BENCHMARK(BM_GravelStockLeg)->DenseRange(0, 3)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
