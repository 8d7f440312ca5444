#include "tarsus/genome/genome_json.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "tarsus/core/error.hpp"
#include "tarsus/core/file_io.hpp"

namespace tarsus {
namespace {

namespace fs = std::filesystem;
const fs::path kDir = fs::path(TARSUS_TEST_DATA_DIR) / "genomes";

std::string read(const fs::path& p) { return read_text_file(p.string()); }

// The message genome_from_json gives for text (fails the test when it parses).
std::string error_of(const std::string& text, const std::string& source = "in.json") {
  try {
    genome_from_json(text, source);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << text;
  return {};
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// "| bad_x.json | text | ... |" rows of tests/data/genomes/README.md.
std::map<std::string, std::string> readme_table() {
  std::map<std::string, std::string> rows;
  std::istringstream in(read(kDir / "README.md"));
  const std::regex row(R"(^\|\s*(bad_[A-Za-z0-9_]+\.json)\s*\|\s*([^|]*?)\s*\|)");
  std::string line;
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_search(line, m, row)) rows[m[1]] = m[2];
  return rows;
}

TEST(GenomeJsonFixtures, GoodFilesParse) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(kDir)) {
    const std::string name = e.path().filename().string();
    if (!name.starts_with("good_")) continue;
    ++n;
    Genome g;
    ASSERT_NO_THROW(g = genome_from_json(read(e.path()), name)) << name;
    EXPECT_EQ(genome_from_json(genome_to_json(g), name), g) << name;
  }
  EXPECT_GE(n, 2);
}

TEST(GenomeJsonFixtures, EveryBadFileIsListedAndFailsNamingItsField) {
  const auto table = readme_table();
  EXPECT_GE(table.size(), 12u);
  int n = 0;
  for (const auto& e : fs::directory_iterator(kDir)) {
    const std::string name = e.path().filename().string();
    if (!name.starts_with("bad_")) continue;
    ++n;
    const auto it = table.find(name);
    ASSERT_NE(it, table.end()) << name << " is not listed in tests/data/genomes/README.md";
    const std::string path = (kDir / name).string();
    try {
      genome_from_json(read(e.path()), path);
      ADD_FAILURE() << name << " was accepted";
    } catch (const InputError& err) {
      const std::string msg = err.what();
      EXPECT_TRUE(contains(msg, it->second)) << name << ": '" << msg << "' lacks '" << it->second << "'";
      EXPECT_TRUE(msg.starts_with(path + ": ")) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
    }
  }
  EXPECT_EQ(static_cast<std::size_t>(n), table.size()) << "README lists files that do not exist";
}

TEST(GenomeJson, RoundTripsRandomGenomes) {
  for (std::uint64_t seed = 0; seed < 500; ++seed) {
    Rng rng(seed, 3);
    const Genome g = random_genome(rng);
    const std::string pretty = genome_to_json(g);
    const std::string line = genome_to_json(g, -1);
    EXPECT_EQ(genome_from_json(pretty), g) << seed;
    EXPECT_EQ(genome_from_json(line), g) << seed;
    EXPECT_EQ(line.find('\n'), std::string::npos);
    // Canonical: re-serialising what was read gives the same text.
    EXPECT_EQ(genome_to_json(genome_from_json(pretty), -1), line);
  }
}

TEST(GenomeJson, WriterLayout) {
  Genome g;
  for (int i = 0; i < 5; ++i) {
    Spline s;
    s.thickness = 1 + i % 3;
    s.curve = Bezier({Vec3(0, 0, 0), Vec3(0.1, 16, 1.0 / 3.0), Vec3(16, 32, 16)});
    g.splines.push_back(s);
  }
  const std::string line = genome_to_json(g, -1);
  EXPECT_TRUE(line.starts_with(R"({"splines":[{"control_points":[[0.0,0.0,0.0],[0.1,16.0,0.3333333333333333],)"))
      << line;
  EXPECT_TRUE(line.ends_with(R"("thickness":2}],"version":1})")) << line;
  const std::string pretty = genome_to_json(g);
  EXPECT_TRUE(pretty.starts_with("{\n  \"version\": 1,\n  \"splines\": [\n    {\n      \"thickness\": 1,\n"))
      << pretty;
  EXPECT_TRUE(contains(pretty, "\n        [0.1, 16.0, 0.3333333333333333],\n")) << pretty;
  EXPECT_TRUE(pretty.ends_with("]\n}\n"));
  EXPECT_EQ(nlohmann::json::parse(pretty), nlohmann::json::parse(line));
  EXPECT_EQ(genome_from_json(genome_to_json(g, 0)), g);
  EXPECT_EQ(genome_from_json(genome_to_json(g, 4)), g);
}

std::string genome_text(const std::string& spline0) {
  std::string s = R"({"version": 1, "splines": [)" + spline0;
  for (int i = 0; i < 4; ++i) s += R"(, {"thickness": 1, "control_points": [[1,2,3],[4,5,6],[7,8,9]]})";
  return s + "]}";
}

TEST(GenomeJson, AcceptsIntegralFloatsAndIntegers) {
  const Genome g = genome_from_json(
      genome_text(R"({"thickness": 2.0, "control_points": [[1,2,3],[4e0,5.5,6],[16,32,0]]})"));
  EXPECT_EQ(g.splines[0].thickness, 2);
  EXPECT_EQ(g.splines[0].curve.control_points()[1], Vec3(4, 5.5, 6));
  std::string text = genome_text(R"({"thickness": 1, "control_points": [[0,0,0],[0,0,0],[0,0,0]]})");
  text.replace(text.find("1"), 1, "1.0");  // "version": 1.0
  EXPECT_NO_THROW(genome_from_json(text)) << text;
}

TEST(GenomeJson, FieldOrderAndWhitespaceDoNotMatter) {
  const std::string a = genome_text(R"({"control_points": [[1,2,3],[4,5,6],[7,8,9]], "thickness": 3})");
  std::string b = a;
  b = "\xEF\xBB\xBF \r\n" + std::regex_replace(b, std::regex(R"(\{"version": 1, "splines": )"),
                                                  R"({"splines": )") ;
  b.insert(b.size() - 1, ", \"version\": 1");
  EXPECT_EQ(genome_from_json(a), genome_from_json(b + "\n\n"));
}

TEST(GenomeJson, NegativeZeroReadsAsZero) {
  const Genome g =
      genome_from_json(genome_text(R"({"thickness": 1, "control_points": [[-0.0,0,0],[0,-0,0],[1,1,1]]})"));
  EXPECT_FALSE(std::signbit(g.splines[0].curve.control_points()[0].x()));
  EXPECT_EQ(genome_to_json(g, -1).find("-0"), std::string::npos);
}

TEST(GenomeJson, SyntaxErrorNamesByteLineAndColumn) {
  const std::string msg = error_of("{\"version\": 1,\n  \"splines\": [}");
  EXPECT_TRUE(contains(msg, "byte 30 (line 2, column 15)")) << msg;
  EXPECT_TRUE(contains(msg, "field 'splines[0]'")) << msg;
  EXPECT_FALSE(contains(msg, "json.exception")) << msg;
}

TEST(GenomeJson, NonFiniteLiteralsAreExplained) {
  for (const char* lit : {"NaN", "nan", "-NaN", "Infinity", "-Infinity", "inf", "-inf", "+inf"}) {
    const std::string msg = error_of(
        genome_text(std::string(R"({"thickness": 1, "control_points": [[1,2,3],[4,)") + lit + ",6],[7,8,9]]}"));
    EXPECT_TRUE(contains(msg, "splines[0].control_points[1][1]")) << lit << ": " << msg;
    EXPECT_TRUE(contains(msg, "NaN or Infinity")) << lit << ": " << msg;
  }
  // Overflowing numbers become infinities and are caught as out of range.
  const std::string msg =
      error_of(genome_text(R"({"thickness": 1, "control_points": [[1,2,3],[4,-1e400,6],[7,8,9]]})"));
  EXPECT_TRUE(contains(msg, "splines[0].control_points[1][1]")) << msg;
  EXPECT_TRUE(contains(msg, "-1e400")) << msg;
}

TEST(GenomeJson, MessagesNameValueAndRange) {
  auto msg = error_of(genome_text(R"({"thickness": 7, "control_points": [[1,2,3],[4,5,6],[7,8,9]]})"));
  EXPECT_TRUE(contains(msg, "in.json: field 'splines[0].thickness': value 7 out of range [1, 3]")) << msg;
  msg = error_of(genome_text(R"({"thickness": 1, "control_points": [[1,2,3],[4,5,6],[7,8,17]]})"));
  EXPECT_TRUE(contains(msg, "z = 17 out of range [0, 16]")) << msg;
  msg = error_of(genome_text(R"({"thickness": 1, "control_points": [[1,2,3],[4,5,6],[7,"8",9]]})"));
  EXPECT_TRUE(contains(msg, "[0, 32]")) << msg;
  EXPECT_TRUE(contains(msg, "a string (\"8\")")) << msg;
  msg = error_of(genome_text(R"({"thickness": 1, "control_points": [[1,2,3],[4,5,6]]})"));
  EXPECT_TRUE(contains(msg, "has 2 points, allowed 3 to 8")) << msg;
  msg = error_of(R"({"version": 1, "splines": []})");
  EXPECT_TRUE(contains(msg, "has 0 splines, allowed 5 to 10")) << msg;
  msg = error_of(R"({"version": 1, "splines": [], "Splines": []})");
  EXPECT_TRUE(contains(msg, "field 'Splines': unknown field 'Splines' (allowed fields: version, splines)"))
      << msg;
  msg = error_of(R"({"version": 3, "splines": []})");
  EXPECT_TRUE(contains(msg, "unsupported version 3")) << msg;
}

TEST(GenomeJson, TopLevelMustBeAnObject) {
  for (const char* text : {"[]", "42", "\"genome\"", "null", "true"}) {
    EXPECT_TRUE(contains(error_of(text), "top level must be a JSON object")) << text;
  }
}

TEST(GenomeJson, TrailingContentIsRefused) {
  const std::string good = genome_text(R"({"thickness": 1, "control_points": [[1,2,3],[4,5,6],[7,8,9]]})");
  EXPECT_NO_THROW(genome_from_json(good + " \n\t"));
  for (const char* tail : {"x", "{}", ",", "0", "\"", "]"}) {
    EXPECT_TRUE(contains(error_of(good + " " + tail), "trailing garbage")) << tail;
  }
}

TEST(GenomeJson, DeepNestingIsRefusedQuickly) {
  const std::string deep = "{\"version\": 1, \"splines\": " + std::string(100000, '[');
  const std::string msg = error_of(deep);
  EXPECT_TRUE(contains(msg, "nesting deeper than")) << msg;
}

TEST(GenomeJson, CommentsAreNotJson) {
  EXPECT_TRUE(contains(error_of("// genome\n{\"version\": 1}"), "byte 1"));
}

TEST(GenomeJson, UsesTheGivenLimits) {
  GenomeLimits lim;
  lim.min_splines = 1;
  lim.max_splines = 1;
  lim.y_max = 64;
  const std::string text =
      R"({"version": 1, "splines": [{"thickness": 1, "control_points": [[1,60,3],[4,5,6],[7,8,9]]}]})";
  EXPECT_NO_THROW(genome_from_json(text, "x", lim));
  EXPECT_THROW(genome_from_json(text, "x"), InputError);
}

}  // namespace
}  // namespace tarsus
