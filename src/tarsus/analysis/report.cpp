#include "tarsus/analysis/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <utility>
#include <vector>

#include "tarsus/analysis/html_util.hpp"
#include "tarsus/analysis/json_util.hpp"
#include "tarsus/analysis/run_page.hpp"
#include "tarsus/analysis/svg_figures.hpp"
#include "tarsus/core/error.hpp"
#include "tarsus/core/file_io.hpp"
#include "tarsus/core/version.hpp"
#include "tarsus/genome/genome_json.hpp"
#include "tarsus/shape/mesh_io.hpp"

#ifndef TARSUS_WEB_DIR
#define TARSUS_WEB_DIR "web"
#endif

namespace tarsus::analysis {

namespace fs = std::filesystem;

namespace {

// (source under web/, name under assets/)
const std::vector<std::pair<std::string, std::string>> kAssets = {
    {"node_modules/three/build/three.min.js", "three.min.js"},
    {"node_modules/three/examples/js/controls/OrbitControls.js", "OrbitControls.js"},
    {"node_modules/three/LICENSE", "LICENSE-three.txt"},
    {"node_modules/uplot/dist/uPlot.iife.min.js", "uPlot.iife.min.js"},
    {"node_modules/uplot/dist/uPlot.min.css", "uPlot.min.css"},
    {"node_modules/uplot/LICENSE", "LICENSE-uplot.txt"},
    {"report.js", "report.js"},
    {"report.css", "report.css"},
};

std::string esc(const std::string& s) { return html_escape(s); }

std::string fmt_p(double p) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", p);
  return b;
}

std::string cross_table_html(const CrossTable& t) {
  std::ostringstream s;
  s << "<table class=\"grid\"><thead><tr><th>evolved in ↓ / evaluated in →</th>";
  for (const auto& e : t.environments) s << "<th>" << esc(e) << "</th>";
  s << "</tr></thead><tbody>";
  for (const auto& row : t.cells) {
    s << "<tr><th>" << esc(row.front().origin) << "</th>";
    for (const auto& c : row) {
      s << "<td class=\"" << (c.diagonal ? "diag" : "") << "\">" << esc(format_mean_se(c.stats.mean, c.stats.se));
      s << "<br><small>n = " << c.stats.n;
      if (c.n_rejected) s << ", " << c.n_rejected << " rejected";
      if (c.vs_diagonal)
        s << ", p = " << fmt_p(c.vs_diagonal->p) << (c.vs_diagonal->p < 0.05 ? " *" : "");
      s << "</small></td>";
    }
    s << "</tr>";
  }
  s << "</tbody></table>";
  for (std::size_t e = 0; e < t.lanes.size(); ++e)
    if (t.lanes[e] > 1)
      s << "<p><small>" << esc(t.environments[e]) << ": every leg, the diagonal's included, re-evaluated as the mean of "
        << t.lanes[e] << " lanes</small></p>";
  if (!t.left_out.empty()) {
    s << "<p class=\"note\">Finished runs only (--finished); left out, unfinished:";
    for (std::size_t k = 0; k < t.left_out.size(); ++k) s << (k ? ", " : " ") << esc(t.left_out[k]);
    s << ".</p>";
  }
  return s.str();
}

// The lanes table (compare --lanes) under its own heading: which environments and why.
std::string cross_lanes_html(const CrossTable& t) {
  std::ostringstream s;
  const std::string envs = lane_environments(t);
  const int n = lane_count(t);
  s << "<h3>The same on " << n << " lanes (" << esc(envs) << ")</h3><p>A " << esc(envs)
    << " stride is one chaotic sample, and the legs evolved there were selected on that one stride. Here every leg, "
       "the diagonal's too, is evaluated on "
    << n << " lanes no leg was selected on, and each cell is the mean over the lanes.</p>" << cross_table_html(t);
  return s.str();
}

std::string averages_html(const EnvAverages& a, const std::vector<std::string>& envs, const char* unit) {
  std::ostringstream s;
  s << "<table class=\"grid\"><thead><tr><th></th>";
  for (const auto& e : envs) s << "<th>" << esc(e) << "</th>";
  s << "</tr></thead><tbody>";
  for (std::size_t e = 0; e < envs.size(); ++e) {
    s << "<tr><th>" << esc(envs[e]) << "</th>";
    for (std::size_t f = 0; f < envs.size(); ++f) {
      const MeanSe& m = a.cell[e][f];
      s << "<td class=\"" << (e == f ? "diag" : "") << "\">" << esc(format_mean_se(m.mean, m.se)) << unit
        << "<br><small>" << m.n << " pairs</small></td>";
    }
    s << "</tr>";
  }
  s << "</tbody></table>";
  return s.str();
}

std::string fitness_table_html(const Comparison& c) {
  std::ostringstream s;
  s << "<table class=\"grid\"><thead><tr><th>environment</th><th>repeats</th><th>final best</th>"
       "<th>final mean</th><th>final worst</th><th>converged at generation</th><th>per repeat</th>"
       "<th title=\"the mean best's relative change per generation over the last "
    << kRecentWindow << " generations\">mean best, last " << kRecentWindow << " generations</th></tr></thead><tbody>";
  for (const auto& x : c.curves) {
    s << "<tr><th>" << esc(x.env) << "</th><td>" << x.repeat_convergence.size() << "</td><td>"
      << esc(format_mean_se(x.final_best.mean, x.final_best.se)) << "</td><td>"
      << esc(format_mean_se(x.final_mean.mean, x.final_mean.se)) << "</td><td>"
      << esc(format_mean_se(x.final_worst.mean, x.final_worst.se)) << "</td><td>" << esc(convergence_label(x))
      << "</td><td><small>";
    for (std::size_t k = 0; k < x.repeat_convergence.size(); ++k) s << (k ? ", " : "") << x.repeat_convergence[k];
    s << "</small></td><td>" << esc(recent_best_change_label(x)) << "</td></tr>";
  }
  s << "</tbody></table>";
  s << "<p>From the first generation to the final one (mean ± se over repeats; ×: final ÷ first):</p><ul>";
  for (const auto& x : c.curves)
    if (const std::string line = start_to_final_line(x); !line.empty()) s << "<li>" << esc(line) << "</li>";
  s << "</ul>";
  // Read mid-experiment the "final" columns mix generations; say which repeats they are.
  for (const auto& x : c.curves)
    if (const std::string note = unfinished_note(x); !note.empty()) s << "<p class=\"note\">" << esc(note) << "</p>";
  s << baseline_table_html(c.baselines);  // baseline_comparison.hpp; empty without --baseline
  if (!c.tests.empty()) {
    s << "<h3>Mann–Whitney U between environments (final fitness, two-sided)</h3>"
         "<table class=\"grid\"><thead><tr><th>metric</th><th>a</th><th>b</th><th>U</th><th>p</th></tr></thead><tbody>";
    for (const auto& t : c.tests)
      s << "<tr><td>" << t.metric << "</td><td>" << esc(t.env_a) << "</td><td>" << esc(t.env_b) << "</td><td>"
        << t.result.u << "</td><td>" << fmt_p(t.result.p) << (t.result.p < 0.05 ? " *" : "") << "</td></tr>";
    s << "</tbody></table>";
  }
  return s.str();
}

std::string voxel_counts_html(const Morphology& m) {
  std::ostringstream s;
  s << "<table class=\"grid\"><thead><tr><th>environment</th><th>mean ± se</th><th>per repeat</th></tr></thead><tbody>";
  for (std::size_t e = 0; e < m.environments.size(); ++e) {
    s << "<tr><th>" << esc(m.environments[e]) << "</th><td>"
      << esc(format_mean_se(m.voxel_count_by_env[e].mean, m.voxel_count_by_env[e].se)) << "</td><td><small>";
    bool first = true;
    for (std::size_t i = 0; i < m.labels.size(); ++i)
      if (m.env_of[i] == m.environments[e]) {
        s << (first ? "" : ", ") << m.voxel_counts[i];
        first = false;
      }
    s << "</small></td></tr>";
  }
  s << "</tbody></table>";
  if (!m.voxel_count_tests.empty()) {
    s << "<p>Mann–Whitney U of the voxel counts between environments (two-sided):</p><table class=\"grid\"><thead>"
         "<tr><th>a</th><th>b</th><th>U</th><th>p</th></tr></thead><tbody>";
    for (const auto& t : m.voxel_count_tests)
      s << "<tr><td>" << esc(t.env_a) << "</td><td>" << esc(t.env_b) << "</td><td>" << t.result.u << "</td><td>"
        << fmt_p(t.result.p) << (t.result.p < 0.05 ? " *" : "") << "</td></tr>";
    s << "</tbody></table>";
  }
  return s.str();
}

std::string figures_html(const std::vector<SvgFigure>& figs) {
  std::ostringstream s;
  s << "<ul class=\"figures\">";
  for (const auto& f : figs)
    s << "<li><a href=\"figures/" << esc(f.file) << "\">" << esc(f.file) << "</a> — " << esc(f.caption) << "</li>";
  s << "</ul>";
  return s.str();
}

std::string run_list_html(const Comparison& c, const ExperimentData& data) {
  std::ostringstream s;
  s << "<table class=\"grid\"><thead><tr><th>run</th><th>generations</th><th>best fitness</th><th>voxels</th>"
       "<th>evaluated</th><th>rejected</th><th>leg</th></tr></thead><tbody>";
  for (std::size_t i = 0; i < data.repeats.size(); ++i) {
    const RepeatData& r = data.repeats[i];
    const std::string stem = leg_stem(r, i);
    s << "<tr><th><a href=\"runs/" << stem << ".html\">" << esc(r.label()) << "</a></th><td>" << r.last_generation
      << "</td><td>" << esc(format_mean_se(r.best.record.fitness, std::nan(""))) << "</td><td>"
      << r.best.record.voxel_count << "</td><td>" << r.evaluated << "</td><td>" << r.rejected
      << "</td><td>" << (c.morphology.meshes[i].empty() ? "–" : "<a href=\"legs/" + stem + ".stl\">STL</a>")
      << "</td></tr>";
  }
  s << "</tbody></table>";
  return s.str();
}

}  // namespace

