// Progress lines: the ETA comes from the generations' own wall times.
#include "tarsus/run/progress.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace {

using tarsus::run::GenerationReport;
using tarsus::run::ProgressPrinter;

GenerationReport report(int generation, double wall_s) {
  GenerationReport r;
  r.stats.generation = generation;
  r.stats.best = 1.5;
  r.stats.mean = 2.5;
  r.wall_s = wall_s;
  return r;
}

TEST(Progress, EtaIsTheMeanGenerationTimesWhatIsLeft) {
  std::ostringstream out;
  ProgressPrinter p(out, false, "soil r0");
  p(report(0, 10.0), 5);
  EXPECT_NE(out.str().find("soil r0 generation 0/5 best 1.5 mean 2.5"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("eta 50s"), std::string::npos) << out.str();
  p(report(1, 30.0), 5);  // mean 20 s, 4 left
  EXPECT_NE(out.str().find("eta 1m20s"), std::string::npos) << out.str();
}

TEST(Progress, AResumedRunsFirstLineHasAnEta) {
  // A run resumed after generation 3: its first report is generation 4, which took 10 min.
  // (Timing from the first report printed "eta 0s" here.)
  std::ostringstream out;
  ProgressPrinter p(out, false, "gravel r0");
  p(report(4, 600.0), 15);
  EXPECT_NE(out.str().find("generation 4/15"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("eta 1h50m"), std::string::npos) << out.str();
}

TEST(Progress, AResumedGenerationCountsItsTakenBackEvaluationsAtTheRateOfTheOthers) {
  // Resumed inside generation 2 with 5 of its 20 evaluations already stored: the other 15
  // took 15 min, so a generation costs 20 min and 13 are left (the mean generation time
  // said 15 min × 13).
  std::ostringstream out;
  ProgressPrinter p(out, false, "gravel r4");
  GenerationReport r = report(2, 900.0);
  r.evaluations = 20;
  r.resumed_evaluations = 5;
  p(r, 15);
  EXPECT_NE(out.str().find("evaluated 20 cached 0 eta 4h20m"), std::string::npos) << out.str();
  GenerationReport next = report(3, 1500.0);  // 20 more in 25 min: 60 s and 65 s per evaluation
  next.evaluations = 20;
  p(next, 15);  // 2400 s / 35 computed × 20 per generation × 12 left
  EXPECT_NE(out.str().find("eta 4h34m"), std::string::npos) << out.str();
}

TEST(Progress, EveryEvaluationTakenBackGivesNoEta) {
  std::ostringstream out;
  ProgressPrinter p(out, false);
  GenerationReport r = report(5, 2.0);
  r.evaluations = r.resumed_evaluations = 20;
  p(r, 15);
  EXPECT_NE(out.str().find("eta ?"), std::string::npos) << out.str();
}

TEST(Progress, NoTimeYetMeansNoEta) {
  std::ostringstream out;
  ProgressPrinter p(out, false);
  p(report(0, 0.0), 3);
  EXPECT_NE(out.str().find("eta ?"), std::string::npos) << out.str();
}

}  // namespace
