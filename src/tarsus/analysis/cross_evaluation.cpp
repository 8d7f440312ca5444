#include "tarsus/analysis/cross_evaluation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <toml++/toml.h>

#include "tarsus/analysis/json_util.hpp"
#include "tarsus/core/error.hpp"
#include "tarsus/env/registry.hpp"
#include "tarsus/evo/selection.hpp"
#include "tarsus/genome/genome_json.hpp"
#include "tarsus/run/evaluator.hpp"
#include "tarsus/run/progress.hpp"
#include "tarsus/run/record_json.hpp"
#include "tarsus/run/store.hpp"

namespace tarsus::analysis {

namespace {

// Additive to the store schema (store_schema 1): created on first use.
const char* kCrossSchema = R"sql(
CREATE TABLE IF NOT EXISTS cross_evaluations(
  env TEXT NOT NULL, repeat INTEGER NOT NULL, birth INTEGER NOT NULL,
  target_env TEXT NOT NULL, target_config_hash TEXT NOT NULL,
  genome TEXT NOT NULL, status TEXT NOT NULL, reject_kind TEXT NOT NULL,
  fitness REAL, record TEXT NOT NULL,
  PRIMARY KEY(env, repeat, birth, target_env, target_config_hash));
)sql";

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<double> ranked_sample(const std::vector<double>& x, double rejected_value) {
  std::vector<double> out(x);
  for (double& v : out)
    if (!std::isfinite(v)) v = rejected_value;
  return out;
}

}  // namespace

std::string fnv1a_hex(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a 64 offset basis
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ull;  // FNV prime
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string config_with_lanes(const std::string& config_toml, int n, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(config_toml, source);
  } catch (const toml::parse_error& e) {
    throw InputError(source, "", std::string(e.description()));
  }
  if (!root["env"].as_table()) root.insert_or_assign("env", toml::table{});
  root["env"].as_table()->insert_or_assign("lanes", n);
  std::ostringstream o;
  o << root << "\n";
  return o.str();
}

ObjectiveLookup builtin_objective_lookup() {
  return [](const std::string& env, const std::string& config, const std::string& source) {
    return run::builtin_objectives().get(env, source, "run.env").make(config, source);
  };
}

void check_lanes_option(int lanes) {
  if (lanes < 0 || lanes > kMaxLanes)
    throw InputError("--lanes", "", "value " + std::to_string(lanes) + " out of range [2, " +
                                        std::to_string(kMaxLanes) + "] (0 or 1: as evolved)");
}

std::string lane_environments(const CrossTable& t) {
  std::string envs;
  for (std::size_t e = 0; e < t.lanes.size() && e < t.environments.size(); ++e)
    if (t.lanes[e] > 1) envs += (envs.empty() ? "" : ", ") + t.environments[e];
  return envs;
}

int lane_count(const CrossTable& t) {
  int n = 1;
  for (const int l : t.lanes) n = std::max(n, l);
  return n;
}

