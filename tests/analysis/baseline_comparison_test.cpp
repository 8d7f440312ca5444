// Evolved best against the stock legs: ratio, counts and the one-sided Mann–Whitney test.
#include <gtest/gtest.h>

#include <limits>

#include "tarsus/analysis/baseline_comparison.hpp"
#include "tarsus/core/error.hpp"

namespace tarsus::analysis {
namespace {

ExperimentData data_with(const std::string& env, const std::vector<double>& bests) {
  ExperimentData d;
  d.environments = {env};
  for (std::size_t r = 0; r < bests.size(); ++r) {
    RepeatData rd;
    rd.env = env;
    rd.repeat = static_cast<int>(r);
    rd.best.record.fitness = bests[r];
    d.repeats.push_back(rd);
  }
  return d;
}

const char* kSoil = R"({"environment": "soil", "material": "", "legs": [
  {"leg": "a", "status": "ok", "fitness": 1.3, "torque_mean_nm": 0.67, "occupancy_percent": 4.7},
  {"leg": "b", "status": "ok", "fitness": 1.8},
  {"leg": "c", "status": "rejected", "fitness": null},
  {"leg": "d", "status": "ok", "fitness": 1.15}]})";

TEST(BaselineComparison, RatioCountsAndOneSidedTest) {
  const BaselineSet set = baseline_set_from_json(kSoil, "soil.json");
  ASSERT_EQ(set.legs.size(), 4u);
  const auto cs = compare_with_baselines(data_with("soil", {0.9, 1.0, 1.2, 0.8}), {set});
  ASSERT_EQ(cs.size(), 1u);
  const BaselineComparison& c = cs[0];
  EXPECT_EQ(c.best_stock_leg, "d");
  EXPECT_DOUBLE_EQ(c.best_stock_fitness, 1.15);
  EXPECT_EQ(c.stock_fitness.size(), 3u);  // the rejected leg is left out
  EXPECT_DOUBLE_EQ(c.evolved_best, 0.8);
  EXPECT_DOUBLE_EQ(c.ratio, 0.8 / 1.15);
  EXPECT_DOUBLE_EQ(c.median_ratio, 0.95 / 1.15);
  EXPECT_EQ(c.repeats_beating_best_stock, 3);
  ASSERT_TRUE(c.tested);
  // x = {0.9, 1.0, 1.2, 0.8}, y = {1.3, 1.8, 1.15}: U1 = 1 (1.2 > 1.15), exact one-sided
  // p = P(U ≤ 1) = 2 / C(7, 3) = 2/35 (SciPy: mannwhitneyu(x, y, alternative='less')).
  EXPECT_DOUBLE_EQ(c.less.u, 1.0);
  EXPECT_NEAR(c.less.p, 2.0 / 35.0, 1e-12);
  EXPECT_NEAR(c.two_sided.p, 4.0 / 35.0, 1e-12);
  EXPECT_NE(baseline_table_text(cs).find("soil"), std::string::npos);
  EXPECT_NE(baseline_table_html(cs).find("<td>d</td>"), std::string::npos);
  EXPECT_EQ(to_json(c).at("mann_whitney").at("p_less").get<double>(), c.less.p);
}

// Gravel's stride is one chaotic sample and the evolved legs were selected on theirs: the
// comparison says what the two sides are (one stride each, or the stock legs' lane mean).
TEST(BaselineComparison, GravelSaysWhichStridesAreCompared) {
  const auto soil = compare_with_baselines(data_with("soil", {0.9}), {baseline_set_from_json(kSoil, "s.json")});
  EXPECT_TRUE(soil[0].note.empty());
  EXPECT_TRUE(to_json(soil[0]).at("note").is_null());
  EXPECT_EQ(baseline_table_text(soil).find("note:"), std::string::npos);

  const std::string legs = R"("legs": [{"leg": "a", "status": "ok", "fitness": 2.3}])";
  const BaselineSet one = baseline_set_from_json(R"({"environment": "gravel", )" + legs + "}", "g.json");
  EXPECT_EQ(one.lanes, 1);
  const auto c1 = compare_with_baselines(data_with("gravel", {0.6, 0.9}), {one});
  EXPECT_NE(c1[0].note.find("one stride on the same path, on which they were not selected"), std::string::npos)
      << c1[0].note;
  EXPECT_NE(baseline_table_text(c1).find("  note: gravel: the evolved legs' fitness is the stride they were "
                                         "selected on"),
            std::string::npos) << baseline_table_text(c1);
  EXPECT_NE(baseline_table_html(c1).find("<p class=\"note\">gravel: "), std::string::npos);

  const BaselineSet five =
      baseline_set_from_json(R"({"environment": "gravel", "lanes": 5, )" + legs + "}", "g5.json");
  const auto c5 = compare_with_baselines(data_with("gravel", {0.6, 0.9}), {five});
  EXPECT_EQ(c5[0].stock_lanes, 5);
  EXPECT_EQ(to_json(c5[0]).at("stock_lanes").get<int>(), 5);
  EXPECT_NE(c5[0].note.find("the stock legs' the mean of 5 lanes"), std::string::npos) << c5[0].note;
  EXPECT_THROW(baseline_set_from_json(R"({"environment": "gravel", "lanes": 0, )" + legs + "}", "g0.json"),
               InputError);
}

