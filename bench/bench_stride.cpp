// One 3000-step soil stride per leg on one core (target: median ≤ 1 s), split into the
// robot part (kinematics, servo, joint dynamics) and the environment part (SCM step).
#include <benchmark/benchmark.h>

#include <string>

#include "bench_legs.hpp"
#include "tarsus/core/file_io.hpp"
#include "tarsus/env/registry.hpp"
#include "tarsus/genome/genome_json.hpp"
#include "tarsus/robot/dynamics.hpp"
#include "tarsus/shape/mass_properties.hpp"
#include "tarsus/shape/surface.hpp"
#include "tarsus/shape/voxelize.hpp"
#include "tarsus/sim/stride.hpp"

namespace {

using namespace tarsus;

using bench::Leg;
using bench::leg_from_genome;

void stride(benchmark::State& state, const std::string& genome, const std::string& soil) {
  const Leg leg = leg_from_genome(genome);
  EnvironmentOptions opt;
  opt.material = soil;
  auto env = make_environment("soil", opt);
  const LegModel model = default_leg_model();
  const Gait gait;
  StrideOptions so;
  so.keep_trace = false;
  double env_s = 0.0, robot_s = 0.0, tau = 0.0, env_tau = 0.0;
  for (auto _ : state) {
    const StrideResult r = evaluate_stride(leg.mesh, leg.tibia, model, gait, *env, so);
    benchmark::DoNotOptimize(r.torque_mean_nm);
    env_s += r.time_env_s;
    robot_s += r.time_robot_s;
    tau = r.torque_mean_nm;
    env_tau = r.env_torque_mean_nm;
    if (!r.ok) state.SkipWithError(r.reject_reason.c_str());
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["env_s"] = env_s / n;
  state.counters["robot_s"] = robot_s / n;
  state.counters["faces"] = static_cast<double>(leg.mesh.face_count());
  state.counters["tau_mean_nm"] = tau;
  state.counters["env_tau_mean_nm"] = env_tau;
}

}  // namespace

BENCHMARK_CAPTURE(stride, column_dry_sand, std::string("good_column.json"), std::string("dry-sand"))
    ->Unit(benchmark::kMillisecond)->Iterations(3)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(stride, curvy_dry_sand, std::string("good_curvy.json"), std::string("dry-sand"))
    ->Unit(benchmark::kMillisecond)->Iterations(3)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(stride, seed1_dry_sand, std::string("good_seed1.json"), std::string("dry-sand"))
    ->Unit(benchmark::kMillisecond)->Iterations(3)->Repetitions(3)->ReportAggregatesOnly(true);

BENCHMARK_MAIN();
