#include "tarsus/analysis/compare.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "test_runs.hpp"
#include "tarsus/analysis/json_util.hpp"
#include "tarsus/core/error.hpp"
#include "tarsus/run/sqlite.hpp"

namespace {

namespace fs = std::filesystem;
using namespace tarsus::analysis;

TEST(Compare, SaysWhichRepeatsAreUnfinished) {
  const fs::path dir = fs::temp_directory_path() / "tarsus_analysis_compare_unfinished";
  toy::write_toy_run(dir, {"a"}, 2, 2);
  {
    // Repeat 1 as a run still going: started for 5 generations, 2 stored, not done.
    tarsus::run::ExperimentStore store((dir / "experiment.sqlite").string(), false);
    store.db().exec("UPDATE runs SET generations_target = 5, status = 'running' WHERE repeat = 1");
  }
  const auto curves = fitness_curves(load_experiment({dir.string()}));
  ASSERT_EQ(curves.size(), 1u);
  ASSERT_EQ(curves[0].unfinished.size(), 1u);
  EXPECT_EQ(curves[0].unfinished[0].label, "a r1");
  EXPECT_EQ(curves[0].unfinished[0].generation, 2);
  EXPECT_EQ(curves[0].unfinished[0].of, 5);
  const auto j = to_json(curves[0]);
  EXPECT_EQ(j["unfinished"][0]["of"], 5);
  Comparison c;
  c.curves = curves;
  EXPECT_NE(to_text(c).find("(a: 1 unfinished, their last stored generation taken as final: a r1 at 2/5)"),
            std::string::npos)
      << to_text(c);
  // A finished experiment says nothing of the kind.
  toy::write_toy_run(dir, {"a"}, 2, 2);
  const auto done = fitness_curves(load_experiment({dir.string()}));
  EXPECT_TRUE(done[0].unfinished.empty());
  c.curves = done;
  EXPECT_EQ(to_text(c).find("unfinished"), std::string::npos);
}

// A curve that moved by more than the tolerance into its last generation has not
// converged: its convergence generation is the last one, and the label says so.
TEST(Compare, ACurveStillMovingAtTheEndIsMarkedStillImproving) {
  FitnessCurves c;
  c.env = "gravel";
  c.generation = {0, 1, 2, 3};
  c.convergence_generation = 3;
  EXPECT_TRUE(still_improving(c));
  EXPECT_EQ(convergence_label(c), "3 (still improving)");
  c.convergence_generation = 2;
  EXPECT_FALSE(still_improving(c));
  EXPECT_EQ(convergence_label(c), "2");
  c.generation = {0};  // one generation: nothing to converge from
  c.convergence_generation = 0;
  EXPECT_FALSE(still_improving(c));
  // From a real series: the curve's last step is 20 %, the one before 0.5 %.
  const std::vector<double> series = {3.0, 1.0, 0.995, 0.8};
  c.generation = {0, 1, 2, 3};
  c.convergence_generation = c.generation[convergence_index(series)];
  EXPECT_TRUE(still_improving(c));
}

// The 1 % rule reads a curve whose last step is flat as converged, however fast it fell
// before (the workstation study's soil: "converged at 14" while the best fell 2.5 % a
// generation over generations 10–15). The recent change says how fast it still moved.
TEST(Compare, RecentChangeSaysHowFastTheBestWasStillFalling) {
  FitnessCurves c;
  c.env = "soil";
  const std::vector<double> series = {2.0, 1.0, 0.8, 0.65, 0.55, 0.5, 0.5};
  for (std::size_t g = 0; g < series.size(); ++g) {
    c.generation.push_back(static_cast<int>(g));
    MeanSe m;
    m.n = 5;
    m.mean = series[g];
    c.best.push_back(m);
    c.mean.push_back(m);
    c.worst.push_back(m);
  }
  c.convergence_generation = c.generation[convergence_index(series)];
  EXPECT_EQ(c.convergence_generation, 5);  // within 1 % of the final value from generation 5 on
  EXPECT_FALSE(still_improving(c));
  // Over generations 1–6 it halved: 0.5^(1/5) − 1 = −12.94 % a generation.
  EXPECT_NEAR(recent_best_change(c), std::pow(0.5, 0.2) - 1.0, 1e-12);
  EXPECT_EQ(recent_best_change_label(c), "-12.9 %/gen");
  EXPECT_NEAR(recent_best_change(c, 1), 0.0, 1e-15);  // the flat last step alone
  EXPECT_EQ(recent_best_change_label(c, 1), "+0.0 %/gen");
  EXPECT_NEAR(recent_best_change(c, 6), std::pow(0.25, 1.0 / 6.0) - 1.0, 1e-12);
  // Too short a curve, or a window that is not one: not a number, said as "n/a".
  EXPECT_TRUE(std::isnan(recent_best_change(c, 7)));
  EXPECT_TRUE(std::isnan(recent_best_change(c, 0)));
  EXPECT_EQ(recent_best_change_label(c, 7), "n/a");
  // A mean best that is not a positive finite number at either end (all rejected: inf).
  c.best[1].mean = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(std::isnan(recent_best_change(c)));
  c.best[1].mean = 1.0;
  // The text table and the JSON carry it beside the convergence generation.
  Comparison cmp;
  cmp.curves = {c};
  const std::string text = to_text(cmp);
  EXPECT_NE(text.find("mean best, last 5 gens"), std::string::npos) << text;
  EXPECT_NE(text.find("-12.9 %/gen"), std::string::npos) << text;
  const auto j = to_json(c);
  EXPECT_NEAR(j["recent_best_change_per_generation"].get<double>(), std::pow(0.5, 0.2) - 1.0, 1e-12);
  EXPECT_EQ(j["recent_window"], kRecentWindow);
  c.best.resize(3);
  c.mean.resize(3);
  c.worst.resize(3);
  c.generation.resize(3);
  EXPECT_TRUE(to_json(c)["recent_best_change_per_generation"].is_null());
}

TEST(Compare, CurvesConvergenceAndTests) {
  const fs::path dir = fs::temp_directory_path() / "tarsus_analysis_compare";
  toy::write_toy_run(dir, {"a", "b"}, 4, 5);
  const ExperimentData data = load_experiment({dir.string()});
  const auto curves = fitness_curves(data);
  ASSERT_EQ(curves.size(), 2u);
  for (const auto& c : curves) {
    ASSERT_EQ(c.generation.size(), 6u);
    for (std::size_t g = 0; g < c.generation.size(); ++g) {
      EXPECT_EQ(c.best[g].n, 4);
      EXPECT_LE(c.best[g].mean, c.mean[g].mean);
      EXPECT_LE(c.mean[g].mean, c.worst[g].mean);
      if (g > 0) {
        EXPECT_LE(c.best[g].mean, c.best[g - 1].mean);  // (μ+λ) never loses the best
      }
    }
    std::vector<double> mb;
    for (const auto& b : c.best) mb.push_back(b.mean);
    EXPECT_EQ(c.convergence_generation, c.generation[convergence_index(mb)]);
    EXPECT_EQ(c.repeat_convergence.size(), 4u);
    EXPECT_EQ(still_improving(c), c.convergence_generation == c.generation.back());
  }
  const auto tests = final_fitness_tests(data);
  ASSERT_EQ(tests.size(), 3u);  // best, mean, worst for the one pair (a, b)
  EXPECT_EQ(tests[0].metric, "best");
  // a's final best (voxel counts, ~hundreds) vs b's (10000 − counts): fully separated.
  EXPECT_LT(tests[0].result.p, 0.05);

  int calls = 0;
  ObjectiveLookup lookup = [&calls](const std::string& env, const std::string&, const std::string&) {
    return tarsus::run::ObjectiveFactory([&calls, env] { return std::make_unique<toy::ToyObjective>(env, &calls); });
  };
  const Comparison c = compare(data, lookup, 1);
  const auto j = to_json(c);
  EXPECT_EQ(j["fitness"].size(), 2u);
  EXPECT_EQ(j["fitness"][0]["still_improving"], still_improving(c.curves[0]));
  EXPECT_EQ(j["final_fitness_tests"].size(), 3u);
  EXPECT_EQ(j["cross"]["cells"].size(), 4u);
  EXPECT_TRUE(j["morphology"].contains("reeb"));
  const std::string text = to_text(c);
  EXPECT_NE(text.find("converged"), std::string::npos);
  EXPECT_NE(text.find("Cross-evaluation"), std::string::npos);
  // Claim 1's start and end: generation 0's mean best beside the final one, and their ratio.
  const auto& a = curves[0];
  const std::string line = start_to_final_line(a);
  EXPECT_EQ(line.rfind(a.env + "  generation 0 → final: best " + format_mean_se(a.best[0].mean, a.best[0].se) +
                           " → " + format_mean_se(a.final_best.mean, a.final_best.se),
                       0),
            0u)
      << line;
  char ratio[32];
  std::snprintf(ratio, sizeof ratio, "(×%.3g)", a.final_best.mean / a.best[0].mean);
  EXPECT_NE(line.find(ratio), std::string::npos) << line;
  EXPECT_NE(text.find("  " + start_to_final_line(a, 12) + "\n"), std::string::npos) << text;
  EXPECT_EQ(start_to_final_line(a, 12).rfind(a.env + std::string(12 - a.env.size(), ' ') + "  generation 0", 0), 0u);
  EXPECT_DOUBLE_EQ(j["fitness"][0]["start"]["best"]["mean"].get<double>(), a.best[0].mean);
  EXPECT_EQ(j["fitness"][0]["start"]["generation"], 0);
  EXPECT_TRUE(start_to_final_line(FitnessCurves{}).empty());
}

// --lanes N: the as-evolved table and, when an environment has lanes (gravel), the
// table again on N lanes; without such an environment no second table; a bad N is refused
// before anything is evaluated.
TEST(Compare, LanesAddTheLanesTableWhenAnEnvironmentHasLanes) {
  const fs::path dir = fs::temp_directory_path() / "tarsus_analysis_compare_lanes";
  toy::write_toy_run(dir, {"a", "gravel"}, 3);
  int calls = 0;
  ObjectiveLookup lookup = [&calls](const std::string& env, const std::string& config, const std::string&) {
    const bool lanes = config.find("lanes = 4") != std::string::npos;
    return tarsus::run::ObjectiveFactory(
        [&calls, env, lanes] { return std::make_unique<toy::ToyObjective>(lanes ? "a" : env, &calls); });
  };
  const ExperimentData data = load_experiment({dir.string()});
  EXPECT_THROW(compare(data, lookup, 1, {}, 99), tarsus::InputError);
  EXPECT_EQ(calls, 0);
  const Comparison c = compare(data, lookup, 1, {}, 4);
  EXPECT_EQ(c.cross.lanes, (std::vector<int>{1, 1}));
  ASSERT_TRUE(c.cross_lanes.has_value());
  EXPECT_EQ(c.cross_lanes->lanes, (std::vector<int>{4, 1}));
  EXPECT_NE(c.cross_lanes->cells[0][0].fitness, c.cross.cells[0][0].fitness);  // re-evaluated
  const auto j = to_json(c);
  EXPECT_EQ(j["cross_lanes"]["lanes"]["gravel"], 4);
  const std::string text = to_text(c);
  const auto first = text.find("Cross-evaluation");
  ASSERT_NE(first, std::string::npos);
  EXPECT_NE(text.find("Cross-evaluation", first + 1), std::string::npos) << text;
  EXPECT_NE(text.find("the mean of 4 lanes"), std::string::npos) << text;
  EXPECT_NE(text.find("\nThe same on 4 held-out lanes (gravel; no leg was selected on them):\nCross-evaluation"),
            std::string::npos)
      << text;
  // Without lanes, and in an experiment without an environment that has lanes: one table.
  EXPECT_TRUE(to_json(compare(data, lookup, 1))["cross_lanes"].is_null());
  const fs::path plain = fs::temp_directory_path() / "tarsus_analysis_compare_lanes_plain";
  toy::write_toy_run(plain, {"a", "b"}, 2);
  EXPECT_FALSE(compare(load_experiment({plain.string()}), lookup, 1, {}, 4).cross_lanes.has_value());
}

// --finished: while runs still go on, both cross tables evaluate only the finished runs'
// legs and name the others; the fitness curves still read every run. The full comparison
// later evaluates only the legs that were left out.
TEST(Compare, FinishedEvaluatesOnlyTheFinishedRunsLegsInBothCrossTables) {
  const fs::path dir = fs::temp_directory_path() / "tarsus_analysis_compare_finished";
  toy::write_toy_run(dir, {"a", "gravel"}, 3);
  {
    tarsus::run::Database db((dir / "experiment.sqlite").string(), false);
    db.exec("UPDATE runs SET status = 'running' WHERE env = 'gravel' AND repeat = 2");
  }
  int calls = 0;
  ObjectiveLookup lookup = [&calls](const std::string& env, const std::string&, const std::string&) {
    return tarsus::run::ObjectiveFactory([&calls, env] { return std::make_unique<toy::ToyObjective>(env, &calls); });
  };
  const ExperimentData data = load_experiment({dir.string()});
  const Comparison part = compare(data, lookup, 1, {}, 4, {}, CrossLegs::kFinishedRuns);
  // As evolved: a's 3 legs in gravel, gravel's 2 finished legs in a; on 4 lanes the
  // gravel column again, diagonal included (3 + 2), and a's column from the cache.
  EXPECT_EQ(calls, 5 + 5);
  ASSERT_TRUE(part.cross_lanes.has_value());
  for (const CrossTable* t : {&part.cross, &*part.cross_lanes}) {
    ASSERT_EQ(t->left_out.size(), 1u);
    EXPECT_EQ(t->left_out[0].rfind("gravel r2 at ", 0), 0u) << t->left_out[0];
    ASSERT_EQ(t->environments[0], "gravel");
    EXPECT_EQ(t->cells[0][0].fitness.size(), 2u);  // gravel's row: its finished repeats
    EXPECT_EQ(t->cells[0][1].fitness.size(), 2u);
    EXPECT_EQ(t->cells[1][0].fitness.size(), 3u);
  }
  EXPECT_EQ(part.curves[0].final_best.n, 3);  // the curves: every run, r2 as unfinished
  EXPECT_NE(to_text(part).find("left out, unfinished: gravel r2 at "), std::string::npos) << to_text(part);

  const Comparison full = compare(data, lookup, 1, {}, 4);
  EXPECT_EQ(calls, 10 + 1 + 1);  // gravel r2 in a, as evolved and on lanes
  EXPECT_TRUE(full.cross.left_out.empty());
  EXPECT_EQ(full.cross_lanes->cells[0][0].fitness.size(), 3u);
}

}  // namespace
