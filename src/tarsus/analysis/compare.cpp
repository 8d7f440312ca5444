#include "tarsus/analysis/compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "tarsus/analysis/json_util.hpp"
#include "tarsus/env/registry.hpp"

namespace tarsus::analysis {

namespace {
// Final (last generation) value of a metric for every repeat of env.
std::vector<double> final_values(const ExperimentData& data, const std::string& env, const std::string& metric) {
  std::vector<double> out;
  for (int i : data.of_env(env)) {
    const auto& s = data.repeats[i].stats.back();
    out.push_back(metric == "best" ? s.best : metric == "mean" ? s.mean : s.worst);
  }
  return out;
}

std::vector<double> finite_only(const std::vector<double>& v) {
  std::vector<double> out;
  for (double x : v) if (std::isfinite(x)) out.push_back(x);
  return out;
}

nlohmann::json mean_se_json(const MeanSe& m) {
  return {{"n", m.n}, {"mean", json_number(m.mean)}, {"se", json_number(m.se)}};
}
}  // namespace

std::vector<FitnessCurves> fitness_curves(const ExperimentData& data, double tolerance_fraction) {
  std::vector<FitnessCurves> out;
  for (const auto& env : data.environments) {
    FitnessCurves c;
    c.env = env;
    const auto idx = data.of_env(env);
    std::map<int, std::vector<const evo::GenerationStats*>> by_gen;
    for (int i : idx)
      for (const auto& s : data.repeats[i].stats) by_gen[s.generation].push_back(&s);
    std::vector<double> mean_best;
    for (const auto& [g, list] : by_gen) {
      std::vector<double> b, m, w;
      for (const auto* s : list) {
        b.push_back(s->best);
        m.push_back(s->mean);
        w.push_back(s->worst);
      }
      c.generation.push_back(g);
      c.best.push_back(mean_se(b));
      c.mean.push_back(mean_se(m));
      c.worst.push_back(mean_se(w));
      mean_best.push_back(c.best.back().mean);
    }
    const int ci = convergence_index(mean_best, tolerance_fraction);
    c.convergence_generation = ci >= 0 ? c.generation[ci] : -1;
    for (int i : idx) {
      std::vector<double> series;
      for (const auto& s : data.repeats[i].stats) series.push_back(s.best);
      const int k = convergence_index(series, tolerance_fraction);
      c.repeat_convergence.push_back(k >= 0 ? data.repeats[i].stats[k].generation : -1);
      const RepeatData& r = data.repeats[i];
      if (!r.finished) c.unfinished.push_back({r.label(), r.last_generation, r.generations_target});
    }
    c.final_best = mean_se(final_values(data, env, "best"));
    c.final_mean = mean_se(final_values(data, env, "mean"));
    c.final_worst = mean_se(final_values(data, env, "worst"));
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<EnvironmentTest> final_fitness_tests(const ExperimentData& data) {
  std::vector<EnvironmentTest> out;
  const auto& envs = data.environments;
  for (const char* metric : {"best", "mean", "worst"})
    for (std::size_t a = 0; a < envs.size(); ++a)
      for (std::size_t b = a + 1; b < envs.size(); ++b) {
        const auto x = finite_only(final_values(data, envs[a], metric));
        const auto y = finite_only(final_values(data, envs[b], metric));
        if (x.empty() || y.empty()) continue;
        out.push_back({metric, envs[a], envs[b], mann_whitney_u(x, y)});
      }
  return out;
}

Comparison compare(const ExperimentData& data, const ObjectiveLookup& lookup, int threads,
                   const MorphologyOptions& opt, int lanes, const CrossProgressFn& progress, CrossLegs legs) {
  check_lanes_option(lanes);
  Comparison c;
  c.environments = data.environments;
  c.curves = fitness_curves(data);
  c.tests = final_fitness_tests(data);
  c.cross = cross_evaluate(data, lookup, threads, 0, progress, legs);
  if (lanes >= 2 && std::any_of(data.environments.begin(), data.environments.end(),
                                [](const std::string& e) { return has_lanes(e); }))
    c.cross_lanes = cross_evaluate(data, lookup, threads, lanes, progress, legs);
  c.morphology = analyse_morphology(data, opt);
  return c;
}

std::string start_to_final_line(const FitnessCurves& c, int env_width) {
  if (c.generation.empty()) return {};
  auto part = [](const char* name, const MeanSe& a, const MeanSe& b) {
    std::string s = std::string(name) + " " + format_mean_se(a.mean, a.se) + " → " + format_mean_se(b.mean, b.se);
    if (std::isfinite(a.mean) && std::isfinite(b.mean) && a.mean != 0.0) {
      char r[32];
      std::snprintf(r, sizeof r, " (×%.3g)", b.mean / a.mean);
      s += r;
    }
    return s;
  };
  std::string env = c.env;
  if (static_cast<int>(env.size()) < env_width) env.resize(static_cast<std::size_t>(env_width), ' ');
  return env + "  generation " + std::to_string(c.generation.front()) + " → final: " +
         part("best", c.best.front(), c.final_best) + ", " + part("mean", c.mean.front(), c.final_mean) + ", " +
         part("worst", c.worst.front(), c.final_worst);
}

std::string unfinished_note(const FitnessCurves& c) {
  if (c.unfinished.empty()) return {};
  std::ostringstream s;
  s << c.env << ": " << c.unfinished.size() << " unfinished, their last stored generation taken as final:";
  for (std::size_t k = 0; k < c.unfinished.size(); ++k) {
    const auto& u = c.unfinished[k];
    s << (k ? ", " : " ") << label_at_generation(u.label, u.generation, u.of);
  }
  return s.str();
}

nlohmann::json to_json(const FitnessCurves& c) {
  auto series = [](const std::vector<MeanSe>& v) {
    nlohmann::json m = nlohmann::json::array(), s = nlohmann::json::array(), n = nlohmann::json::array();
    for (const auto& x : v) {
      m.push_back(json_number(x.mean));
      s.push_back(json_number(x.se));
      n.push_back(x.n);
    }
    return nlohmann::json{{"mean", m}, {"se", s}, {"n", n}};
  };
  return {{"env", c.env},
          {"generation", c.generation},
          {"best", series(c.best)},
          {"mean", series(c.mean)},
          {"worst", series(c.worst)},
          {"convergence_generation", c.convergence_generation},
          {"still_improving", still_improving(c)},
          {"recent_best_change_per_generation", json_number(recent_best_change(c))},
          {"recent_window", kRecentWindow},
          {"repeat_convergence_generation", c.repeat_convergence},
          {"unfinished", [&] {
             nlohmann::json u = nlohmann::json::array();
             for (const auto& x : c.unfinished)
               u.push_back({{"repeat", x.label}, {"generation", x.generation}, {"of", x.of}});
             return u;
           }()},
          {"start", c.generation.empty()
                        ? nlohmann::json(nullptr)
                        : nlohmann::json{{"generation", c.generation.front()},
                                         {"best", mean_se_json(c.best.front())},
                                         {"mean", mean_se_json(c.mean.front())},
                                         {"worst", mean_se_json(c.worst.front())}}},
          {"final", {{"best", mean_se_json(c.final_best)}, {"mean", mean_se_json(c.final_mean)},
                     {"worst", mean_se_json(c.final_worst)}}}};
}

nlohmann::json to_json(const Comparison& c) {
  nlohmann::json curves = nlohmann::json::array();
  for (const auto& x : c.curves) curves.push_back(to_json(x));
  nlohmann::json tests = nlohmann::json::array();
  for (const auto& t : c.tests)
    tests.push_back({{"metric", t.metric}, {"a", t.env_a}, {"b", t.env_b}, {"u", t.result.u},
                     {"p", t.result.p}, {"method", to_string(t.result.method_used)},
                     {"significant", t.result.p < 0.05}});
  nlohmann::json baselines = nlohmann::json::array();
  for (const auto& b : c.baselines) baselines.push_back(to_json(b));
  return {{"environments", c.environments},
          {"baselines", baselines},
          {"convergence_definition", "first generation after which the mean best fitness stays within 1% of its final value; still_improving: that is the last generation, so the curve had not converged; recent_best_change_per_generation: the mean best's geometric relative change per generation over the last recent_window generations (-0.025: falling 2.5 % a generation)"},
          {"fitness", curves},
          {"final_fitness_tests", tests},
          {"cross", to_json(c.cross)},
          {"cross_lanes", to_json(c.cross_lanes)},
          {"morphology", to_json(c.morphology)}};
}

bool still_improving(const FitnessCurves& c) {
  return c.generation.size() > 1 && c.convergence_generation == c.generation.back();
}

std::string convergence_label(const FitnessCurves& c) {
  return std::to_string(c.convergence_generation) + (still_improving(c) ? " (still improving)" : "");
}

double recent_best_change(const FitnessCurves& c, int window) {
  const auto n = static_cast<int>(c.best.size());
  if (window < 1 || n < window + 1) return std::nan("");
  const double last = c.best[n - 1].mean, before = c.best[n - 1 - window].mean;
  if (!(std::isfinite(last) && std::isfinite(before) && last > 0.0 && before > 0.0)) return std::nan("");
  return std::pow(last / before, 1.0 / window) - 1.0;
}

std::string recent_best_change_label(const FitnessCurves& c, int window) {
  const double r = recent_best_change(c, window);
  if (std::isnan(r)) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.1f %%/gen", 100.0 * r);
  return buf;
}

std::string to_text(const Comparison& c) {
  std::ostringstream s;
  char buf[160];
  s << "Fitness (final generation, mean ± se over repeats; lower is better) and convergence\n";
  const std::string recent = "mean best, last " + std::to_string(kRecentWindow) + " gens";
  std::snprintf(buf, sizeof buf, "  %-12s %-8s %-20s %-20s %-20s %-40s %s\n", "env", "repeats", "best", "mean",
                "worst", "converged at gen (mean best within 1%)", recent.c_str());
  s << buf;
  for (const auto& x : c.curves) {
    std::snprintf(buf, sizeof buf, "  %-12s %-8d ", x.env.c_str(), static_cast<int>(x.repeat_convergence.size()));
    s << buf << pad_right(format_mean_se(x.final_best.mean, x.final_best.se), 20) << " "
      << pad_right(format_mean_se(x.final_mean.mean, x.final_mean.se), 20) << " "
      << pad_right(format_mean_se(x.final_worst.mean, x.final_worst.se), 20) << " "
      << pad_right(convergence_label(x), 40) << " " << recent_best_change_label(x) << "\n";
  }
  for (const auto& x : c.curves)
    if (const std::string note = unfinished_note(x); !note.empty()) s << "  (" << note << ")\n";
  s << "From the first generation to the final one (mean ± se over repeats; ×: final ÷ first)\n";
  for (const auto& x : c.curves)
    if (const std::string line = start_to_final_line(x, 12); !line.empty()) s << "  " << line << "\n";
  if (!c.tests.empty()) {
    s << "Mann-Whitney U between environments (final fitness, two-sided; * p < 0.05)\n";
    for (const auto& t : c.tests) {
      std::snprintf(buf, sizeof buf, "  %-6s %-10s vs %-10s U = %-6g p = %.4g%s\n", t.metric.c_str(),
                    t.env_a.c_str(), t.env_b.c_str(), t.result.u, t.result.p, t.result.p < 0.05 ? " *" : "");
      s << buf;
    }
  }
  if (!c.baselines.empty()) s << "\n" << baseline_table_text(c.baselines);
  s << "\n" << to_text(c.cross);
  if (c.cross_lanes)
    s << "\nThe same on " << lane_count(*c.cross_lanes) << " held-out lanes (" << lane_environments(*c.cross_lanes)
      << "; no leg was selected on them):\n"
      << to_text(*c.cross_lanes);
  s << "\n" << to_text(c.morphology);
  return s.str();
}

}  // namespace tarsus::analysis