CrossTable cross_evaluate(const ExperimentData& data, const ObjectiveLookup& lookup, int threads,
                          int lanes, const CrossProgressFn& progress, CrossLegs legs) {
  check_lanes_option(lanes);
  CrossTable t;
  t.environments = data.environments;
  const std::size_t nr = data.repeats.size();
  std::vector<bool> included(nr, true);
  for (std::size_t i = 0; i < nr; ++i) {
    const RepeatData& r = data.repeats[i];
    if (legs == CrossLegs::kFinishedRuns && !r.finished) {
      included[i] = false;
      t.left_out.push_back(label_at_generation(r.label(), r.last_generation, r.generations_target));
    }
  }
  const std::size_t ne = t.environments.size();
  // Environments whose strides are samples get the lanes; the others one stride, as evolved.
  t.lanes.assign(ne, 1);
  for (std::size_t e = 0; e < ne; ++e)
    if (lanes >= 2 && has_lanes(t.environments[e])) t.lanes[e] = lanes;
  auto env_index = [&](const std::string& e) {
    return static_cast<std::size_t>(std::find(t.environments.begin(), t.environments.end(), e) -
                                    t.environments.begin());
  };
  // The configuration each environment is evaluated under, and its factory (validates the
  // configuration and the environment's availability before anything is evaluated or stored).
  std::vector<std::string> config(ne), config_hash(ne), source(ne);
  std::vector<run::ObjectiveFactory> factory(ne);
  for (std::size_t e = 0; e < ne; ++e) {
    const RepeatData& first = data.repeats[data.of_env(t.environments[e]).front()];
    source[e] = (first.run_dir / "config.toml").string();
    config[e] = t.lanes[e] > 1 ? config_with_lanes(first.config_toml, t.lanes[e], source[e]) : first.config_toml;
    config_hash[e] = fnv1a_hex(config[e]);
    if (ne > 1 || t.lanes[e] > 1) factory[e] = lookup(t.environments[e], config[e], source[e]);
  }

  std::map<std::string, std::unique_ptr<run::ExperimentStore>> stores;
  auto store_of = [&](const RepeatData& r) -> run::ExperimentStore& {
    auto& s = stores[r.run_dir.string()];
    if (!s) {
      s = std::make_unique<run::ExperimentStore>((r.run_dir / "experiment.sqlite").string(), false);
      s->db().exec(kCrossSchema);
    }
    return *s;
  };

  std::vector<std::vector<double>> fitness(nr, std::vector<double>(ne, kInf));
  std::vector<std::string> genome_json(nr);
  for (std::size_t i = 0; i < nr; ++i) {
    const RepeatData& r = data.repeats[i];
    genome_json[i] = genome_to_json(r.best.genome, -1);
    fitness[i][env_index(r.env)] = evo::is_valid(r.best.record) ? r.best.record.fitness : kInf;
  }
  for (std::size_t e = 0; e < ne; ++e) {
    std::vector<std::size_t> todo;
    for (std::size_t i = 0; i < nr; ++i) {
      const RepeatData& r = data.repeats[i];
      if (!included[i]) continue;
      if (r.env == t.environments[e] && t.lanes[e] == 1) continue;  // the stored fitness
      auto s = store_of(r).db().prepare(
          "SELECT fitness, status FROM cross_evaluations WHERE env = ? AND repeat = ? AND birth = ? "
          "AND target_env = ? AND target_config_hash = ? AND genome = ?");
      s.bind(1, r.env).bind(2, r.repeat).bind(3, r.best.birth).bind(4, t.environments[e])
          .bind(5, config_hash[e]).bind(6, genome_json[i]);
      if (s.step()) {
        fitness[i][e] = s.column_text(1) == "ok" ? s.column_optional_double(0).value_or(kInf) : kInf;
        ++t.cached;
      } else {
        todo.push_back(i);
      }
    }
    if (todo.empty()) continue;
    run::Evaluator evaluator(factory[e], std::min<int>(threads <= 0 ? 0 : threads, static_cast<int>(todo.size())));
    std::vector<run::EvalRequest> batch;
    for (std::size_t i : todo) {
      const RepeatData& r = data.repeats[i];
      run::EvalContext ctx;
      ctx.seed = r.seed;
      ctx.repeat = r.repeat;
      ctx.generation = r.last_generation;
      ctx.individual = 0;
      batch.push_back({&r.best.genome, ctx});
    }
    const std::string where = t.environments[e] +
                              (t.lanes[e] > 1 ? " (" + std::to_string(t.lanes[e]) + " lanes)" : "");
    if (progress)
      progress("cross: " + std::to_string(todo.size()) + (todo.size() == 1 ? " leg" : " legs") +
               " to evaluate in " + where);
    const auto start = std::chrono::steady_clock::now();
    std::size_t done = 0;
    // Stored as each one finishes (one call at a time, from the thread that computed it).
    const run::RecordDoneFn store_record = [&](std::size_t b, const EvaluationRecord& rec) {
      const std::size_t i = todo[b];
      const RepeatData& r = data.repeats[i];
      const bool ok = evo::is_valid(rec);
      fitness[i][e] = ok ? rec.fitness : kInf;
      store_of(r).db().prepare(
          "INSERT OR REPLACE INTO cross_evaluations(env, repeat, birth, target_env, target_config_hash, "
          "genome, status, reject_kind, fitness, record) VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")
          .bind(1, r.env).bind(2, r.repeat).bind(3, r.best.birth).bind(4, t.environments[e])
          .bind(5, config_hash[e]).bind(6, genome_json[i]).bind(7, ok ? std::string("ok") : std::string("rejected"))
          .bind(8, rec.reject_kind).bind(9, ok ? rec.fitness : kInf).bind(10, run::record_to_json(rec))
          .run();
      ++t.evaluated;
      ++done;
      if (progress) {
        char f[64];
        if (ok) std::snprintf(f, sizeof f, "%.6g", rec.fitness);
        else std::snprintf(f, sizeof f, "rejected (%s)", rec.reject_kind.c_str());
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        progress("cross: " + r.env + " r" + std::to_string(r.repeat) + " in " + where + ": " + f + "  [" +
                 std::to_string(done) + "/" + std::to_string(todo.size()) + ", " + run::format_duration(s) + "]");
      }
    };
    evaluator.evaluate(batch, store_record);
  }

  t.cells.assign(ne, std::vector<CrossCell>(ne));
  for (std::size_t o = 0; o < ne; ++o)
    for (std::size_t e = 0; e < ne; ++e) {
      CrossCell& c = t.cells[o][e];
      c.origin = t.environments[o];
      c.target = t.environments[e];
      c.diagonal = o == e;
      for (int i : data.of_env(c.origin))
        if (included[i]) c.fitness.push_back(fitness[i][e]);
      c.n_rejected = static_cast<int>(std::count_if(c.fitness.begin(), c.fitness.end(),
                                                    [](double v) { return !std::isfinite(v); }));
      c.stats = mean_se(c.fitness);
    }
  for (std::size_t e = 0; e < ne; ++e) {
    const CrossCell& diag = t.cells[e][e];
    for (std::size_t o = 0; o < ne; ++o) {
      if (o == e) continue;
      CrossCell& c = t.cells[o][e];
      if (diag.fitness.empty() || c.fitness.empty()) continue;  // a row left out: no test
      double top = -kInf;
      for (double v : diag.fitness) if (std::isfinite(v)) top = std::max(top, v);
      for (double v : c.fitness) if (std::isfinite(v)) top = std::max(top, v);
      if (!std::isfinite(top)) continue;  // everything rejected: no test
      const double rejected = top + std::max(1.0, std::abs(top));
      const auto x = ranked_sample(diag.fitness, rejected), y = ranked_sample(c.fitness, rejected);
      c.vs_diagonal = mann_whitney_u(x, y, Alternative::kTwoSided);
      c.vs_diagonal_less = mann_whitney_u(x, y, Alternative::kLess);
    }
  }
  return t;
}

