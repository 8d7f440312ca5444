#pragma once
// `tarsus report`: a self-contained HTML page (docs/report.md). DIR/index.html holds the
// tables as static HTML and all data as one embedded JSON block
// (<script type="application/json" id="tarsus-data">); DIR/assets/ holds three.js (r147,
// the last release with classic non-module builds, so the page works from file:// without
// a server), its OrbitControls, uPlot and the page's own report.js / report.css, copied
// from web/ and web/node_modules; DIR/legs/ the best leg of every repeat as STL
// (millimetres); DIR/figures/ the figures as SVG; DIR/runs/ a page per repeat. No
// network is needed to view it.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tarsus/analysis/compare.hpp"
#include "tarsus/analysis/experiment_data.hpp"

namespace tarsus::analysis {

// $TARSUS_WEB_DIR if set, else the source tree's web/ (compiled in).
std::filesystem::path default_web_dir();

// File stem of repeat i's leg and run page: "soil_r0" (+ "_<i>" when several directories).
std::string leg_stem(const RepeatData& r, std::size_t i);

// Repeat i's best leg for the viewer: label, fitness, voxels, mesh in mm; `prefix` is put
// before its "legs/…stl" file and "runs/…html" page (".." from a run page).
nlohmann::json leg_json(const Comparison& c, const ExperimentData& data, std::size_t i, const std::string& prefix = "");

// The data embedded in the page (curves, cross table, morphology, meshes in mm).
nlohmann::json report_data(const Comparison& c, const ExperimentData& data);

// The page itself from the template web/report.html.
std::string report_html(const Comparison& c, const ExperimentData& data, const std::string& html_template);

// Throws InputError naming the first missing template or asset and how to install it.
void check_report_assets(const std::filesystem::path& web_dir);

// Checks that every asset exists (InputError naming the missing file and how to install it)
// before writing anything, then writes DIR/index.html, DIR/assets/*, DIR/legs/*.stl,
// DIR/figures/*.svg (svg_figures.hpp), DIR/runs/<stem>.html + .genome.json (run_page.hpp),
// each file atomically. Returns the number of files written.
int write_report(const Comparison& c, const ExperimentData& data, const std::filesystem::path& out_dir,
                 const std::filesystem::path& web_dir);

}  // namespace tarsus::analysis