// With the cross table on the stock file's lanes, the evolved side is that table's diagonal:
// both sides the mean of the same lanes, none of them a stride a leg was selected on.
TEST(BaselineComparison, GravelOnTheStockFilesLanesUsesTheLanesTablesDiagonal) {
  const double inf = std::numeric_limits<double>::infinity();
  CrossTable t;
  t.environments = {"soil", "gravel"};
  t.lanes = {1, 4};
  t.cells.assign(2, std::vector<CrossCell>(2));
  t.cells[1][1].fitness = {0.7, inf, 1.0};  // gravel's legs on 4 lanes (one rejected there)
  t.cells[0][0].fitness = {0.2, 0.3, 0.4};
  ExperimentData d = data_with("gravel", {0.6, 0.9, 0.95});
  const std::string legs = R"("legs": [{"leg": "a", "status": "ok", "fitness": 2.3},
                                       {"leg": "b", "status": "ok", "fitness": 0.8}])";
  const BaselineSet four = baseline_set_from_json(R"({"environment": "gravel", "lanes": 4, )" + legs + "}", "g4.json");

  const auto c = compare_with_baselines(d, {four}, t);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].evolved_lanes, 4);
  EXPECT_EQ(c[0].repeat_best, (std::vector<double>{0.7, 1.0}));  // the lanes, not the stored 0.6, 0.9, 0.95
  EXPECT_DOUBLE_EQ(c[0].evolved_best, 0.7);
  EXPECT_EQ(c[0].repeats_beating_best_stock, 1);  // 0.7 < 0.8
  EXPECT_NE(c[0].note.find("both sides the mean of the same 4 lanes"), std::string::npos) << c[0].note;
  EXPECT_EQ(to_json(c[0]).at("evolved_lanes").get<int>(), 4);

  // Another lane count, or no lanes table: the stored fitness, and the note says so.
  const BaselineSet five = baseline_set_from_json(R"({"environment": "gravel", "lanes": 5, )" + legs + "}", "g5.json");
  for (const auto& other : {compare_with_baselines(d, {five}, t), compare_with_baselines(d, {four})}) {
    EXPECT_EQ(other[0].evolved_lanes, 1);
    EXPECT_EQ(other[0].repeat_best, (std::vector<double>{0.6, 0.9, 0.95}));
    EXPECT_NE(other[0].note.find("the stride they were selected on"), std::string::npos) << other[0].note;
  }
  // An odd lane count includes offset 0, the stride evolution selected on: the note says so.
  CrossTable t5 = t;
  t5.lanes = {1, 5};
  const auto odd = compare_with_baselines(d, {five}, t5);
  EXPECT_EQ(odd[0].evolved_lanes, 5);
  EXPECT_NE(odd[0].note.find("one of them (offset 0) the stride the evolved legs were selected on"),
            std::string::npos) << odd[0].note;
  EXPECT_EQ(c[0].note.find("offset 0"), std::string::npos) << c[0].note;
  // An environment without lanes keeps its stored fitness whatever the table holds.
  ExperimentData s = data_with("soil", {0.9});
  const auto soil = compare_with_baselines(s, {baseline_set_from_json(kSoil, "s.json")}, t);
  EXPECT_EQ(soil[0].evolved_lanes, 1);
  EXPECT_EQ(soil[0].repeat_best, (std::vector<double>{0.9}));
}

TEST(BaselineComparison, BadFilesAndUnknownEnvironmentsAreInputErrors) {
  EXPECT_THROW(baseline_set_from_json("{}", "x.json"), InputError);
  EXPECT_THROW(baseline_set_from_json(R"({"environment":"soil","legs":[{"leg":"a","status":"ok"}]})", "x.json"),
               InputError);
  const BaselineSet gravel = baseline_set_from_json(R"({"environment":"gravel","legs":[]})", "g.json");
  EXPECT_THROW(compare_with_baselines(data_with("soil", {1.0}), {gravel}), InputError);
  // An environment without a baseline file is simply not compared.
  EXPECT_TRUE(compare_with_baselines(data_with("soil", {1.0}), {}).empty());
}

}  // namespace
}  // namespace tarsus::analysis
