// `tarsus evolve`, `tarsus experiment`, `tarsus export`: run the built binary (TARSUS_BINARY)
// with the cheap "shape-target" demo objective.
#include <sys/wait.h>

#include <gtest/gtest.h>

#include "cli_util.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <utility>
#include <nlohmann/json.hpp>
#include <string>

#include "tarsus/core/file_io.hpp"

namespace {

namespace fs = std::filesystem;

using tarsus::cli_test::Result;
using tarsus::cli_test::run;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("tarsus_evolve_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// Three generations of the demo objective; leg meshes off unless asked (they dominate the time).
std::string quick(const fs::path& out, bool legs = false) {
  std::string cfg;
  if (!legs) {
    const fs::path f = out.parent_path() / (out.filename().string() + ".toml");
    write(f, "[output]\nlegs = \"none\"\n");
    cfg = " --config '" + f.string() + "'";
  }
  return "evolve --env shape-target --generations 3" + cfg + " --out '" + out.string() + "'";
}

TEST(Evolve, JsonHasGenerationsAndBestGenome) {
  const fs::path d = scratch("json");
  const Result r = run(quick(d / "run", true) + " --json --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.at("generations").size(), 4u);
  for (const auto& g : j["generations"]) {
    EXPECT_TRUE(g.contains("best"));
    EXPECT_TRUE(g.contains("mean"));
    EXPECT_TRUE(g.contains("worst"));
  }
  EXPECT_GE(j.at("best_genome").at("splines").size(), 5u);
  EXPECT_TRUE(fs::exists(d / "run" / "config.toml"));
  EXPECT_TRUE(fs::exists(d / "run" / "experiment.sqlite"));
  EXPECT_TRUE(fs::exists(d / "run" / "legs" / "gen_0003_best.stl"));
  EXPECT_TRUE(fs::exists(d / "run" / "legs" / "final_rank_19.stl"));
  // The saved config reproduces the run.
  const Result again = run("evolve --config '" + (d / "run" / "config.toml").string() + "' --out '" +
                           (d / "again").string() + "' --json --threads 1");
  ASSERT_EQ(again.exit_code, 0);
  auto a = nlohmann::json::parse(again.out);
  EXPECT_EQ(a["generations"], j["generations"]);
  EXPECT_EQ(a["best_genome"], j["best_genome"]);
}

TEST(Evolve, HumanOutputAndPlainProgressLines) {
  const fs::path d = scratch("human");
  const Result r = run(quick(d / "run"), true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("generation 3/3 best"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("best fitness"), std::string::npos);
  EXPECT_NE(r.out.find("not an environment"), std::string::npos);
}

TEST(Evolve, UnknownEnvironmentIsExit2WithOneLine) {
  const fs::path d = scratch("unknown_env");
  const Result r =
      run("evolve --env marsh --generations 1 --out '" + (d / "run").string() + "'", true);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("environment 'marsh' is not available"), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;  // one line
  EXPECT_FALSE(fs::exists(d / "run"));  // nothing written
}

TEST(Evolve, BadFlagsAreExit2WithMessage) {
  const fs::path d = scratch("flags");
  const std::string out = " --out '" + (d / "run").string() + "'";
  const struct {
    std::string args, message;
  } cases[] = {
      {"--env nowhere", "environment 'nowhere' is not available"},
      {"--env shape-target --population 1", "--population: ga.population value 1 out of range [2, 100000]"},
      {"--env shape-target --population 3", "--population: ga.tournament_size value 4 out of range [1, 3]"},
      {"--env shape-target --generations -2", "--generations: value '-2' is not an integer"},
      {"--env shape-target --seed x", "--seed: value 'x' is not an integer in [0, 9223372036854775807]"},
      {"--env shape-target --threads 1.5", "--threads: value '1.5' is not an integer"},
      {"--env shape-target --resume", "not a run directory"},
      {"--env shape-target --config /nonexistent.toml", "/nonexistent.toml: cannot open"},
  };
  for (const auto& c : cases) {
    const Result r = run("evolve " + c.args + out, true);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.out;
    EXPECT_NE(r.out.find(c.message), std::string::npos) << c.args << "\n" << r.out;
  }
  EXPECT_FALSE(fs::exists(d / "run" / "experiment.sqlite"));
}

TEST(Evolve, BadConfigFilesAreExit2WithFileFieldAndRange) {
  const fs::path d = scratch("config");
  const struct {
    std::string toml, message;
  } cases[] = {
      {"[ga]\npopulaton = 20\n", "field 'ga.populaton': unknown key (allowed in [ga]: population,"},
      {"[ga]\npopulation = \"many\"\n", "field 'ga.population': expected an integer, got a string"},
      {"[ga]\np_spline = 2.0\n", "field 'ga.p_spline': value 2 out of range [0, 1]"},
      {"[ga]\nmutation_sigma_fraction = -0.1\n", "field 'ga.mutation_sigma_fraction': value -0.1 out of range"},
      {"[genome]\nmin_splines = 8\nmax_splines = 6\n", "field 'genome.max_splines': value 6 out of range [8, 64]"},
      {"[output]\nlegs_format = \"ply\"\n", "field 'output.legs_format': value \"ply\" not one of \"stl\", \"obj\""},
      {"[rnu]\nseed = 1\n", "field 'rnu': unknown section"},
      {"[run]\nseed = 1\nseed = 2\n", "field 'line 3"},
      {"[run]\nenv = \"gravelly\"\n", "field 'run.env': environment 'gravelly' is not available"},
  };
  int i = 0;
  for (const auto& c : cases) {
    const fs::path f = d / ("bad" + std::to_string(i++) + ".toml");
    write(f, c.toml);
    const Result r = run("evolve --config '" + f.string() + "' --out '" + (d / "run").string() + "'", true);
    EXPECT_EQ(r.exit_code, 2) << c.toml << r.out;
    EXPECT_NE(r.out.find(f.string() + ": " + c.message), std::string::npos) << c.toml << "\n" << r.out;
  }
  EXPECT_FALSE(fs::exists(d / "run"));
}

TEST(Evolve, RefusesExistingRunAndResumeChecksFlags) {
  const fs::path d = scratch("existing");
  ASSERT_EQ(run(quick(d / "run") + " --seed 5").exit_code, 0);
  const Result again = run(quick(d / "run"), true);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.out.find("already holds a run"), std::string::npos);
  const Result seed = run("evolve --resume --seed 6 --out '" + (d / "run").string() + "'", true);
  EXPECT_EQ(seed.exit_code, 2);
  EXPECT_NE(seed.out.find("--seed: cannot change on --resume: the run was started with 5"), std::string::npos)
      << seed.out;
  // Resuming a finished run with more generations extends it.
  const Result more = run("evolve --resume --generations 5 --json --out '" + (d / "run").string() + "'");
  ASSERT_EQ(more.exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(more.out).at("generations").size(), 6u);
}

// A run directory restored from a checkpoint (scripts/checkpoint.sh keeps the store and
// config.toml, not legs/) resumes and writes its legs: the folder is made again.
TEST(Evolve, AResumedRunWithoutItsLegsFolderWritesItsLegsAgain) {
  const fs::path d = scratch("no_legs_folder");
  const fs::path run_dir = d / "run";
  ASSERT_EQ(run("evolve --env shape-target --generations 1 --population 4 --out '" + run_dir.string() + "'").exit_code,
            0);
  ASSERT_TRUE(fs::exists(run_dir / "legs"));
  fs::remove_all(run_dir / "legs");
  const Result more = run("evolve --resume --generations 2 --out '" + run_dir.string() + "'");
  ASSERT_EQ(more.exit_code, 0) << more.out;
  EXPECT_TRUE(fs::exists(run_dir / "legs" / "gen_0002_best.stl")) << more.out;

  // The same for an experiment, whose runs are all done here: legs/ is back for the next ones.
  const fs::path f = d / "exp.toml";
  write(f, "[ga]\ngenerations = 1\npopulation = 4\nchildren = 4\n[output]\ndir = \"" + (d / "exp").string() +
               "\"\n[experiment]\nrepeats = 1\nenvironments = [\"shape-target\"]\n");
  ASSERT_EQ(run("experiment '" + f.string() + "'").exit_code, 0);
  fs::remove_all(d / "exp" / "legs");
  const Result again = run("experiment '" + f.string() + "'");
  ASSERT_EQ(again.exit_code, 0) << again.out;
  EXPECT_TRUE(fs::is_directory(d / "exp" / "legs"));
}

TEST(Export, WritesBestLegAndGenomes) {
  const fs::path d = scratch("export");
  ASSERT_EQ(run(quick(d / "run")).exit_code, 0);
  const Result r = run("export '" + (d / "run").string() + "' --best --obj -o '" + (d / "legs").string() + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(fs::exists(d / "legs" / "shape-target_r0_g3_rank0.obj"));
  EXPECT_TRUE(fs::exists(d / "legs" / "shape-target_r0_g3_rank0.json"));
  EXPECT_EQ(run("export '" + (d / "run").string() + "' --generation 9 -o '" + (d / "x").string() + "'").exit_code, 2);
  EXPECT_FALSE(fs::exists(d / "x"));
  EXPECT_EQ(run("export '" + d.string() + "' -o '" + (d / "y").string() + "'").exit_code, 2);
  ASSERT_EQ(run("export '" + (d / "run").string() + "' --generation 0 -o '" + (d / "all").string() + "'").exit_code, 0);
  EXPECT_TRUE(fs::exists(d / "all" / "shape-target_r0_g0_rank19.stl"));
  EXPECT_FALSE(fs::exists(d / "all" / "shape-target_r0_g0_rank19.svg"));  // only with --svg
  // --svg: a picture of each leg beside its mesh, titled with the run, rank and fitness.
  const Result p = run("export '" + (d / "run").string() + "' --best --svg -o '" + (d / "pics").string() + "' --json");
  ASSERT_EQ(p.exit_code, 0) << p.out;
  EXPECT_TRUE(nlohmann::json::parse(p.out)["files"][0]["svg"].get<bool>());
  const std::string svg = tarsus::read_text_file((d / "pics" / "shape-target_r0_g3_rank0.svg").string());
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("shape-target r0 g3 rank 0: fitness "), std::string::npos);
  EXPECT_TRUE(fs::exists(d / "pics" / "shape-target_r0_g3_rank0.stl"));
}

// Lowest y of an OBJ file's vertices (millimetres) and its vertex count.
std::pair<double, int> obj_lowest_y(const fs::path& p) {
  std::istringstream in(tarsus::read_text_file(p.string()));
  std::string line;
  double low = 1e300;
  int n = 0;
  while (std::getline(in, line)) {
    if (line.rfind("v ", 0) != 0) continue;
    std::istringstream v(line.substr(2));
    double x, y, z;
    v >> x >> y >> z;
    low = std::min(low, y);
    ++n;
  }
  return {low, n};
}

// --bracket: each mesh file also holds the print-only mounting plate above the leg's top
// face (y < 0, 5 mm thick by default, as `tarsus shape --bracket`); the dimensions come
// from --bracket-config, which is refused without --bracket or with a bad value (exit 2,
// nothing written).
TEST(Export, BracketAddsTheMountingPlate) {
  const fs::path d = scratch("export_bracket");
  ASSERT_EQ(run(quick(d / "run")).exit_code, 0);
  const std::string dir = "'" + (d / "run").string() + "' --best --obj -o '";
  ASSERT_EQ(run("export " + dir + (d / "plain").string() + "'").exit_code, 0);
  const Result r = run("export " + dir + (d / "mount").string() + "' --bracket --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(nlohmann::json::parse(r.out)["bracket"].get<bool>());
  const auto [plain_low, plain_n] = obj_lowest_y(d / "plain" / "shape-target_r0_g3_rank0.obj");
  const auto [mount_low, mount_n] = obj_lowest_y(d / "mount" / "shape-target_r0_g3_rank0.obj");
  EXPECT_GT(plain_low, -1.0);                // the leg starts at its mounting face, y = 0
  EXPECT_NEAR(mount_low, -5.0, 1e-6);        // the plate: 5 mm above it
  EXPECT_GT(mount_n, plain_n);
  std::ofstream(d / "thin.toml") << "[bracket]\nthickness_mm = 3\n";
  ASSERT_EQ(run("export " + dir + (d / "thin").string() + "' --bracket --bracket-config '" +
                (d / "thin.toml").string() + "'").exit_code, 0);
  EXPECT_NEAR(obj_lowest_y(d / "thin" / "shape-target_r0_g3_rank0.obj").first, -3.0, 1e-6);

  const Result alone = run("export " + dir + (d / "x").string() + "' --bracket-config '" +
                           (d / "thin.toml").string() + "'", true);
  EXPECT_EQ(alone.exit_code, 2);
  EXPECT_NE(alone.out.find("without --bracket"), std::string::npos) << alone.out;
  std::ofstream(d / "bad.toml") << "[bracket]\nthickness_mm = -2\n";
  const Result bad = run("export " + dir + (d / "y").string() + "' --bracket --bracket-config '" +
                         (d / "bad.toml").string() + "'", true);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.out.find("thickness_mm"), std::string::npos) << bad.out;
  EXPECT_FALSE(fs::exists(d / "x"));
  EXPECT_FALSE(fs::exists(d / "y"));
}

// --voxels: each leg's voxels beside its mesh; `evaluate --mesh --voxels` with them gives
// the leg's stored evaluation (the same voxels, the same surface; only the tibia's mass
// comes from the mesh, within a few tenths of a percent of the voxels').
TEST(Export, VoxelsBesideTheMeshEvaluateTheLegAsStored) {
  const fs::path d = scratch("export_voxels");
  ASSERT_EQ(run(quick(d / "run")).exit_code, 0);
  const Result r = run("export '" + (d / "run").string() + "' --best --voxels -o '" + (d / "legs").string() +
                       "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(nlohmann::json::parse(r.out)["files"][0]["voxels"].get<bool>());
  const fs::path stem = d / "legs" / "shape-target_r0_g3_rank0";
  const std::string vox = tarsus::read_text_file(stem.string() + ".voxels.json");
  EXPECT_NE(vox.find("\"occupied\""), std::string::npos);
  // The same voxels as `tarsus shape --voxels` writes for the exported genome.
  const fs::path again = d / "again.voxels.json";
  ASSERT_EQ(run("shape '" + stem.string() + ".json' --voxels '" + again.string() + "'").exit_code, 0);
  EXPECT_EQ(tarsus::read_text_file(again.string()), vox);
}

// The study's thin best legs, exported and evaluated again (docs/baselines.md): the STL
// alone is voxelised at voxel centres, which soil repeat 4's one-voxel rod (93 voxels)
// misses; the text says what to do. With its voxels, its genome's soil fitness comes back
// within the mesh-against-voxel mass difference, and a tip that the smoothing left
// short of 157.5 mm (gravel repeat 0's, 155.76 mm) is no longer refused.
TEST(Export, TheStudysThinLegsEvaluateAgainWithTheirVoxels) {
  const fs::path d = scratch("export_thin");
  const fs::path genomes = fs::path(TARSUS_SOURCE_DIR) / "tests/data/genomes";
  for (const auto& [stem, stored] : {std::pair<std::string, double>{"soil_r4", 0.270626},
                                     std::pair<std::string, double>{"gravel_r0", 0.332276}}) {
    ASSERT_EQ(run("shape '" + (genomes / ("good_study_" + stem + ".json")).string() + "' --stl '" +
                  (d / (stem + ".stl")).string() +
                  "' --voxels '" + (d / (stem + ".voxels.json")).string() + "'").exit_code, 0);
    const std::string mesh = " --mesh '" + (d / (stem + ".stl")).string() + "'";
    const Result with = run("evaluate" + mesh + " --voxels '" + (d / (stem + ".voxels.json")).string() +
                            "' --env soil --json");
    ASSERT_EQ(with.exit_code, 0) << stem << with.out;
    EXPECT_NEAR(nlohmann::json::parse(with.out)["fitness"].get<double>(), stored, 0.005 * stored) << stem;
  }
  const Result alone = run("evaluate --mesh '" + (d / "soil_r4.stl").string() + "' --env soil");
  EXPECT_EQ(alone.exit_code, 0) << alone.out;
  EXPECT_NE(alone.out.find("rejected: empty"), std::string::npos) << alone.out;
  EXPECT_NE(alone.out.find("hint          the mesh was voxelised"), std::string::npos) << alone.out;
  const Result short_tip = run("evaluate --mesh '" + (d / "gravel_r0.stl").string() + "' --env soil", true);
  EXPECT_EQ(short_tip.exit_code, 2);
  EXPECT_NE(short_tip.out.find("give its voxels too"), std::string::npos) << short_tip.out;
}

TEST(Experiment, RepeatsRunAndResumeSkipsDone) {
  const fs::path d = scratch("experiment");
  const fs::path f = d / "exp.toml";
  write(f, "[ga]\ngenerations = 2\n[output]\ndir = \"" + (d / "run").string() +
               "\"\nlegs = \"none\"\n[experiment]\nrepeats = 3\nenvironments = [\"shape-target\"]\n");
  const Result r = run("experiment '" + f.string() + "' --threads 2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.at("runs").size(), 3u);
  EXPECT_EQ(j["runs"][2]["seed"], 3);
  const Result again = run("experiment '" + f.string() + "' --json");
  ASSERT_EQ(again.exit_code, 0);
  const auto k = nlohmann::json::parse(again.out);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(k["runs"][i]["skipped"].get<bool>());
    EXPECT_EQ(k["runs"][i]["best"], j["runs"][i]["best"]);
  }
  // Repeat 0 of an experiment is `tarsus evolve` with the same seed.
  const Result single = run("evolve --env shape-target --generations 2 --seed 1 --json --out '" +
                            (d / "single").string() + "'");
  EXPECT_EQ(nlohmann::json::parse(single.out)["generations"].back()["best"], j["runs"][0]["best"]);
  write(f, "[experiment]\nenvironments = [\"lava\", \"shape-target\"]\n");  // unknown environment
  EXPECT_EQ(run("experiment '" + f.string() + "'").exit_code, 2);
}

TEST(Experiment, AMovedRunDirectoryResumesWithOut) {
  const fs::path d = scratch("experiment_moved");
  const fs::path f = d / "exp.toml";
  const std::string body = "\"\nlegs = \"none\"\n[experiment]\nrepeats = 2\nenvironments = [\"shape-target\"]\n";
  write(f, "[ga]\ngenerations = 2\n[output]\ndir = \"" + (d / "run").string() + body);
  const Result r = run("experiment '" + f.string() + "' --threads 2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  fs::rename(d / "run", d / "moved");
  // The saved [output] dir names the old place; --out says where the directory is now.
  const Result again = run("experiment '" + f.string() + "' --out '" + (d / "moved").string() + "' --json");
  ASSERT_EQ(again.exit_code, 0) << again.out;
  const auto j = nlohmann::json::parse(r.out), k = nlohmann::json::parse(again.out);
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(k["runs"][i]["skipped"].get<bool>());
    EXPECT_EQ(k["runs"][i]["best"], j["runs"][i]["best"]);
  }
  // Any other difference is still refused.
  write(f, "[ga]\ngenerations = 3\n[output]\ndir = \"" + (d / "run").string() + body);
  const Result changed = run("experiment '" + f.string() + "' --out '" + (d / "moved").string() + "'", true);
  EXPECT_EQ(changed.exit_code, 2);
  EXPECT_NE(changed.out.find("differs from the configuration"), std::string::npos) << changed.out;
}

}  // namespace
