// Cross-evaluation on a run directory written with the real store, two toy environments.
#include "tarsus/analysis/cross_evaluation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_runs.hpp"
#include "tarsus/core/error.hpp"
#include "tarsus/run/run_config.hpp"
#include "tarsus/run/sqlite.hpp"

namespace {

namespace fs = std::filesystem;
using namespace tarsus::analysis;

struct Fixture : ::testing::Test {
  // One directory per test: ctest runs the fixture's tests in parallel processes, and with
  // one shared directory one test's SetUp rewrote the store another was reading (a flake).
  fs::path dir = fs::temp_directory_path() /
                 (std::string("tarsus_analysis_cross_") +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
  int calls = 0;
  ObjectiveLookup lookup = [this](const std::string& env, const std::string&, const std::string&) {
    return tarsus::run::ObjectiveFactory([this, env] { return std::make_unique<toy::ToyObjective>(env, &calls); });
  };
  void SetUp() override { toy::write_toy_run(dir, {"a", "b"}, 4); }
};

TEST_F(Fixture, TableValuesTestsAndCache) {
  const ExperimentData data = load_experiment({dir.string()});
  ASSERT_EQ(data.environments, (std::vector<std::string>{"a", "b"}));
  ASSERT_EQ(data.repeats.size(), 8u);
  const CrossTable t = cross_evaluate(data, lookup, 1);
  EXPECT_EQ(t.evaluated, 8);  // off-diagonal only: 4 legs × 1 other environment × 2
  EXPECT_EQ(t.cached, 0);
  EXPECT_EQ(calls, 8);
  for (std::size_t o = 0; o < 2; ++o)
    for (std::size_t e = 0; e < 2; ++e) {
      const CrossCell& c = t.cells[o][e];
      const auto idx = data.of_env(c.origin);
      ASSERT_EQ(c.fitness.size(), idx.size());
      for (std::size_t k = 0; k < idx.size(); ++k) {
        const auto rec = toy::toy_record(c.target, data.repeats[idx[k]].best.genome);
        if (rec.ok()) {
          EXPECT_DOUBLE_EQ(c.fitness[k], rec.fitness);
        } else {
          EXPECT_TRUE(std::isinf(c.fitness[k]));
        }
      }
      EXPECT_EQ(c.diagonal, o == e);
      EXPECT_EQ(c.vs_diagonal.has_value(), o != e);
    }
  // Column "a": legs evolved for a (few voxels) beat b's legs (many voxels).
  const CrossCell& ba = t.cells[1][0];
  EXPECT_LT(t.cells[0][0].stats.mean, ba.stats.mean);
  const auto direct = tarsus::mann_whitney_u(t.cells[0][0].fitness, ba.fitness);
  EXPECT_DOUBLE_EQ(ba.vs_diagonal->p, direct.p);
  EXPECT_LT(ba.vs_diagonal_less->p, 0.05);

  // Second call: everything from the cache in the store, same table.
  const CrossTable again = cross_evaluate(load_experiment({dir.string()}), lookup, 2);
  EXPECT_EQ(again.evaluated, 0);
  EXPECT_EQ(again.cached, 8);
  EXPECT_EQ(calls, 8);
  EXPECT_EQ(to_json(again)["cells"], to_json(t)["cells"]);
  tarsus::run::Database db((dir / "experiment.sqlite").string(), false);
  auto s = db.prepare("SELECT COUNT(*) FROM cross_evaluations");
  ASSERT_TRUE(s.step());
  EXPECT_EQ(s.column_int(0), 8);
  // Text output names both environments.
  const std::string text = to_text(t);
  EXPECT_NE(text.find("origin"), std::string::npos);
  EXPECT_NE(text.find("p="), std::string::npos);
}

// Each evaluation is stored, and its progress line printed, as soon as it finishes, not
// when its environment's batch is done: a stopped cross-evaluation keeps every finished
// one, and a rerun evaluates only the rest. A line per environment, then one per leg.
TEST_F(Fixture, EachEvaluationIsStoredAsItFinishesWithAProgressLine) {
  const ExperimentData data = load_experiment({dir.string()});
  std::vector<std::string> lines;
  std::vector<long long> stored;
  std::vector<int> calls_then;
  tarsus::run::Database db((dir / "experiment.sqlite").string(), tarsus::run::Database::ReadOnly{});
  const CrossTable t = cross_evaluate(data, lookup, 1, 0, [&](const std::string& line) {
    lines.push_back(line);
    if (line.find(" to evaluate in ") != std::string::npos) return;
    auto s = db.prepare("SELECT COUNT(*) FROM cross_evaluations");
    stored.push_back(s.step() ? s.column_int(0) : -1);
    calls_then.push_back(calls);
  });
  ASSERT_EQ(t.evaluated, 8);
  ASSERT_EQ(lines.size(), 2u + 8u);
  EXPECT_EQ(lines[0], "cross: 4 legs to evaluate in a") << lines[0];
  EXPECT_EQ(lines[5], "cross: 4 legs to evaluate in b") << lines[5];
  EXPECT_EQ(stored, (std::vector<long long>{1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(calls_then, (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8}));  // one thread: in turn
  EXPECT_NE(lines[1].find("cross: b r"), std::string::npos) << lines[1];  // b's legs in a
  EXPECT_NE(lines[1].find(" in a: "), std::string::npos) << lines[1];
  EXPECT_NE(lines[4].find("[4/4, "), std::string::npos) << lines[4];
  // A rerun finds them all: no evaluation, no line.
  lines.clear();
  EXPECT_EQ(cross_evaluate(load_experiment({dir.string()}), lookup, 1, 0,
                           [&](const std::string& l) { lines.push_back(l); }).cached, 8);
  EXPECT_TRUE(lines.empty());
}

// Stopped after its third evaluation (the callback throws, as a kill would end it), the
// cross-evaluation has stored those three; the rerun evaluates the other five.
TEST_F(Fixture, AStoppedCrossEvaluationKeepsItsFinishedEvaluations) {
  int legs = 0;
  EXPECT_THROW(cross_evaluate(load_experiment({dir.string()}), lookup, 1, 0,
                              [&](const std::string& line) {
                                if (line.find(" to evaluate in ") == std::string::npos && ++legs == 3)
                                  throw std::runtime_error("stopped");
                              }),
               std::runtime_error);
  {
    tarsus::run::Database db((dir / "experiment.sqlite").string(), tarsus::run::Database::ReadOnly{});
    auto s = db.prepare("SELECT COUNT(*) FROM cross_evaluations");
    ASSERT_TRUE(s.step());
    EXPECT_EQ(s.column_int(0), 3);
  }
  const CrossTable t = cross_evaluate(load_experiment({dir.string()}), lookup, 1);
  EXPECT_EQ(t.cached, 3);
  EXPECT_EQ(t.evaluated, 5);
}

// --finished: while some runs still go on, only the finished runs' legs are evaluated;
// the unfinished ones are left out of every cell (and named), their column keeps its
// configuration, and the full cross-evaluation later evaluates only what was left out.
TEST_F(Fixture, FinishedRunsOnlyLeavesTheUnfinishedOutAndTheFullTableReusesItsCells) {
  {
    tarsus::run::Database db((dir / "experiment.sqlite").string(), false);
    db.exec("UPDATE runs SET status = 'running' WHERE env = 'b' AND repeat >= 2");
  }
  const ExperimentData data = load_experiment({dir.string()});
  const CrossTable part = cross_evaluate(data, lookup, 1, 0, {}, CrossLegs::kFinishedRuns);
  EXPECT_EQ(part.evaluated, 4 + 2);  // a's 4 legs in b, b's 2 finished legs in a
  EXPECT_EQ(calls, 6);
  ASSERT_EQ(part.left_out.size(), 2u);
  EXPECT_EQ(part.left_out[0].rfind("b r2 at ", 0), 0u) << part.left_out[0];
  EXPECT_EQ(part.left_out[1].rfind("b r3 at ", 0), 0u) << part.left_out[1];
  EXPECT_EQ(part.cells[0][0].fitness.size(), 4u);
  EXPECT_EQ(part.cells[0][1].fitness.size(), 4u);
  EXPECT_EQ(part.cells[1][0].fitness.size(), 2u);
  EXPECT_EQ(part.cells[1][1].fitness.size(), 2u);  // b's diagonal: its finished repeats
  EXPECT_TRUE(part.cells[1][0].vs_diagonal.has_value());
  EXPECT_NE(to_text(part).find("left out, unfinished: b r2 at "), std::string::npos) << to_text(part);
  EXPECT_EQ(to_json(part)["left_out"].size(), 2u);

  const CrossTable full = cross_evaluate(data, lookup, 1);
  EXPECT_EQ(full.evaluated, 2);  // b r2 and r3 in a
  EXPECT_EQ(full.cached, 6);
  EXPECT_EQ(calls, 8);
  EXPECT_TRUE(full.left_out.empty());
  EXPECT_EQ(full.cells[1][0].fitness.size(), 4u);
  EXPECT_EQ(to_text(full).find("left out"), std::string::npos);
}

// An environment none of whose runs has finished has an empty row and diagonal, and no
// test in its column; the other columns are measured as usual.
TEST_F(Fixture, FinishedRunsOnlyWithAnEnvironmentNotFinishedAnywhere) {
  {
    tarsus::run::Database db((dir / "experiment.sqlite").string(), false);
    db.exec("UPDATE runs SET status = 'running' WHERE env = 'b'");
  }
  const CrossTable t =
      cross_evaluate(load_experiment({dir.string()}), lookup, 1, 0, {}, CrossLegs::kFinishedRuns);
  EXPECT_EQ(t.evaluated, 4);  // a's legs in b
  EXPECT_EQ(t.left_out.size(), 4u);
  EXPECT_TRUE(t.cells[1][0].fitness.empty());
  EXPECT_TRUE(t.cells[1][1].fitness.empty());
  EXPECT_FALSE(t.cells[0][1].vs_diagonal.has_value());  // b's diagonal is empty
  EXPECT_FALSE(t.cells[1][0].vs_diagonal.has_value());
  EXPECT_EQ(t.cells[0][1].fitness.size(), 4u);
  EXPECT_NE(to_text(t).find("–"), std::string::npos);
}

TEST_F(Fixture, RejectedLegsRankWorst) {
  const ExperimentData data = load_experiment({dir.string()});
  const CrossTable t = cross_evaluate(data, lookup, 1);
  const CrossCell& ab = t.cells[0][1];  // a's legs evaluated in b
  EXPECT_EQ(ab.n_rejected + ab.stats.n, static_cast<int>(ab.fitness.size()));
  const auto j = to_json(t);
  EXPECT_EQ(j["cells"][1]["n_rejected"], ab.n_rejected);
}

// --lanes: in gravel (an environment with lanes) every leg, the diagonal's too, is
// evaluated again under [env] lanes = N; soil keeps its stored diagonal and its own
// configuration. The toy objective scores "gravel with lanes" differently, so the cells
// show which configuration each came from.
TEST(CrossEvaluation, LanesReevaluateTheGravelColumnDiagonalIncluded) {
  const fs::path dir = fs::temp_directory_path() / "tarsus_analysis_cross_lanes";
  toy::write_toy_run(dir, {"a", "gravel"}, 3);
  int calls = 0;
  std::vector<std::string> configs;
  const ObjectiveLookup lookup = [&](const std::string& env, const std::string& config, const std::string&) {
    configs.push_back(env + ": " + config);
    const bool lanes = config.find("lanes = 4") != std::string::npos;
    return tarsus::run::ObjectiveFactory(
        [&calls, env, lanes] { return std::make_unique<toy::ToyObjective>(lanes ? "a" : env, &calls); });
  };
  const ExperimentData data = load_experiment({dir.string()});
  const CrossTable t = cross_evaluate(data, lookup, 1, 4);
  ASSERT_EQ(t.environments, (std::vector<std::string>{"gravel", "a"}));  // the study's order first
  EXPECT_EQ(t.lanes, (std::vector<int>{4, 1}));
  // a's column: gravel's 3 legs; gravel's column: all 6 legs, its own 3 included.
  EXPECT_EQ(t.evaluated, 3 + 6);
  for (const auto& c : configs)
    EXPECT_EQ(c.find("lanes = 4") != std::string::npos, c.rfind("gravel", 0) == 0) << c;
  const auto idx = data.of_env("gravel");
  for (std::size_t k = 0; k < idx.size(); ++k) {
    const auto& g = data.repeats[idx[k]].best.genome;
    EXPECT_DOUBLE_EQ(t.cells[0][0].fitness[k], toy::toy_record("a", g).fitness);  // re-evaluated
  }
  const auto a_idx = data.of_env("a");
  for (std::size_t k = 0; k < a_idx.size(); ++k)
    EXPECT_DOUBLE_EQ(t.cells[1][1].fitness[k], data.repeats[a_idx[k]].best.record.fitness);  // stored
  EXPECT_EQ(to_json(t)["lanes"]["gravel"], 4);
  EXPECT_NE(to_text(t).find("gravel re-evaluated like every cell of its column, the mean of 4 lanes"),
            std::string::npos)
      << to_text(t);
  // Cached under the lanes configuration; the plain table is another cache entry.
  EXPECT_EQ(cross_evaluate(load_experiment({dir.string()}), lookup, 1, 4).cached, 9);
  const CrossTable plain = cross_evaluate(load_experiment({dir.string()}), lookup, 1);
  EXPECT_EQ(plain.lanes, (std::vector<int>{1, 1}));
  EXPECT_EQ(plain.evaluated, 3);  // a's legs in plain gravel; a's column from the cache
  EXPECT_THROW(cross_evaluate(data, lookup, 1, 99), tarsus::InputError);
}

TEST(CrossEvaluation, ConfigWithLanesSetsTheEnvSection) {
  const std::string c = config_with_lanes("[run]\nseed = 3\n[env]\nmaterial = 'x'\n", 4, "t");
  EXPECT_NE(c.find("lanes = 4"), std::string::npos) << c;
  EXPECT_NE(c.find("material = 'x'"), std::string::npos) << c;
  EXPECT_NE(config_with_lanes("[run]\nseed = 3\n", 2, "t").find("[env]"), std::string::npos);
  // A whole run configuration as a run directory holds it reads back the same, with the lanes.
  tarsus::run::RunConfig rc;
  rc.ga.population = 7;
  const std::string full = config_with_lanes(tarsus::run::config_to_toml(rc), 4, "t");
  const tarsus::run::RunConfig back = tarsus::run::config_from_toml(full, "t");
  EXPECT_EQ(back.ga.population, 7);
  EXPECT_NE(back.passthrough_toml.find("lanes = 4"), std::string::npos) << back.passthrough_toml;
  EXPECT_NO_THROW(tarsus::run::validate(back, "t"));
}

TEST(CrossEvaluation, MissingRunDirectory) {
  EXPECT_THROW(load_experiment({"/nonexistent/run"}), tarsus::InputError);
  EXPECT_THROW(load_experiment({}), tarsus::InputError);
}

TEST(CrossEvaluation, Fnv1aKnownValue) {
  EXPECT_EQ(fnv1a_hex(""), "cbf29ce484222325");
  EXPECT_EQ(fnv1a_hex("a"), "af63dc4c8601ec8c");
}

}  // namespace