nlohmann::json to_json(const CrossTable& t) {
  nlohmann::json cells = nlohmann::json::array();
  for (const auto& row : t.cells)
    for (const auto& c : row) {
      nlohmann::json j{{"origin", c.origin}, {"env", c.target}, {"diagonal", c.diagonal},
                       {"n", c.fitness.size()}, {"n_valid", c.stats.n}, {"n_rejected", c.n_rejected},
                       {"mean", json_number(c.stats.mean)}, {"se", json_number(c.stats.se)},
                       {"fitness", json_numbers(c.fitness)}};
      if (c.vs_diagonal) {
        j["mann_whitney_vs_diagonal"] = {
            {"u_diagonal", c.vs_diagonal->u}, {"p_two_sided", c.vs_diagonal->p},
            {"p_diagonal_lower", c.vs_diagonal_less->p},
            {"method", to_string(c.vs_diagonal->method_used)},
            {"significant", c.vs_diagonal->p < 0.05}};
      }
      cells.push_back(j);
    }
  nlohmann::json lanes = nlohmann::json::object();
  for (std::size_t e = 0; e < t.environments.size() && e < t.lanes.size(); ++e)
    lanes[t.environments[e]] = t.lanes[e];
  return {{"environments", t.environments}, {"cells", cells}, {"lanes", lanes}, {"left_out", t.left_out},
          {"evaluated", t.evaluated}, {"cached", t.cached},
          {"fitness_note", "minimised; rejected legs are +inf (null), left out of mean/se, ranked worst in the test"}};
}

nlohmann::json to_json(const std::optional<CrossTable>& t) { return t ? to_json(*t) : nlohmann::json(nullptr); }

std::string to_text(const CrossTable& t) {
  std::ostringstream s;
  s << "Cross-evaluation: mean fitness ± standard error of each repeat's best leg (lower is better)\n"
       "rows: evolved in; columns: evaluated in; p: Mann-Whitney U (two-sided) against the column's diagonal\n";
  const int w = 30;
  char buf[128];
  std::snprintf(buf, sizeof buf, "%-15s", "origin \\ env");
  s << buf;
  for (const auto& e : t.environments) s << pad_right(e, w);
  s << "\n";
  for (const auto& row : t.cells) {
    std::snprintf(buf, sizeof buf, "%-15s", row.front().origin.c_str());
    s << buf;
    for (const auto& c : row) {
      std::string cell = format_mean_se(c.stats.mean, c.stats.se);
      if (c.n_rejected > 0) cell += " rej " + std::to_string(c.n_rejected);
      if (c.diagonal) cell += " *";
      else if (c.vs_diagonal) {
        std::snprintf(buf, sizeof buf, " p=%.3g", c.vs_diagonal->p);
        cell += buf;
      }
      s << pad_right(cell, w);
    }
    s << "\n";
  }
  s << "(* diagonal: ";
  bool any_lanes = false;
  for (std::size_t e = 0; e < t.lanes.size(); ++e)
    if (t.lanes[e] > 1) {
      s << t.environments[e] << " re-evaluated like every cell of its column, the mean of " << t.lanes[e]
        << " lanes; ";
      any_lanes = true;
    }
  s << (any_lanes ? "elsewhere " : "") << "stored fitness, n = repeats per environment; " << t.evaluated
    << " evaluated now, " << t.cached << " from the cache)\n";
  if (!t.left_out.empty()) {
    s << "(finished runs only; left out, unfinished:";
    for (std::size_t k = 0; k < t.left_out.size(); ++k) s << (k ? ", " : " ") << t.left_out[k];
    s << ")\n";
  }
  return s.str();
}

}  // namespace tarsus::analysis