fs::path default_web_dir() {
  if (const char* env = std::getenv("TARSUS_WEB_DIR"); env != nullptr && *env != '\0') return env;
  return TARSUS_WEB_DIR;
}

std::string leg_stem(const RepeatData& r, std::size_t i) {
  return file_safe(r.env + "_r" + std::to_string(r.repeat) + (r.show_dir ? "_" + std::to_string(i) : ""));
}

nlohmann::json leg_json(const Comparison& c, const ExperimentData& data, std::size_t i, const std::string& prefix) {
  const RepeatData& r = data.repeats[i];
  const TriangleMesh& mesh = c.morphology.meshes[i];
  nlohmann::json v = nlohmann::json::array(), f = nlohmann::json::array();
  for (const auto& p : mesh.vertices)
    for (int k = 0; k < 3; ++k) v.push_back(std::round(p[k] * 1e5) / 100.0);  // mm, 0.01 mm
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) f.push_back(t[k]);
  const std::string stem = leg_stem(r, i);
  return {{"label", r.label()}, {"env", r.env}, {"repeat", r.repeat},
          {"fitness", json_number(r.best.record.fitness)}, {"voxels", c.morphology.voxel_counts[i]},
          {"generation", r.last_generation}, {"file", prefix + "legs/" + stem + ".stl"},
          {"page", prefix + "runs/" + stem + ".html"}, {"vertices_mm", v}, {"triangles", f}};
}

