#include "tarsus/analysis/run_page.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "tarsus/analysis/html_util.hpp"
#include "tarsus/analysis/json_util.hpp"
#include "tarsus/analysis/report.hpp"
#include "tarsus/core/version.hpp"

namespace tarsus::analysis {

namespace {

std::string fmt(double v, const char* f = "%.4g") {
  if (!std::isfinite(v)) return "–";
  char b[48];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string summary_html(const RepeatData& r, const std::string& stem, bool has_mesh) {
  const EvaluationRecord& b = r.best.record;
  std::ostringstream s;
  s << "<table class=\"grid kv\"><tbody>"
    << "<tr><th>environment</th><td>" << html_escape(r.env) << "</td></tr>"
    << "<tr><th>repeat</th><td>" << r.repeat << "</td></tr>"
    << "<tr><th>run directory</th><td><code>" << html_escape(r.run_dir.string())
    << "</code></td></tr>"
    << "<tr><th>seed</th><td>" << r.seed << "</td></tr>"
    << "<tr><th>generations stored</th><td>" << r.stats.size() << " (last " << r.last_generation
    << ")</td></tr>"
    << "<tr><th>best fitness</th><td>" << fmt(b.fitness) << "</td></tr>"
    << "<tr><th>mean torque τ̄</th><td>" << fmt(b.torque_mean_nm) << " N·m (environment alone "
    << fmt(b.env_torque_mean_nm) << " N·m)</td></tr>"
    << "<tr><th>occupied voxels</th><td>" << b.voxel_count
    << " (δ = " << fmt(b.occupancy_percent, "%.2f") << " %)</td></tr>"
    << "<tr><th>best leg</th><td>birth " << r.best.birth << ", generation " << r.best.generation
    << ", " << r.best.genome.splines.size() << " splines · <a href=\"" << stem
    << ".genome.json\">genome JSON</a>"
    << (has_mesh ? " · <a href=\"../legs/" + stem + ".stl\">STL</a>" : "") << "</td></tr>"
    << "</tbody></table>";
  return s.str();
}

std::string rejections_html(const RepeatData& r) {
  std::ostringstream s;
  s << "<p>" << r.evaluated << " individuals evaluated, " << r.evaluated - r.rejected << " valid, "
    << r.rejected << " rejected ("
    << fmt(r.evaluated ? 100.0 * r.rejected / r.evaluated : 0.0, "%.1f") << " %).</p>";
  if (!r.rejections.empty()) {
    s << "<table class=\"grid\"><thead><tr><th>reject kind</th><th>count</th><th>% of "
         "evaluated</th></tr></thead><tbody>";
    for (const auto& [kind, n] : r.rejections)
      s << "<tr><td>" << html_escape(kind) << "</td><td>" << n << "</td><td>"
        << fmt(100.0 * n / r.evaluated, "%.1f") << "</td></tr>";
    s << "</tbody></table>";
  }
  return s.str();
}

std::string generations_html(const RepeatData& r) {
  std::ostringstream s;
  s << "<table "
       "class=\"grid\"><thead><tr><th>generation</th><th>best</th><th>mean</th><th>worst</th>"
       "<th>valid</th><th>rejected</th></tr></thead><tbody>";
  for (const auto& g : r.stats)
    s << "<tr><td>" << g.generation << "</td><td>" << fmt(g.best) << "</td><td>" << fmt(g.mean)
      << "</td><td>" << fmt(g.worst) << "</td><td>" << g.n_valid << "</td><td>" << g.n_rejected
      << "</td></tr>";
  s << "</tbody></table>";
  return s.str();
}

}  // namespace

FitnessCurves repeat_curves(const ExperimentData& data, std::size_t i) {
  ExperimentData one;
  one.repeats = {data.repeats[i]};
  one.environments = {data.repeats[i].env};
  return fitness_curves(one).front();
}

std::string run_page_html(const Comparison& c, const ExperimentData& data, std::size_t i,
                          const std::string& html_template) {
  const RepeatData& r = data.repeats[i];
  const std::string stem = leg_stem(r, i);
  const nlohmann::json page_data = {
      {"tarsus_version", kVersion},
      {"environments", c.environments},
      {"fitness", nlohmann::json::array({to_json(repeat_curves(data, i))})},
      {"legs", nlohmann::json::array({leg_json(c, data, i, "../")})}};
  std::string page = html_template;
  replace_all(page, "{{VERSION}}", kVersion);
  replace_all(page, "{{TITLE}}", html_escape(r.label()));
  replace_all(page, "{{STEM}}", stem);
  replace_all(page, "{{SUMMARY}}", summary_html(r, stem, !c.morphology.meshes[i].empty()));
  replace_all(page, "{{REJECTIONS}}", rejections_html(r));
  replace_all(page, "{{GENERATIONS}}", generations_html(r));
  replace_all(page, "{{CONFIG}}", html_escape(r.config_toml));
  replace_all(page, "{{DATA}}", script_safe(page_data.dump()));
  return page;
}

}  // namespace tarsus::analysis
