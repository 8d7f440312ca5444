// SPH water timings (docs/fluid.md), one thread unless OMP_NUM_THREADS says otherwise.
//   BM_FluidBoxSweep/W   a 20 × 20 × 160 mm box, foot 30 mm deep, swept at 0.1 m/s through
//                        the default tank (0.36 × W mm, 70 mm deep, d0 = 5 mm), 100 steps.
//   BM_FluidLegSegment   the real stride's kinematics (commanded joint angles) of the
//                        good_seed1 leg, control steps [start, start + n), fluid only: the
//                        quick figure for profiling (callgrind) and for comparing changes.
//   BM_FluidLegStride    one full 3000-step stride (evaluate_stride) of the same leg.
//   BM_FluidStockLeg/K   the figure: one whole evaluation (voxels, FEA screen,
//                        stride) of stock leg K of baselines/*.stl (0 cylinder, 1 square
//                        rod, 2 paddle, 3 fork) in the default water; target: median over
//                        the four legs ≤ 60 s of one core.
// Counters: processor time (CLOCK_PROCESS_CPUTIME_ID) per stride / per control step,
// particles, mean fluid step, solver iterations per fluid step and the stage split.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <ctime>
#include <memory>
#include <string>

#include "bench_legs.hpp"
#include "tarsus/core/file_io.hpp"
#include "tarsus/env/fluid/fluid_environment.hpp"
#include "tarsus/env/probes.hpp"
#include "tarsus/env/registry.hpp"
#include "tarsus/genome/genome_json.hpp"
#include "tarsus/robot/dynamics.hpp"
#include "tarsus/robot/gait.hpp"
#include "tarsus/robot/kinematics.hpp"
#include "tarsus/shape/mass_properties.hpp"
#include "tarsus/shape/mesh_io.hpp"
#include "tarsus/shape/mesh_voxelize.hpp"
#include "tarsus/shape/surface.hpp"
#include "tarsus/shape/voxelize.hpp"
#include "tarsus/sim/evaluate.hpp"
#include "tarsus/sim/stride.hpp"

