#include "tarsus/analysis/svg_figures.hpp"

#include <gtest/gtest.h>

namespace {

using namespace tarsus::analysis;

// Four generations of a falling curve, mean ± SE over two repeats.
FitnessCurves falling_curve() {
  FitnessCurves c;
  c.env = "gravel";
  c.generation = {0, 1, 2, 3};
  for (double v : {4.0, 2.0, 1.0, 0.8}) {
    tarsus::MeanSe m;
    m.n = 2, m.mean = v, m.sd = 0.1 * v, m.se = 0.07 * v;
    c.best.push_back(m);
    m.mean = 1.5 * v;
    c.mean.push_back(m);
    m.mean = 2 * v;
    c.worst.push_back(m);
  }
  return c;
}

// The plot marks the convergence point only where the curve converged; one still moving
// at its last generation says so, as the text's "3 (still improving)" does.
TEST(SvgFigures, FitnessPlotMarksConvergenceOnlyWhereTheCurveConverged) {
  FitnessCurves c = falling_curve();
  c.convergence_generation = 2;
  const std::string converged = fitness_svg(c, "t");
  EXPECT_NE(converged.find("converged (g 2)"), std::string::npos);
  EXPECT_NE(converged.find("stroke-dasharray"), std::string::npos);
  EXPECT_EQ(converged.find("still improving"), std::string::npos);

  c.convergence_generation = 3;  // the last generation: still moving at the end
  const std::string moving = fitness_svg(c, "t");
  EXPECT_EQ(moving.find("converged"), std::string::npos);
  EXPECT_NE(moving.find("still improving at g 3"), std::string::npos);
  EXPECT_EQ(moving.find("stroke-dasharray"), std::string::npos);
}

}  // namespace
