// `tarsus random-genome`: runs the built binary (TARSUS_BINARY).
#include <sys/wait.h>

#include <gtest/gtest.h>

#include "cli_util.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

namespace {

namespace fs = std::filesystem;

using tarsus::cli_test::Result;
using tarsus::cli_test::run;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("tarsus_random_genome_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Structural check of the schema (the genome library's own tests cover the values).
void expect_genome_json(const std::string& text) {
  const auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j.at("version"), 1);
  ASSERT_TRUE(j.at("splines").is_array());
  EXPECT_GE(j["splines"].size(), 5u);
  EXPECT_LE(j["splines"].size(), 10u);
  for (const auto& s : j["splines"]) {
    EXPECT_GE(s.at("thickness").get<int>(), 1);
    EXPECT_LE(s.at("thickness").get<int>(), 3);
    for (const auto& p : s.at("control_points")) {
      ASSERT_EQ(p.size(), 3u);
      EXPECT_GE(p[0].get<double>(), 0.0);
      EXPECT_LE(p[1].get<double>(), 32.0);
    }
  }
}

TEST(RandomGenomeCli, SameSeedSameOutput) {
  const Result a = run("random-genome --seed 42");
  const Result b = run("random-genome --seed 42");
  ASSERT_EQ(a.exit_code, 0);
  ASSERT_EQ(b.exit_code, 0);
  EXPECT_EQ(a.out, b.out);
  expect_genome_json(a.out);
}

TEST(RandomGenomeCli, DefaultSeedIsOneAndMatchesFixture) {
  const Result def = run("random-genome");
  const Result one = run("random-genome --seed 1");
  ASSERT_EQ(def.exit_code, 0);
  EXPECT_EQ(def.out, one.out);
  // Pins the generator and the writer: changing either changes stored experiments.
  EXPECT_EQ(def.out, slurp(fs::path(TARSUS_TEST_DATA_DIR) / "genomes" / "good_seed1.json"));
}

TEST(RandomGenomeCli, DifferentSeedsDiffer) {
  const Result a = run("random-genome --seed 1");
  const Result b = run("random-genome --seed 2");
  const Result c = run("random-genome --seed 18446744073709551615");
  ASSERT_EQ(c.exit_code, 0);
  EXPECT_NE(a.out, b.out);
  EXPECT_NE(a.out, c.out);
  expect_genome_json(b.out);
  expect_genome_json(c.out);
}

TEST(RandomGenomeCli, WritesFileWithSameContentAsStdout) {
  const fs::path d = scratch("write");
  const fs::path f = d / "g.json";
  const Result r = run("random-genome --seed 7 -o '" + f.string() + "'");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(slurp(f), run("random-genome --seed 7").out);
  // Only the finished file: no temporary left behind.
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);
  fs::remove_all(d);
}

TEST(RandomGenomeCli, MissingFolderIsExitTwoAndNoFile) {
  const fs::path d = scratch("missing");
  const fs::path f = d / "no_such_folder" / "g.json";
  const Result r = run("random-genome -o '" + f.string() + "'", /*merge_stderr=*/true);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("no_such_folder"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(f));
  EXPECT_FALSE(fs::exists(f.parent_path()));
  fs::remove_all(d);
}

TEST(RandomGenomeCli, BadSeedIsExitTwo) {
  EXPECT_EQ(run("random-genome --seed banana").exit_code, 2);
  EXPECT_EQ(run("random-genome --seed -3").exit_code, 2);
  EXPECT_EQ(run("random-genome --seed").exit_code, 2);
  EXPECT_EQ(run("random-genome --seed 18446744073709551616").exit_code, 2);  // 2^64
  EXPECT_EQ(run("random-genome --seed 1.5").exit_code, 2);
  EXPECT_EQ(run("random-genome --seed 007").out, run("random-genome --seed 7").out);
}

}  // namespace
