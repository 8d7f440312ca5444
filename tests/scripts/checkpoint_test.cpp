// scripts/checkpoint.sh: an experiment's store saved as per-run SQL text and restored is
// the same store, every table and every value (floating point included), and the restored
// run directory resumes as the original does.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../cli/cli_util_analysis.hpp"

namespace {

using namespace tarsus::cli_test;

const std::string kScript = std::string(TARSUS_SOURCE_DIR) + "/scripts/checkpoint.sh";

bool have_tools() { return run_shell("command -v sqlite3 >/dev/null && command -v xz >/dev/null").exit_code == 0; }

// Rows of `table` in one store and not the other, both ways (EXCEPT compares exactly).
int rows_differing(const fs::path& a, const fs::path& b, const std::string& table) {
  const Result r = run_shell("sqlite3 '" + a.string() + "' \"ATTACH '" + b.string() +
                             "' AS o; SELECT (SELECT count(*) FROM (SELECT * FROM main." + table +
                             " EXCEPT SELECT * FROM o." + table + ")) + (SELECT count(*) FROM (SELECT * FROM o." +
                             table + " EXCEPT SELECT * FROM main." + table + "));\"");
  return r.exit_code == 0 ? std::stoi(r.out) : -1;
}

int row_count(const fs::path& db, const std::string& table) {
  const Result r = run_shell("sqlite3 '" + db.string() + "' 'SELECT count(*) FROM " + table + "'");
  return r.exit_code == 0 ? std::stoi(r.out) : -1;
}

TEST(Checkpoint, SavedAndRestoredStoreIsTheSameAndResumes) {
  if (!have_tools()) GTEST_SKIP() << "sqlite3 or xz missing (scripts/install-deps.sh installs them)";
  const fs::path d = scratch("checkpoint");
  const fs::path f = d / "exp.toml";
  std::ofstream(f) << "[ga]\ngenerations = 3\npopulation = 6\nchildren = 6\n[output]\ndir = \"" +
                          (d / "run").string() +
                          "\"\nlegs = \"none\"\n[experiment]\nrepeats = 2\nenvironments = [\"shape-target\"]\n";
  const Result first = run("experiment '" + f.string() + "' --threads 2 --json");
  ASSERT_EQ(first.exit_code, 0) << first.out;

  // A cross-evaluation cache (as `tarsus cross` leaves one) travels with the checkpoint.
  ASSERT_EQ(run_shell("sqlite3 '" + (d / "run" / "experiment.sqlite").string() +
                      "' \"CREATE TABLE cross_evaluations(env TEXT, repeat INTEGER, birth INTEGER, target_env TEXT, "
                      "target_config_hash TEXT, fitness REAL, PRIMARY KEY(env, repeat, birth, target_env, "
                      "target_config_hash)); INSERT INTO cross_evaluations VALUES('shape-target', 0, 3, 'soil', "
                      "'ab12', 0.123456789012345678);\"")
                .exit_code,
            0);
  const Result save = run_shell("'" + kScript + "' save '" + (d / "run").string() + "' '" + (d / "ck").string() + "' 2>&1");
  ASSERT_EQ(save.exit_code, 0) << save.out;
  EXPECT_TRUE(fs::exists(d / "ck" / "cross.sql.xz"));
  EXPECT_TRUE(fs::exists(d / "ck" / "shape-target_r0.sql.xz"));
  EXPECT_TRUE(fs::exists(d / "ck" / "shape-target_r1.sql.xz"));
  const Result restore =
      run_shell("'" + kScript + "' restore '" + (d / "ck").string() + "' '" + (d / "back").string() + "' 2>&1");
  ASSERT_EQ(restore.exit_code, 0) << restore.out;

  const fs::path a = d / "run" / "experiment.sqlite", b = d / "back" / "experiment.sqlite";
  for (const char* table : {"meta", "runs", "individuals", "population", "generations", "pending", "cross_evaluations"}) {
    EXPECT_EQ(rows_differing(a, b, table), 0) << table;
    EXPECT_EQ(row_count(a, table), row_count(b, table)) << table;
  }
  EXPECT_EQ(row_count(b, "individuals"), 2 * (6 + 3 * 6));

  // The restored directory resumes: both runs are done, with the same best.
  const Result again = run("experiment '" + f.string() + "' --out '" + (d / "back").string() + "' --json");
  ASSERT_EQ(again.exit_code, 0) << again.out;
  const auto j = nlohmann::json::parse(first.out), k = nlohmann::json::parse(again.out);
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(k["runs"][i]["skipped"].get<bool>());
    EXPECT_EQ(k["runs"][i]["best"], j["runs"][i]["best"]);
  }

  // Saving the same store again writes the same bytes (a finished run's file never changes).
  const Result save2 = run_shell("'" + kScript + "' save '" + (d / "run").string() + "' '" + (d / "ck2").string() + "' 2>&1");
  ASSERT_EQ(save2.exit_code, 0) << save2.out;
  EXPECT_EQ(run_shell("cmp '" + (d / "ck" / "shape-target_r0.sql.xz").string() + "' '" +
                      (d / "ck2" / "shape-target_r0.sql.xz").string() + "'")
                .exit_code,
            0);
}

TEST(Checkpoint, RefusesToOverwriteAndBadArgumentsExit2) {
  if (!have_tools()) GTEST_SKIP() << "sqlite3 or xz missing";
  const fs::path d = scratch("checkpoint_refuse");
  const fs::path r = small_run(d, "a", 1);
  ASSERT_EQ(run_shell("'" + kScript + "' save '" + r.string() + "' '" + (d / "ck").string() + "'").exit_code, 0);
  const Result over = run_shell("'" + kScript + "' restore '" + (d / "ck").string() + "' '" + r.string() + "' 2>&1");
  EXPECT_EQ(over.exit_code, 2);
  EXPECT_NE(over.out.find("exists: not overwritten"), std::string::npos) << over.out;
  const Result not_run = run_shell("'" + kScript + "' save '" + d.string() + "' '" + (d / "x").string() + "' 2>&1");
  EXPECT_EQ(not_run.exit_code, 2);
  EXPECT_NE(not_run.out.find("is not a run directory"), std::string::npos) << not_run.out;
  EXPECT_FALSE(fs::exists(d / "x"));
  EXPECT_EQ(run_shell("'" + kScript + "' 2>/dev/null").exit_code, 2);
}

}  // namespace
