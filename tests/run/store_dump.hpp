#pragma once
// Test helper: every stored result of an experiment store as text, leaving out the
// timing columns (wall-clock, not results).
#include <string>

#include "tarsus/run/store.hpp"

namespace tarsus::run::testing {

inline std::string dump_results(ExperimentStore& store) {
  std::string out;
  const char* queries[] = {
      "SELECT env, repeat, birth, generation, idx, parent_a, parent_b, operators, genome, status, "
      "reject_kind, reject_reason, quote(fitness), quote(torque_mean_nm), voxel_count, record, "
      "from_cache FROM individuals ORDER BY env, repeat, birth",
      "SELECT env, repeat, generation, rank, birth FROM population ORDER BY env, repeat, generation, rank",
      "SELECT env, repeat, generation, n_valid, n_rejected, quote(best), quote(mean), quote(worst), "
      "quote(stddev), best_birth, best_voxels, quote(mean_voxels), evaluations, cache_hits "
      "FROM generations ORDER BY env, repeat, generation",
      "SELECT env, repeat, seed, generations_target, status FROM runs ORDER BY env, repeat"};
  for (const char* q : queries) {
    Statement s = store.db().prepare(q);
    int cols = 0;
    for (const char* p = q; *p && std::string(p).rfind("FROM", 0) != 0; ++p) cols += *p == ',';
    ++cols;
    while (s.step()) {
      for (int c = 0; c < cols; ++c) out += s.column_text(c) + "|";
      out += "\n";
    }
    out += "--\n";
  }
  return out;
}

}  // namespace tarsus::run::testing
