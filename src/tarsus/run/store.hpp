#pragma once
// The experiment store: one SQLite file per run directory (experiment.sqlite), WAL mode.
// Tables (docs/run-directory.md):
//   meta(key, value)                         config TOML, versions
//   individuals(env, repeat, birth, ...)     every evaluated individual with its record
//   population(env, repeat, generation, rank, birth)   survivors after each generation
//   generations(env, repeat, generation, ...)          statistics of the survivors
//   runs(env, repeat, seed, generations_target, status)
// A generation (its evaluated batch, survivors and statistics) is written in one
// transaction, so a killed run loses at most the evaluations in flight.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tarsus/evo/individual.hpp"
#include "tarsus/evo/selection.hpp"
#include "tarsus/run/sqlite.hpp"

namespace tarsus::run {

struct RunKey {
  std::string env;
  int repeat = 0;
  bool operator==(const RunKey&) const = default;
};

struct StoredIndividual {
  evo::Individual individual;
  bool from_cache = false;
  std::string genome_json;
};

class ExperimentStore {
 public:
  explicit ExperimentStore(const std::string& path, bool create = true);
  // An existing store, opened to read only: nothing is written (no schema, no pragma), so
  // the analysis commands can read a store beside the experiment that is writing it, or
  // from a copy they may not write. Writing through it throws.
  ExperimentStore(const std::string& path, Database::ReadOnly);

  void set_meta(const std::string& key, const std::string& value);
  std::optional<std::string> meta(const std::string& key);

  void begin_run(const RunKey& run, std::uint64_t seed, int generations_target);
  void finish_run(const RunKey& run);
  std::vector<RunKey> runs();
  std::optional<std::string> run_status(const RunKey& run);

  // One transaction: the evaluated batch, the survivors (in rank order) and their stats.
  void write_generation(const RunKey& run, int generation,
                        const std::vector<evo::Individual>& evaluated,
                        const std::vector<bool>& from_cache,
                        const std::vector<evo::Individual>& survivors,
                        const evo::GenerationStats& stats, double wall_s);

  // An evaluation of `generation` finished before the generation is stored (each is
  // written at once; write_generation clears them), so a killed run loses none.
  void write_pending(const RunKey& run, int generation, const std::string& genome_json,
                     const EvaluationRecord& record);
  std::vector<std::pair<std::string, EvaluationRecord>> load_pending(const RunKey& run, int generation);
  // Highest generation fully written, if any.
  std::optional<int> last_generation(const RunKey& run);
  // Survivors after `generation`, in rank order.
  std::vector<evo::Individual> load_population(const RunKey& run, int generation);
  // Every individual of the run (for the cache and exports), ordered by birth.
  std::vector<StoredIndividual> load_individuals(const RunKey& run);
  std::vector<evo::GenerationStats> load_stats(const RunKey& run);

  Database& db() { return db_; }

 private:
  Database db_;
};

}  // namespace tarsus::run