nlohmann::json report_data(const Comparison& c, const ExperimentData& data) {
  nlohmann::json legs = nlohmann::json::array();
  for (std::size_t i = 0; i < data.repeats.size(); ++i) legs.push_back(leg_json(c, data, i));
  nlohmann::json curves = nlohmann::json::array();
  for (const auto& x : c.curves) curves.push_back(to_json(x));
  return {{"tarsus_version", kVersion}, {"environments", c.environments}, {"fitness", curves},
          {"cross", to_json(c.cross)},
          {"cross_lanes", to_json(c.cross_lanes)},
          {"morphology", to_json(c.morphology)}, {"legs", legs}};
}

std::string report_html(const Comparison& c, const ExperimentData& data, const std::string& html_template) {
  const std::string json = script_safe(report_data(c, data).dump());
  std::ostringstream runs;
  std::vector<std::string> dirs;
  for (const auto& r : data.repeats)
    if (std::find(dirs.begin(), dirs.end(), r.run_dir.string()) == dirs.end()) dirs.push_back(r.run_dir.string());
  runs << data.repeats.size() << " repeats in " << c.environments.size() << " environment(s) from ";
  for (std::size_t i = 0; i < dirs.size(); ++i) runs << (i ? ", " : "") << "<code>" << esc(dirs[i]) << "</code>";
  std::string page = html_template;
  replace_all(page, "{{VERSION}}", kVersion);
  replace_all(page, "{{RUNS}}", runs.str());
  replace_all(page, "{{FITNESS_TABLE}}", fitness_table_html(c));
  replace_all(page, "{{CROSS_TABLE}}", cross_table_html(c.cross));
  replace_all(page, "{{CROSS_LANES_TABLE}}", c.cross_lanes ? cross_lanes_html(*c.cross_lanes) : "");
  replace_all(page, "{{VOXEL_COUNTS}}", voxel_counts_html(c.morphology));
  auto with_test = [](const std::string& table, const WithinBetweenTest& t) {
    return table + "<p><small>" + esc(within_between_line(t)) + "</small></p>";
  };
  replace_all(page, "{{AGREEMENT}}",
              with_test(averages_html(c.morphology.agreement_avg, c.environments, " %"), c.morphology.agreement_test));
  replace_all(page, "{{JACCARD}}",
              with_test(averages_html(c.morphology.jaccard_avg, c.environments, ""), c.morphology.jaccard_test));
  replace_all(page, "{{REEB}}", with_test(averages_html(c.morphology.reeb_avg, c.environments, ""), c.morphology.reeb_test));
  replace_all(page, "{{RUN_LIST}}", run_list_html(c, data));
  replace_all(page, "{{FIGURES}}", figures_html(report_figures(c)));
  replace_all(page, "{{DATA}}", json);
  return page;
}

