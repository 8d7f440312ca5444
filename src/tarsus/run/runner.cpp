#include "tarsus/run/runner.hpp"

#include <chrono>
#include <cstdio>

#include "tarsus/evo/ga.hpp"
#include "tarsus/genome/genome_json.hpp"
#include "tarsus/run/leg_export.hpp"

namespace tarsus::run {

namespace {

using Clock = std::chrono::steady_clock;

// Each evaluation is stored as it finishes (the store's pending table) and the ones a killed
// run had finished for this generation are taken back, so a kill loses no evaluation.
void evaluate_batch(std::vector<evo::Individual>& batch, const RunSpec& spec, BatchEvaluator& ev,
                    EvalCache& cache, ExperimentStore& store, int generation, GenerationReport& rep,
                    std::vector<bool>& from_cache) {
  std::vector<const Genome*> genomes;
  std::vector<EvalContext> ctx;
  for (const auto& ind : batch) {
    genomes.push_back(&ind.genome);
    ctx.push_back({spec.seed, spec.key.repeat, ind.generation, ind.index});
  }
  EvalCache resumed;
  for (auto& [genome_json, record] : store.load_pending(spec.key, generation))
    resumed.insert(genome_json, record);
  const EvaluatedFn keep = [&](const std::string& key, const EvaluationRecord& r) {
    store.write_pending(spec.key, generation, key, r);
  };
  CachedBatchResult r = evaluate_cached(ev, cache, genomes, ctx, keep, &resumed);
  for (std::size_t i = 0; i < batch.size(); ++i) batch[i].record = std::move(r.records[i]);
  from_cache = std::move(r.from_cache);
  rep.evaluations = r.evaluated;
  rep.resumed_evaluations = r.resumed;
  rep.cache_hits = r.cache_hits;
}

std::string four(int g) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%04d", g);
  return buf;
}

void write_best_leg(const RunSpec& spec, const std::vector<evo::Individual>& pop, int generation) {
  if (spec.legs_dir.empty() || pop.empty() || !evo::is_valid(pop.front().record)) return;
  LegFiles files;
  files.format = spec.legs_format;
  write_leg(spec.legs_dir / (spec.legs_prefix + "gen_" + four(generation) + "_best"), pop.front().genome, files);
}

}  // namespace

RunResult run_evolution(const RunSpec& spec, ExperimentStore& store, BatchEvaluator& evaluator,
                        const ProgressFn& progress) {
  const evo::GaConfig& ga = spec.ga;
  RunResult result;
  store.begin_run(spec.key, spec.seed, ga.generations);
  EvalCache cache;
  std::vector<evo::Individual> pop;
  int start = 0;
  if (const auto last = store.last_generation(spec.key)) {
    for (const StoredIndividual& s : store.load_individuals(spec.key))
      if (!s.from_cache) cache.insert(s.genome_json, s.individual.record);
    pop = store.load_population(spec.key, *last);
    start = *last + 1;
    result.resumed = true;
  } else {
    const auto t0 = Clock::now();
    GenerationReport rep;
    std::vector<evo::Individual> initial = evo::initial_population(ga, spec.seed);
    std::vector<bool> from_cache;
    evaluate_batch(initial, spec, evaluator, cache, store, 0, rep, from_cache);
    pop = evo::select_survivors(initial, {}, ga.population);
    rep.stats = evo::compute_stats(pop, 0);
    rep.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
    store.write_generation(spec.key, 0, initial, from_cache, pop, rep.stats, rep.wall_s);
    write_best_leg(spec, pop, 0);
    if (progress) progress(rep, ga.generations);
    start = 1;
  }
  result.first_generation_run = start;
  for (int g = start; g <= ga.generations; ++g) {
    if (spec.stop_after_generation && g > *spec.stop_after_generation) break;
    const auto t0 = Clock::now();
    GenerationReport rep;
    std::vector<evo::Individual> kids = evo::make_children(pop, ga, spec.seed, g);
    std::vector<bool> from_cache;
    evaluate_batch(kids, spec, evaluator, cache, store, g, rep, from_cache);
    pop = evo::select_survivors(pop, kids, ga.population);
    rep.stats = evo::compute_stats(pop, g);
    rep.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
    store.write_generation(spec.key, g, kids, from_cache, pop, rep.stats, rep.wall_s);
    write_best_leg(spec, pop, g);
    if (progress) progress(rep, ga.generations);
  }
  const bool complete = !spec.stop_after_generation || *spec.stop_after_generation >= ga.generations;
  if (complete) {
    store.finish_run(spec.key);
    if (!spec.legs_dir.empty()) {
      LegFiles files;
      files.format = spec.legs_format;
      for (std::size_t k = 0; k < pop.size(); ++k) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "final_rank_%02zu", k);
        write_leg(spec.legs_dir / (spec.legs_prefix + buf), pop[k].genome, files);
      }
    }
  }
  result.generations = store.load_stats(spec.key);
  if (!pop.empty()) result.best = pop.front();
  return result;
}

}  // namespace tarsus::run
