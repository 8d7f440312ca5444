#pragma once
// Helpers for the analysis tests: a run directory written with the real store API, holding
// repeats of made-up environments, and real cheap objectives for them.
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "tarsus/core/file_io.hpp"
#include "tarsus/core/rng.hpp"
#include "tarsus/evo/selection.hpp"
#include "tarsus/genome/genome.hpp"
#include "tarsus/run/objective.hpp"
#include "tarsus/run/store.hpp"
#include "tarsus/shape/voxelize.hpp"

namespace tarsus::analysis::toy {

// "a": fitness = voxel count; "b": fitness = 10000 − voxel count (so a's best legs are
// small and b's are big); legs with an odd number of splines are rejected in "b".
inline EvaluationRecord toy_record(const std::string& env, const Genome& g) {
  EvaluationRecord r;
  r.voxel_count = voxelize(g).grid.count();
  r.occupancy_percent = 100.0 * r.voxel_count / 8192.0;
  r.fitness = env == "a" ? r.voxel_count : 10000.0 - r.voxel_count;
  if (env == "b" && g.splines.size() % 2 == 1) {
    r.status = EvalStatus::kRejected;
    r.reject_kind = "toy";
    r.fitness = std::numeric_limits<double>::infinity();
  }
  return r;
}

class ToyObjective : public run::Objective {
 public:
  explicit ToyObjective(std::string env, int* calls) : env_(std::move(env)), calls_(calls) {}
  EvaluationRecord evaluate(const Genome& g, const run::EvalContext&) const override {
    if (calls_) ++*calls_;
    return toy_record(env_, g);
  }

 private:
  std::string env_;
  int* calls_;
};

// A run directory with `repeats` repeats of each environment, `generations` generations
// each, populations of 6 random genomes (ranked by the toy fitness of their environment).
inline void write_toy_run(const std::filesystem::path& dir, const std::vector<std::string>& envs, int repeats,
                          int generations = 3) {
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "legs");
  write_file_atomic(dir / "config.toml", "[run]\nseed = 7\n");
  run::ExperimentStore store((dir / "experiment.sqlite").string());
  std::int64_t birth = 0;
  for (const auto& env : envs)
    for (int r = 0; r < repeats; ++r) {
      const run::RunKey key{env, r};
      store.begin_run(key, 7 + r, generations);
      std::vector<evo::Individual> pop;
      for (int g = 0; g <= generations; ++g) {
        std::vector<evo::Individual> born;
        for (int i = 0; i < 6; ++i) {
          Rng rng(100 + r, g, i, 9);
          evo::Individual ind;
          ind.genome = random_genome(rng);
          ind.record = toy_record(env, ind.genome);
          ind.birth = birth++;
          ind.generation = g;
          ind.index = i;
          ind.operators = {"random"};
          born.push_back(ind);
        }
        std::vector<evo::Individual> all = pop;
        all.insert(all.end(), born.begin(), born.end());
        evo::rank(all);
        all.resize(6);
        pop = all;
        store.write_generation(key, g, born, std::vector<bool>(born.size(), false), pop,
                               evo::compute_stats(pop, g), 0.0);
      }
      store.finish_run(key);
    }
}

}  // namespace tarsus::analysis::toy
