#pragma once
// One page per repeat of the report (DIR/runs/<stem>.html, from the template
// web/run.html): the repeat's fitness progression (uPlot, and figures/run_<stem>.svg), its
// best leg in the three.js viewer, its numbers (seed, generations, best fitness, torque,
// voxels), the evaluated / rejected counts with the rejections by kind, and the run's
// config.toml. It uses the index page's assets (../assets/) and report.js, with its own
// embedded data block.
#include <cstddef>
#include <string>

#include "tarsus/analysis/compare.hpp"
#include "tarsus/analysis/experiment_data.hpp"

namespace tarsus::analysis {

// The fitness curves of repeat i alone (n = 1 per generation, so no SE).
FitnessCurves repeat_curves(const ExperimentData& data, std::size_t i);

// The page of repeat i from the template text.
std::string run_page_html(const Comparison& c, const ExperimentData& data, std::size_t i,
                          const std::string& html_template);

}  // namespace tarsus::analysis
