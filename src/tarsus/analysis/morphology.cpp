#include "tarsus/analysis/morphology.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "tarsus/analysis/json_util.hpp"
#include "tarsus/analysis/voxel_similarity.hpp"
#include "tarsus/core/rng.hpp"
#include "tarsus/shape/voxelize.hpp"

namespace tarsus::analysis {

EnvAverages env_averages(const Matrix& m, const std::vector<std::string>& env_of,
                         const std::vector<std::string>& environments) {
  const std::size_t ne = environments.size();
  EnvAverages out;
  out.cell.assign(ne, std::vector<MeanSe>(ne));
  for (std::size_t e = 0; e < ne; ++e)
    for (std::size_t f = 0; f < ne; ++f) {
      std::vector<double> v;
      for (std::size_t i = 0; i < m.size(); ++i)
        for (std::size_t j = 0; j < m.size(); ++j) {
          if (env_of[i] != environments[e] || env_of[j] != environments[f]) continue;
          if (e == f && j <= i) continue;  // within: unordered pairs of distinct legs
          v.push_back(m[i][j]);
        }
      out.cell[e][f] = mean_se(v);
    }
  return out;
}

Morphology analyse_morphology(const ExperimentData& data, const MorphologyOptions& opt) {
  Morphology m;
  m.environments = data.environments;
  const std::size_t n = data.repeats.size();
  std::vector<VoxelGrid> grids;
  std::vector<ReebGraph> graphs;
  for (const auto& r : data.repeats) {
    m.labels.push_back(r.label());
    m.env_of.push_back(r.env);
    VoxelGrid g = voxelize(r.best.genome).grid;
    m.voxel_counts.push_back(g.count());
    TriangleMesh mesh = g.count() > 0 ? build_surface(g, opt.surface).mesh : TriangleMesh{};
    graphs.push_back(mesh.empty() ? ReebGraph{} : build_reeb_graph(mesh, opt.reeb));
    m.meshes.push_back(std::move(mesh));
    grids.push_back(std::move(g));
  }
  std::vector<std::vector<double>> counts(m.environments.size());  // per environment
  for (std::size_t e = 0; e < m.environments.size(); ++e) {
    for (std::size_t i = 0; i < n; ++i)
      if (m.env_of[i] == m.environments[e]) counts[e].push_back(m.voxel_counts[i]);
    m.voxel_count_by_env.push_back(mean_se(counts[e]));
  }
  for (std::size_t a = 0; a < m.environments.size(); ++a)
    for (std::size_t b = a + 1; b < m.environments.size(); ++b)
      if (!counts[a].empty() && !counts[b].empty())
        m.voxel_count_tests.push_back({m.environments[a], m.environments[b], mann_whitney_u(counts[a], counts[b])});
  m.agreement_percent.assign(n, std::vector<double>(n, 100.0));
  m.jaccard.assign(n, std::vector<double>(n, 1.0));
  m.reeb.assign(n, std::vector<double>(n, 1.0));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const VoxelSimilarity s = voxel_similarity(grids[i], grids[j]);
      m.agreement_percent[i][j] = m.agreement_percent[j][i] = s.agreement_percent;
      m.jaccard[i][j] = m.jaccard[j][i] = s.jaccard;
      const bool both = !graphs[i].levels.empty() && !graphs[j].levels.empty();
      const double sim = both ? reeb_similarity(graphs[i], graphs[j], opt.reeb.weight_area) : 0.0;
      m.reeb[i][j] = m.reeb[j][i] = sim;
    }
  m.agreement_avg = env_averages(m.agreement_percent, m.env_of, m.environments);
  m.jaccard_avg = env_averages(m.jaccard, m.env_of, m.environments);
  m.reeb_avg = env_averages(m.reeb, m.env_of, m.environments);
  m.agreement_test = within_between_test(m.agreement_percent, m.env_of);
  m.jaccard_test = within_between_test(m.jaccard, m.env_of);
  m.reeb_test = within_between_test(m.reeb, m.env_of);
  return m;
}

