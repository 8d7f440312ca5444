#pragma once
// What the analysis reads from run directories (docs/run-directory.md). Every (env, repeat)
// with at least one stored generation in the store of every RUN_DIR given is one "repeat"
// of its environment; two `tarsus evolve` directories of the same environment therefore
// count as two repeats. The best leg of a repeat is rank 0 of its last stored generation.
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "tarsus/evo/individual.hpp"
#include "tarsus/evo/selection.hpp"

namespace tarsus::analysis {

struct RepeatData {
  std::filesystem::path run_dir;
  std::string env;
  int repeat = 0;
  std::uint64_t seed = 0;
  std::string config_toml;  // the run directory's config.toml
  std::vector<evo::GenerationStats> stats;  // per generation, over the valid survivors
  int last_generation = 0;
  int generations_target = -1;  // what the run was started for (-1: unknown)
  bool finished = true;         // the store marks the run done
  evo::Individual best;     // rank 0 of the last generation
  int evaluated = 0;        // individuals evaluated (stored), cache hits included
  int rejected = 0;         // of them rejected
  std::vector<std::pair<std::string, int>> rejections;  // (reject_kind, count), by kind
  std::string label() const;  // "soil r0" (+ " (dir)" when several directories are given)
  bool show_dir = false;
};

struct ExperimentData {
  std::vector<RepeatData> repeats;        // grouped by environment, then dir, then repeat
  std::vector<std::string> environments;  // soil, gravel, fluid first, then others sorted
  std::vector<int> of_env(const std::string& env) const;  // indices into repeats
};

// "soil r0 at 3/15": an unfinished repeat's label, its last stored generation and its
// target (" at 3" when the target is unknown, of < 0).
std::string label_at_generation(const std::string& label, int generation, int of);

// Throws InputError when a directory has no store or no stored generation at all.
ExperimentData load_experiment(const std::vector<std::string>& run_dirs);

}  // namespace tarsus::analysis
