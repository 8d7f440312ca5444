// FEA screen per leg, one core: random genomes (seeds 1..), voxelised, kept when they have
// 400–2500 voxels and reach the bottom layer; bottom-face load (0, 100, 20) N (the
// per-environment loads are a TODO of the env models, docs/fea.md). One benchmark per solver
// method; one iteration screens every leg of the set (Time/legs = time per leg,
// items_per_second = legs per second of CPU time).
//   bench_fea --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <vector>

#include "tarsus/core/rng.hpp"
#include "tarsus/fea/screen.hpp"
#include "tarsus/genome/genome.hpp"
#include "tarsus/shape/voxelize.hpp"

namespace {

using namespace tarsus;

const std::vector<VoxelGrid>& legs() {
  static const std::vector<VoxelGrid> out = [] {
    std::vector<VoxelGrid> v;
    for (std::uint64_t seed = 1; v.size() < 12 && seed < 500; ++seed) {
      Rng rng(seed);
      const VoxelizeResult r = voxelize(random_genome(rng));
      const int n = r.grid.count();
      if (r.top_connected_to_bottom && n >= 400 && n <= 2500) v.push_back(r.grid);
    }
    return v;
  }();
  return out;
}

void BM_FeaPerLeg(benchmark::State& state) {
  const auto method = static_cast<fea::SolverMethod>(state.range(0));
  fea::LoadCase lc;
  lc.bottom_force_n = Vec3(0.0, 100.0, 20.0);
  fea::ScreenOptions opt;
  opt.solver.method = method;
  const auto& set = legs();
  long voxels = 0, iterations = 0;
  for (auto _ : state) {
    for (const VoxelGrid& g : set) {
      const fea::ScreenResult r = fea::screen_leg(g, fea::pla(), lc, opt);
      benchmark::DoNotOptimize(r.max_displacement_m);
      voxels += r.elements;
      iterations += r.solver_iterations;
    }
  }
  const double legs_done = static_cast<double>(state.iterations()) * static_cast<double>(set.size());
  state.SetItemsProcessed(static_cast<std::int64_t>(legs_done));
  state.counters["legs"] = static_cast<double>(set.size());
  state.counters["mean_voxels"] = static_cast<double>(voxels) / legs_done;
  state.counters["mean_cg_iterations"] = static_cast<double>(iterations) / legs_done;
  state.SetLabel(fea::to_string(method));
}

BENCHMARK(BM_FeaPerLeg)
    ->Arg(static_cast<int>(fea::SolverMethod::matrix_free_two_level))
    ->Arg(static_cast<int>(fea::SolverMethod::matrix_free_jacobi))
    ->Arg(static_cast<int>(fea::SolverMethod::assembled_jacobi))
    ->Arg(static_cast<int>(fea::SolverMethod::assembled_ic))
    ->Arg(static_cast<int>(fea::SolverMethod::direct_ldlt))
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.5);

}  // namespace

BENCHMARK_MAIN();