WithinBetweenTest within_between_test(const Matrix& m, const std::vector<std::string>& env_of, int permutations,
                                      std::uint64_t seed) {
  const std::size_t n = env_of.size();
  // Labels as small integers; the statistic for a labelling.
  std::vector<int> label(n);
  for (std::size_t i = 0; i < n; ++i)
    label[i] = static_cast<int>(std::find(env_of.begin(), env_of.end(), env_of[i]) - env_of.begin());
  auto stat = [&](const std::vector<int>& l, double& within, double& between) {
    double sw = 0, sb = 0;
    int nw = 0, nb = 0;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        if (l[i] == l[j]) {
          sw += m[i][j];
          ++nw;
        } else {
          sb += m[i][j];
          ++nb;
        }
      }
    within = nw ? sw / nw : std::nan("");
    between = nb ? sb / nb : std::nan("");
    return within - between;
  };
  WithinBetweenTest t;
  const double observed = stat(label, t.within, t.between);
  if (!std::isfinite(observed)) {
    t.p = std::nan("");
    return t;
  }
  Rng rng(seed, 0x4d616e74656cULL);  // "Mantel"
  std::vector<int> l = label;
  int at_least = 0;
  const double tol = 1e-12 * std::max(1.0, std::abs(observed));
  for (int k = 0; k < permutations; ++k) {
    for (std::size_t i = n - 1; i > 0; --i)  // Fisher–Yates
      std::swap(l[i], l[static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(i)))]);
    double w, b;
    if (stat(l, w, b) >= observed - tol) ++at_least;
  }
  t.permutations = permutations;
  t.p = (1.0 + at_least) / (1.0 + permutations);
  return t;
}

namespace {

nlohmann::json averages_json(const EnvAverages& a, const std::vector<std::string>& envs) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t e = 0; e < envs.size(); ++e)
    for (std::size_t f = e; f < envs.size(); ++f) {
      const MeanSe& c = a.cell[e][f];
      out.push_back({{"a", envs[e]}, {"b", envs[f]}, {"kind", e == f ? "within" : "between"},
                     {"pairs", c.n}, {"mean", json_number(c.mean)}, {"se", json_number(c.se)}});
    }
  return out;
}

nlohmann::json test_json(const WithinBetweenTest& t) {
  return {{"within", json_number(t.within)}, {"between", json_number(t.between)}, {"p", json_number(t.p)},
          {"permutations", t.permutations}, {"alternative", "within > between (one-sided)"},
          {"significant", std::isfinite(t.p) && t.p < 0.05}};
}

nlohmann::json matrix_json(const Matrix& m) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& row : m) out.push_back(json_numbers(row));
  return out;
}

void averages_text(std::ostringstream& s, const char* title, const EnvAverages& a,
                   const std::vector<std::string>& envs) {
  char buf[96];
  s << title << "\n";
  std::snprintf(buf, sizeof buf, "  %-14s ", "");
  s << buf;
  for (const auto& e : envs) {
    std::snprintf(buf, sizeof buf, "%-22s", e.c_str());
    s << buf;
  }
  s << "\n";
  for (std::size_t e = 0; e < envs.size(); ++e) {
    std::snprintf(buf, sizeof buf, "  %-14s ", envs[e].c_str());
    s << buf;
    for (std::size_t f = 0; f < envs.size(); ++f) {
      std::snprintf(buf, sizeof buf, "%-22s", format_mean_se(a.cell[e][f].mean, a.cell[e][f].se).c_str());
      s << buf;
    }
    s << "\n";
  }
}

}  // namespace

std::string within_between_line(const WithinBetweenTest& t) {
  char buf[200];
  if (!std::isfinite(t.p)) return "no within/between test (it needs two environments, one with two legs)";
  std::snprintf(buf, sizeof buf,
                "within %.4g vs between %.4g: permutation p = %.3g (one-sided, %d shuffles of the environment labels)%s",
                t.within, t.between, t.p, t.permutations, t.p < 0.05 ? " *" : "");
  return buf;
}

