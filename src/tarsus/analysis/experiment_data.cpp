#include "tarsus/analysis/experiment_data.hpp"

#include <algorithm>
#include <tuple>

#include "tarsus/core/error.hpp"
#include "tarsus/core/file_io.hpp"
#include "tarsus/run/run_directory.hpp"
#include "tarsus/run/store.hpp"

namespace tarsus::analysis {

namespace {
int env_rank(const std::string& env) {
  if (env == "soil") return 0;
  if (env == "gravel") return 1;
  if (env == "fluid") return 2;
  return 3;
}
}  // namespace

std::string RepeatData::label() const {
  std::string s = env + " r" + std::to_string(repeat);
  if (show_dir) s += " (" + run_dir.filename().string() + ")";
  return s;
}

std::string label_at_generation(const std::string& label, int generation, int of) {
  std::string s = label + " at " + std::to_string(generation);
  if (of >= 0) s += "/" + std::to_string(of);
  return s;
}

std::vector<int> ExperimentData::of_env(const std::string& env) const {
  std::vector<int> out;
  for (std::size_t i = 0; i < repeats.size(); ++i)
    if (repeats[i].env == env) out.push_back(static_cast<int>(i));
  return out;
}

ExperimentData load_experiment(const std::vector<std::string>& run_dirs) {
  if (run_dirs.empty()) throw InputError("RUN_DIR", "", "give at least one run directory");
  ExperimentData data;
  for (std::size_t d = 0; d < run_dirs.size(); ++d) {
    const run::RunDirectory dir{run_dirs[d]};
    if (!dir.has_store())
      throw InputError(run_dirs[d], "", "is not a run directory (no experiment.sqlite)");
    run::ExperimentStore store(dir.store_path().string(), run::Database::ReadOnly{});
    const run::ReadSnapshot snapshot(store.db());  // a generation committed meanwhile is not half read
    std::string config;
    if (std::filesystem::exists(dir.config_path())) config = read_text_file(dir.config_path().string());
    else config = store.meta("config_toml").value_or("");
    int found = 0;
    for (const auto& key : store.runs()) {
      const auto last = store.last_generation(key);
      if (!last) continue;
      RepeatData r;
      r.run_dir = dir.root;
      r.env = key.env;
      r.repeat = key.repeat;
      r.config_toml = config;
      auto s = store.db().prepare(
          "SELECT seed, generations_target, status FROM runs WHERE env = ? AND repeat = ?");
      s.bind(1, key.env).bind(2, key.repeat);
      if (s.step()) {
        r.seed = static_cast<std::uint64_t>(s.column_int(0));
        r.generations_target = static_cast<int>(s.column_int(1));
        r.finished = s.column_text(2) == "done";
      }
      r.stats = store.load_stats(key);
      auto q = store.db().prepare(
          "SELECT status, reject_kind, COUNT(*) FROM individuals WHERE env = ? AND repeat = ? "
          "GROUP BY status, reject_kind ORDER BY status, reject_kind");
      q.bind(1, key.env).bind(2, key.repeat);
      while (q.step()) {
        const int n = static_cast<int>(q.column_int(2));
        r.evaluated += n;
        if (q.column_text(0) == "ok") continue;
        r.rejected += n;
        r.rejections.emplace_back(q.column_text(1).empty() ? "unspecified" : q.column_text(1), n);
      }
      r.last_generation = *last;
      const auto pop = store.load_population(key, *last);
      if (pop.empty()) continue;
      r.best = pop.front();
      r.show_dir = run_dirs.size() > 1;
      data.repeats.push_back(std::move(r));
      ++found;
    }
    if (found == 0)
      throw InputError(run_dirs[d], "", "holds no stored generation (run it first)");
  }
  std::stable_sort(data.repeats.begin(), data.repeats.end(),
                   [](const RepeatData& a, const RepeatData& b) {
                     return std::make_tuple(env_rank(a.env), a.env) < std::make_tuple(env_rank(b.env), b.env);
                   });
  for (const auto& r : data.repeats)
    if (std::find(data.environments.begin(), data.environments.end(), r.env) == data.environments.end())
      data.environments.push_back(r.env);
  return data;
}

}  // namespace tarsus::analysis