namespace {

using namespace tarsus;

using bench::cpu_seconds;

void fluid_counters(benchmark::State& state, const fluid::FluidEnvironment& env) {
  const auto& t = env.solver().stage_times();
  const auto& s = env.stats();
  const double fs = static_cast<double>(s.sub_steps > 0 ? s.sub_steps : 1);
  state.counters["particles"] = static_cast<double>(env.solver().fluid_count());
  state.counters["body_particles"] = static_cast<double>(env.solver().body_particle_count());
  state.counters["mean_dt_ms"] = 1e3 * s.mean_dt_s();
  state.counters["fluid_steps"] = static_cast<double>(s.sub_steps);
  state.counters["solved_per_step"] = s.mean_solved();  // the active window's fluid
  state.counters["density_it"] = static_cast<double>(s.density_iterations) / fs;
  state.counters["divergence_it"] = static_cast<double>(s.divergence_iterations) / fs;
  const double tot = t.total() > 0 ? t.total() : 1.0;
  state.counters["share_neighbours"] = t.neighbours_s / tot;  // with the density (fused)
  state.counters["share_divergence"] = t.divergence_s / tot;
  state.counters["share_forces"] = t.forces_s / tot;
  state.counters["share_pressure"] = t.pressure_s / tot;
}

void BM_FluidBoxSweep(benchmark::State& state) {
  fluid::TankSpec tank;
  tank.size_y_m = static_cast<double>(state.range(0)) * 1e-3;
  fluid::FluidEnvironment env(fluid::fluid_preset("water"), tank);
  env.set_body(probes::make_box_mesh(Vec3(0.01, 0.01, 0.08)));
  BodyState s;
  s.pose.translation() = Vec3(-0.08, 0.0, 0.08 - 0.03);
  s.linear_velocity_mps = Vec3(0.1, 0.0, 0.0);
  Wrench w;
  const int steps = 100;
  double cpu = 0.0;
  for (auto _ : state) {
    env.reset();
    BodyState b = s;
    const double c0 = cpu_seconds();
    for (int i = 0; i < steps; ++i) {
      env.step(b, 1e-3, w);
      b.pose.translation() += 1e-3 * b.linear_velocity_mps;
    }
    cpu += cpu_seconds() - c0;
    benchmark::DoNotOptimize(w);
  }
  const double per_step = cpu / static_cast<double>(state.iterations()) / steps;
  state.counters["cpu_s_per_control_step"] = per_step;
  state.counters["cpu_stride_3000_s"] = 3000.0 * per_step;
  fluid_counters(state, env);
}
// Tank width across the stride (mm): 240 (DESIGN §3) and 160 (narrow, see docs/fluid.md).
BENCHMARK(BM_FluidBoxSweep)->Arg(240)->Arg(160)->Unit(benchmark::kSecond)->Iterations(1);

using bench::Leg;
using bench::leg_from_genome;

// $TARSUS_BENCH_FLUID: a fluid preset name or TOML file for the leg benchmarks (default
// "water"), e.g. to compare solver settings.
std::unique_ptr<Environment> bench_fluid_env() {
  EnvironmentOptions o;
  if (const char* m = std::getenv("TARSUS_BENCH_FLUID"); m && *m) o.material = m;
  o.material_source = "TARSUS_BENCH_FLUID";
  return make_environment("fluid", o);
}

fluid::FluidEnvironment& as_fluid(Environment& e) {
  return dynamic_cast<fluid::FluidEnvironment&>(e);
}

// Control steps [range(0), range(0) + range(1)) of the stride on the commanded trajectory.
void BM_FluidLegSegment(benchmark::State& state) {
  const Leg leg = leg_from_genome("good_seed1.json");
  auto env = bench_fluid_env();
  const LegModel model = default_leg_model();
  const Gait gait;
  const Vec3 origin = coxa_origin(leg.mesh, model, gait);
  env->set_body(tibia_mesh_in_tibia_frame(leg.mesh, model));
  const int start = static_cast<int>(state.range(0)), n = static_cast<int>(state.range(1));
  const double dt = gait.dt_s();
  Vec3 f_sum = Vec3::Zero();
  double cpu = 0.0;
  for (auto _ : state) {
    env->reset();
    f_sum.setZero();
    const double c0 = cpu_seconds();
    for (int i = start; i < start + n; ++i) {
      const JointCommand c = gait_command(gait, i * dt);
      const LegKinematics k = forward_kinematics(model, origin, c.q_rad);
      BodyState b;
      b.pose = k.tibia_pose;
      tibia_velocity(k, c.qd_radps, b.linear_velocity_mps, b.angular_velocity_radps);
      Wrench w;
      const StepStatus st = env->step(b, dt, w);
      if (!st.ok) state.SkipWithError(st.reason.c_str());
      f_sum += w.force_n;
    }
    cpu += cpu_seconds() - c0;
  }
  const double per_step = cpu / static_cast<double>(state.iterations()) / n;
  state.counters["cpu_s_per_control_step"] = per_step;
  state.counters["cpu_stride_3000_s"] = 3000.0 * per_step;
  state.counters["mean_fz_n"] = f_sum.z() / n;
  state.counters["mean_fx_n"] = f_sum.x() / n;
  fluid_counters(state, as_fluid(*env));
}
// Mid-stride (foot at its deepest, moving fastest), the foot's entry, a short one (callgrind).
BENCHMARK(BM_FluidLegSegment)
    ->Args({1400, 100})
    ->Args({450, 100})
    ->Args({1400, 12})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

void BM_FluidLegStride(benchmark::State& state) {
  const Leg leg = leg_from_genome("good_seed1.json");
  auto env = bench_fluid_env();
  const LegModel model = default_leg_model();
  const Gait gait;
  StrideOptions so;
  so.keep_trace = false;
  double cpu = 0.0, tau = 0.0, env_tau = 0.0;
  for (auto _ : state) {
    const double c0 = cpu_seconds();
    const StrideResult r = evaluate_stride(leg.mesh, leg.tibia, model, gait, *env, so);
    cpu += cpu_seconds() - c0;
    tau = r.torque_mean_nm;
    env_tau = r.env_torque_mean_nm;
    if (!r.ok) state.SkipWithError(r.reject_reason.c_str());
  }
  state.counters["cpu_stride_s"] = cpu / static_cast<double>(state.iterations());
  state.counters["tau_mean_nm"] = tau;
  state.counters["env_tau_mean_nm"] = env_tau;
  fluid_counters(state, as_fluid(*env));
}
BENCHMARK(BM_FluidLegStride)->Unit(benchmark::kSecond)->Iterations(1);

void BM_FluidStockLeg(benchmark::State& state) {
  const char* const leg = bench::kStockLegs[state.range(0)];
  const TriangleMesh mesh = read_mesh_file(bench::stock_leg_path(leg));
  const EvaluationConfig config;
  const VoxelGrid grid = voxelize_mesh(mesh, config.voxelize);
  auto env = bench_fluid_env();
  for (auto _ : state) {  // the stride resets the environment
    const double c0 = cpu_seconds();
    const GenomeEvaluation ev = evaluate_leg_detailed(grid, &mesh, config, *env);
    const double cpu = cpu_seconds() - c0;
    state.SetIterationTime(cpu);
    state.SetLabel(leg);
    state.counters["cpu_s"] = cpu;
    state.counters["fitness"] = ev.record.fitness;
    state.counters["env_tau_mean_nm"] = ev.record.env_torque_mean_nm;
    if (!ev.record.ok()) state.SkipWithError(ev.record.reject_reason.c_str());
  }
  fluid_counters(state, as_fluid(*env));
}
BENCHMARK(BM_FluidStockLeg)->DenseRange(0, 3)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
