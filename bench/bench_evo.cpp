// GA + store overhead per generation (no evaluation cost), and evaluator scaling on a
// fixed-cost evaluation (1 vs 2 threads).
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>

#include "tarsus/evo/ga.hpp"
#include "tarsus/run/evaluator.hpp"
#include "tarsus/run/runner.hpp"

namespace {

using namespace tarsus;

// A zero-cost objective: what is left is GA + cache keys + store.
class FreeObjective : public run::Objective {
 public:
  EvaluationRecord evaluate(const Genome& g, const run::EvalContext&) const override {
    EvaluationRecord r;
    double f = 0;
    for (const auto& s : g.splines)
      for (const auto& p : s.curve.control_points()) f += std::abs(p.x() - 8.0) + std::abs(p.z() - 8.0);
    r.fitness = f;
    return r;
  }
};

// A fixed-cost objective: a fixed amount of arithmetic (about 2 ms on one idle core).
class FixedCostObjective : public run::Objective {
 public:
  EvaluationRecord evaluate(const Genome& g, const run::EvalContext&) const override {
    double acc = 1.0;
    for (int i = 0; i < 2'000'000; ++i) acc = acc * 1.0000001 + 1e-9;
    benchmark::DoNotOptimize(acc);
    EvaluationRecord r;
    r.fitness = static_cast<double>(g.splines.size());
    return r;
  }
};

void BM_GenerationOverhead(benchmark::State& state) {
  const std::string path = (std::filesystem::temp_directory_path() / "tarsus_bench_evo.sqlite").string();
  for (const char* s : {"", "-wal", "-shm"}) std::filesystem::remove(path + s);
  run::ExperimentStore store(path);
  run::Evaluator ev([] { return std::make_unique<FreeObjective>(); }, 1);
  int repeat = 0;
  const int gens = 20;
  for (auto _ : state) {
    run::RunSpec spec;
    spec.key = {"bench", repeat++};
    spec.seed = 1;
    spec.ga.generations = gens;
    run::run_evolution(spec, store, ev);
  }
  state.counters["per_generation_ms"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * (gens + 1) * 1e-3,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_GenerationOverhead)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// GA only (children + survivors), no store.
void BM_MakeChildren(benchmark::State& state) {
  evo::GaConfig c;
  auto pop = evo::initial_population(c, 1);
  for (auto& p : pop) p.record.fitness = static_cast<double>(p.birth);
  int g = 1;
  for (auto _ : state) {
    auto kids = evo::make_children(pop, c, 1, g++);
    for (auto& k : kids) k.record.fitness = static_cast<double>(k.genome.splines.size());
    pop = evo::select_survivors(pop, kids, c.population);
    benchmark::DoNotOptimize(pop);
  }
}
BENCHMARK(BM_MakeChildren)->Unit(benchmark::kMicrosecond);

void BM_EvaluatorScaling(benchmark::State& state) {
  run::Evaluator ev([] { return std::make_unique<FixedCostObjective>(); }, static_cast<int>(state.range(0)));
  evo::GaConfig c;
  c.population = 40;
  const auto pop = evo::initial_population(c, 3);
  std::vector<run::EvalRequest> batch;
  for (const auto& p : pop) batch.push_back({&p.genome, {}});
  for (auto _ : state) benchmark::DoNotOptimize(ev.evaluate(batch));
  state.counters["evals_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 40, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EvaluatorScaling)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
