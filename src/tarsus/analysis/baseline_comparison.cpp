#include "tarsus/analysis/baseline_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "tarsus/analysis/json_util.hpp"
#include "tarsus/core/error.hpp"
#include "tarsus/core/file_io.hpp"
#include "tarsus/env/registry.hpp"

namespace tarsus::analysis {

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

BaselineSet baseline_set_from_json(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(source, "", std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object() || !j.contains("environment") || !j["environment"].is_string() || !j.contains("legs") ||
      !j["legs"].is_array())
    throw InputError(source, "", "not a `tarsus baseline --json` output (needs environment and legs)");
  BaselineSet s;
  s.source = source;
  s.environment = j["environment"].get<std::string>();
  if (j.contains("material") && j["material"].is_string()) s.material = j["material"].get<std::string>();
  if (j.contains("lanes")) {  // as `tarsus baseline --lanes` accepts them (check_lanes)
    if (!j["lanes"].is_number_integer()) throw InputError(source, "lanes", "must be a whole number");
    const long long n = j["lanes"].get<long long>();
    const auto as_int = static_cast<int>(std::clamp<long long>(n, std::numeric_limits<int>::min(),
                                                               std::numeric_limits<int>::max()));
    check_lanes(s.environment, as_int, source, "lanes");  // [1, kMaxLanes], more than 1 for gravel only
    s.lanes = as_int;
  }
  for (std::size_t i = 0; i < j["legs"].size(); ++i) {
    const auto& l = j["legs"][i];
    const std::string f = "legs[" + std::to_string(i) + "]";
    if (!l.is_object() || !l.contains("leg") || !l["leg"].is_string() || !l.contains("status") ||
        !l["status"].is_string())
      throw InputError(source, f, "needs leg and status");
    StockResult r;
    r.leg = l["leg"].get<std::string>();
    r.ok = l["status"] == "ok";
    r.fitness = std::numeric_limits<double>::infinity();
    if (r.ok) {
      if (!l.contains("fitness") || !l["fitness"].is_number() || !std::isfinite(l["fitness"].get<double>()) ||
          l["fitness"].get<double>() <= 0.0)
        throw InputError(source, f + ".fitness", "must be a positive number for an ok leg");
      r.fitness = l["fitness"].get<double>();
    }
    if (l.contains("torque_mean_nm") && l["torque_mean_nm"].is_number()) r.torque_mean_nm = l["torque_mean_nm"];
    if (l.contains("occupancy_percent") && l["occupancy_percent"].is_number())
      r.occupancy_percent = l["occupancy_percent"];
    s.legs.push_back(r);
  }
  return s;
}

BaselineSet read_baseline_file(const std::string& path) {
  return baseline_set_from_json(read_text_file(path), path);
}

std::vector<BaselineComparison> compare_with_baselines(const ExperimentData& data,
                                                       const std::vector<BaselineSet>& sets,
                                                       const std::optional<CrossTable>& lanes_table) {
  for (const BaselineSet& s : sets)
    if (std::find(data.environments.begin(), data.environments.end(), s.environment) == data.environments.end())
      throw InputError(s.source, "environment",
                       "'" + s.environment + "' has no repeat in the runs given");
  std::vector<BaselineComparison> out;
  for (const std::string& env : data.environments) {
    const BaselineSet* set = nullptr;
    for (const BaselineSet& s : sets)
      if (s.environment == env) set = &s;
    if (set == nullptr) continue;
    BaselineComparison c;
    c.env = env;
    c.baseline_source = set->source;
    // The lanes table's diagonal when it measured env's legs on the stock file's lanes.
    const CrossCell* lanes_diagonal = nullptr;
    if (lanes_table && tarsus::has_lanes(env) && set->lanes > 1) {
      const CrossTable& t = *lanes_table;  // lanes and cells per environment (cross_evaluate)
      const auto e = static_cast<std::size_t>(std::find(t.environments.begin(), t.environments.end(), env) -
                                              t.environments.begin());
      if (e < t.environments.size() && t.lanes[e] == set->lanes) lanes_diagonal = &t.cells[e][e];
    }
    if (lanes_diagonal != nullptr) {
      c.evolved_lanes = set->lanes;
      for (double f : lanes_diagonal->fitness)  // of_env order; +inf (rejected) left out
        if (std::isfinite(f)) c.repeat_best.push_back(f);
    } else {
      for (int i : data.of_env(env)) {
        const double f = data.repeats[static_cast<std::size_t>(i)].best.record.fitness;
        if (std::isfinite(f)) c.repeat_best.push_back(f);
      }
    }
    c.best_stock_fitness = std::numeric_limits<double>::infinity();
    for (const StockResult& r : set->legs) {
      if (!r.ok) continue;
      c.stock_fitness.push_back(r.fitness);
      if (r.fitness < c.best_stock_fitness) {
        c.best_stock_fitness = r.fitness;
        c.best_stock_leg = r.leg;
      }
    }
    c.evolved_best = c.repeat_best.empty() ? std::numeric_limits<double>::quiet_NaN()
                                           : *std::min_element(c.repeat_best.begin(), c.repeat_best.end());
    const bool have_stock = !c.stock_fitness.empty();
    c.ratio = have_stock ? c.evolved_best / c.best_stock_fitness : std::numeric_limits<double>::quiet_NaN();
    c.median_ratio = have_stock ? median(c.repeat_best) / c.best_stock_fitness : std::numeric_limits<double>::quiet_NaN();
    for (double x : c.repeat_best) c.repeats_beating_best_stock += have_stock && x < c.best_stock_fitness ? 1 : 0;
    c.tested = have_stock && !c.repeat_best.empty();
    if (c.tested) {
      c.less = mann_whitney_u(c.repeat_best, c.stock_fitness, Alternative::kLess);
      c.two_sided = mann_whitney_u(c.repeat_best, c.stock_fitness, Alternative::kTwoSided);
    }
    c.stock_lanes = set->lanes;
    if (tarsus::has_lanes(env) && c.evolved_lanes > 1) {
      // Lane offsets (env::lane_offset_m): an odd count includes offset 0, the stride of evolution.
      c.note = env + ": both sides the mean of the same " + std::to_string(c.evolved_lanes) +
               " lanes (the evolved legs' from the cross table on lanes), ";
      c.note += c.evolved_lanes % 2 == 0
                    ? "none of them the stride an evolved leg was selected on"
                    : "one of them (offset 0) the stride the evolved legs were selected on, which favours them a little";
    } else if (tarsus::has_lanes(env)) {
      c.note = env + ": the evolved legs' fitness is the stride they were selected on (as stored)";
      c.note += set->lanes > 1 ? ", the stock legs' the mean of " + std::to_string(set->lanes) + " lanes"
                               : "; the stock legs' is one stride on the same path, on which they were not selected";
      c.note += ", so the evolved side is favoured; the cross-evaluation on held-out lanes (--lanes) shows by how "
                "much one stride flatters a selected leg";
    }
    out.push_back(std::move(c));
  }
  return out;
}

nlohmann::json to_json(const BaselineComparison& c) {
  nlohmann::json j = {{"environment", c.env},
                      {"baseline_file", c.baseline_source},
                      {"repeat_best", json_numbers(c.repeat_best)},
                      {"stock_fitness", json_numbers(c.stock_fitness)},
                      {"best_stock_leg", c.best_stock_leg},
                      {"best_stock_fitness", json_number(c.best_stock_fitness)},
                      {"evolved_best", json_number(c.evolved_best)},
                      {"ratio", json_number(c.ratio)},
                      {"median_ratio", json_number(c.median_ratio)},
                      {"stock_lanes", c.stock_lanes},
                      {"evolved_lanes", c.evolved_lanes},
                      {"note", c.note.empty() ? nlohmann::json(nullptr) : nlohmann::json(c.note)},
                      {"repeats_beating_best_stock", c.repeats_beating_best_stock}};
  if (c.tested) {
    j["mann_whitney"] = {{"x", "repeats' best fitness"},
                         {"y", "stock legs' fitness"},
                         {"u1", c.less.u},
                         {"p_less", c.less.p},
                         {"p_two_sided", c.two_sided.p},
                         {"method", to_string(c.less.method_used)}};
  } else {
    j["mann_whitney"] = nullptr;
  }
  return j;
}

std::string baseline_table_text(const std::vector<BaselineComparison>& cs) {
  if (cs.empty()) return "";
  std::string s = "Evolved best against the best stock leg (fitness, lower is better; Mann-Whitney x = repeats' best, "
                  "y = stock legs, H1 evolved < stock)\n";
  char buf[320];
  std::snprintf(buf, sizeof buf, "  %-10s %-22s %10s %12s %7s %8s %9s %10s %10s\n", "env", "best stock leg", "stock",
                "evolved best", "ratio", "median", "beat it", "p (less)", "p (2-sided)");
  s += buf;
  for (const BaselineComparison& c : cs) {
    const std::string beat = std::to_string(c.repeats_beating_best_stock) + "/" + std::to_string(c.repeat_best.size());
    std::snprintf(buf, sizeof buf, "  %-10s %-22s %10.4g %12.4g %7.3f %8.3f %9s %10.3g %10.3g\n", c.env.c_str(),
                  c.best_stock_leg.empty() ? "(all rejected)" : c.best_stock_leg.c_str(), c.best_stock_fitness,
                  c.evolved_best, c.ratio, c.median_ratio, beat.c_str(), c.tested ? c.less.p : std::nan(""),
                  c.tested ? c.two_sided.p : std::nan(""));
    s += buf;
  }
  for (const BaselineComparison& c : cs)
    if (!c.note.empty()) s += "  note: " + c.note + "\n";
  return s;
}

std::string baseline_table_html(const std::vector<BaselineComparison>& cs) {
  if (cs.empty()) return "";
  auto esc = [](const std::string& t) {
    std::string o;
    for (char ch : t) o += ch == '<' ? "&lt;" : ch == '>' ? "&gt;" : ch == '&' ? "&amp;" : std::string(1, ch);
    return o;
  };
  auto num = [](double v, const char* f) {
    if (!std::isfinite(v)) return std::string("–");
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return std::string(b);
  };
  std::string s =
      "<h3>Evolved best against the best stock leg</h3><p>Fitness, lower is better. Ratio = evolved best / best "
      "stock leg; Mann–Whitney U of the repeats' best fitness (x) against the stock legs' fitness (y), H1: x &lt; y "
      "(docs/baselines.md).</p><table class=\"grid\"><thead><tr><th>environment</th><th>best stock leg</th>"
      "<th>stock fitness</th><th>evolved best</th><th>ratio</th><th>median ratio</th><th>repeats below it</th>"
      "<th>U</th><th>p (less)</th><th>p (two-sided)</th></tr></thead><tbody>";
  for (const BaselineComparison& c : cs) {
    s += "<tr><th>" + esc(c.env) + "</th><td>" + esc(c.best_stock_leg.empty() ? "(all rejected)" : c.best_stock_leg) +
         "</td><td>" + num(c.best_stock_fitness, "%.4g") + "</td><td>" + num(c.evolved_best, "%.4g") + "</td><td>" +
         num(c.ratio, "%.3f") + "</td><td>" + num(c.median_ratio, "%.3f") + "</td><td>" +
         std::to_string(c.repeats_beating_best_stock) + "/" + std::to_string(c.repeat_best.size()) + "</td><td>" +
         (c.tested ? num(c.less.u, "%g") : "–") + "</td><td>" + (c.tested ? num(c.less.p, "%.3g") : "–") +
         (c.tested && c.less.p < 0.05 ? " *" : "") + "</td><td>" + (c.tested ? num(c.two_sided.p, "%.3g") : "–") +
         "</td></tr>";
  }
  s += "</tbody></table>";
  for (const BaselineComparison& c : cs)
    if (!c.note.empty()) s += "<p class=\"note\">" + esc(c.note) + "</p>";
  return s;
}

}  // namespace tarsus::analysis