void check_report_assets(const fs::path& web_dir) {
  for (const char* name : {"report.html", "run.html"})
    if (!fs::exists(web_dir / name))
      throw InputError((web_dir / name).string(), "",
                       "report template missing (the source tree's web/ folder; set TARSUS_WEB_DIR)");
  for (const auto& [src, name] : kAssets)
    if (!fs::exists(web_dir / src))
      throw InputError((web_dir / src).string(), "",
                       "report asset missing: run `npm ci --prefix web` (scripts/install-deps.sh --test)");
}

int write_report(const Comparison& c, const ExperimentData& data, const fs::path& out_dir, const fs::path& web_dir) {
  // Validate everything before writing anything.
  check_report_assets(web_dir);
  const fs::path tpl = web_dir / "report.html";
  if (fs::exists(out_dir) && !fs::is_directory(out_dir))
    throw InputError("-o", "", "'" + out_dir.string() + "' exists and is not a folder");
  const std::string page = report_html(c, data, read_text_file(tpl.string()));
  std::vector<std::pair<fs::path, std::string>> files;
  files.emplace_back(out_dir / "index.html", page);
  for (const auto& [src, name] : kAssets)
    files.emplace_back(out_dir / "assets" / name, read_text_file((web_dir / src).string()));
  for (const auto& f : report_figures(c)) files.emplace_back(out_dir / "figures" / f.file, f.svg);
  const std::string run_tpl = read_text_file((web_dir / "run.html").string());
  for (std::size_t i = 0; i < data.repeats.size(); ++i) {
    const RepeatData& r = data.repeats[i];
    const std::string stem = leg_stem(r, i);
    if (!c.morphology.meshes[i].empty())
      files.emplace_back(out_dir / "legs" / (stem + ".stl"), mesh_to_stl(c.morphology.meshes[i]));
    files.emplace_back(out_dir / "runs" / (stem + ".html"), run_page_html(c, data, i, run_tpl));
    files.emplace_back(out_dir / "runs" / (stem + ".genome.json"), genome_to_json(r.best.genome) + "\n");
    files.emplace_back(out_dir / "figures" / ("run_" + stem + ".svg"),
                       fitness_svg(repeat_curves(data, i), "Fitness per generation: " + r.label()));
  }
  std::error_code ec;
  for (const char* sub : {"assets", "legs", "figures", "runs"})
    if (!ec) fs::create_directories(out_dir / sub, ec);
  if (ec) throw InputError("-o", "", "cannot create '" + out_dir.string() + "': " + ec.message());
  // index.html last, so a page never points at assets that are not there yet.
  for (std::size_t k = 1; k < files.size(); ++k) write_file_atomic(files[k].first, files[k].second);
  write_file_atomic(files[0].first, files[0].second);
  return static_cast<int>(files.size());
}

}  // namespace tarsus::analysis