nlohmann::json to_json(const Morphology& m) {
  nlohmann::json counts = nlohmann::json::array();
  for (std::size_t e = 0; e < m.environments.size(); ++e) {
    std::vector<int> c;
    for (std::size_t i = 0; i < m.labels.size(); ++i)
      if (m.env_of[i] == m.environments[e]) c.push_back(m.voxel_counts[i]);
    counts.push_back({{"env", m.environments[e]}, {"counts", c},
                      {"mean", json_number(m.voxel_count_by_env[e].mean)},
                      {"se", json_number(m.voxel_count_by_env[e].se)}});
  }
  nlohmann::json tests = nlohmann::json::array();
  for (const auto& t : m.voxel_count_tests)
    tests.push_back({{"a", t.env_a}, {"b", t.env_b}, {"u", t.result.u}, {"p", t.result.p},
                     {"method", to_string(t.result.method_used)}, {"significant", t.result.p < 0.05}});
  return {{"legs", m.labels},
          {"leg_env", m.env_of},
          {"voxel_counts", counts},
          {"voxel_count_tests", tests},
          {"agreement_percent", {{"definition", "100 * cells where both legs agree (both full or both empty) / all grid cells"},
                                 {"matrix", matrix_json(m.agreement_percent)},
                                 {"averages", averages_json(m.agreement_avg, m.environments)},
                                 {"within_between", test_json(m.agreement_test)}}},
          {"jaccard", {{"definition", "|A and B| / |A or B| over full voxels"},
                       {"matrix", matrix_json(m.jaccard)},
                       {"averages", averages_json(m.jaccard_avg, m.environments)},
                       {"within_between", test_json(m.jaccard_test)}}},
          {"reeb", {{"definition", "Hilaga et al. 2001 multiresolution Reeb graph SIM, 0-1, SIM(M,M) = 1"},
                    {"matrix", matrix_json(m.reeb)},
                    {"averages", averages_json(m.reeb_avg, m.environments)},
                    {"within_between", test_json(m.reeb_test)}}}};
}

std::string to_text(const Morphology& m) {
  std::ostringstream s;
  s << "Morphology of the best legs\n";
  s << "Occupied voxels (mean ± se over repeats):\n";
  char buf[96];
  for (std::size_t e = 0; e < m.environments.size(); ++e) {
    std::snprintf(buf, sizeof buf, "  %-12s %s (n=%d)\n", m.environments[e].c_str(),
                  format_mean_se(m.voxel_count_by_env[e].mean, m.voxel_count_by_env[e].se).c_str(),
                  m.voxel_count_by_env[e].n);
    s << buf;
  }
  if (!m.voxel_count_tests.empty()) {
    s << "Mann-Whitney U of the voxel counts between environments (two-sided; * p < 0.05)\n";
    for (const auto& t : m.voxel_count_tests) {
      std::snprintf(buf, sizeof buf, "  %-10s vs %-10s U = %-6g p = %.4g%s\n", t.env_a.c_str(), t.env_b.c_str(),
                    t.result.u, t.result.p, t.result.p < 0.05 ? " *" : "");
      s << buf;
    }
  }
  averages_text(s, "Voxel agreement % (both full or both empty; within on the diagonal, between off it):",
                m.agreement_avg, m.environments);
  s << "  " << within_between_line(m.agreement_test) << "\n";
  averages_text(s, "Voxel Jaccard |A∩B|/|A∪B|:", m.jaccard_avg, m.environments);
  s << "  " << within_between_line(m.jaccard_test) << "\n";
  averages_text(s, "Reeb-graph similarity SIM (Hilaga 2001; 1 = identical):", m.reeb_avg, m.environments);
  s << "  " << within_between_line(m.reeb_test) << "\n";
  return s.str();
}

}  // namespace tarsus::analysis
