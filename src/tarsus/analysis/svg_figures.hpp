#pragma once
// The report's figures as standalone SVG files for papers (written to DIR/figures/ by
// `tarsus report`, no browser needed): plain SVG 1.1, fonts by family name, sizes in px
// (1 px = 1/96 in, so a 480 px figure is 12.7 cm wide), colours as in the HTML page.
//
//   fitness_<env>.svg       best / mean / worst of the survivors per generation, mean over
//                           repeats with ± 1 SE bands (the study's progression plots)
//   fitness_best.svg        the mean best curve (± SE) of every environment in one plot
//   cross_evaluation.svg    one panel per environment evaluated in: mean fitness ± SE of the
//                           best legs of each origin, the diagonal (home) bar outlined
//   voxel_counts.svg        occupied voxels of every best leg, by environment, mean ± SE
//   voxel_agreement.svg,    leg × leg matrices (agreement %, Reeb SIM) as heatmaps
//   reeb_similarity.svg
#include <string>
#include <vector>

#include "tarsus/analysis/compare.hpp"

namespace tarsus::analysis {

struct SvgFigure {
  std::string file;     // "fitness_soil.svg" (file-name safe)
  std::string caption;  // one sentence for the page
  std::string svg;      // the document
};

// Best / mean / worst with ± SE bands (SE missing, n < 2, draws no band).
std::string fitness_svg(const FitnessCurves& c, const std::string& title);

// Every figure of a comparison, in the order listed above.
std::vector<SvgFigure> report_figures(const Comparison& c);

// The colour of an environment (its index in the environment list), as in web/report.js.
std::string env_colour(const std::vector<std::string>& environments, const std::string& env);

}  // namespace tarsus::analysis
