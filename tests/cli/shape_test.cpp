// `tarsus shape`: runs the built binary (TARSUS_BINARY).
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Result {
  int exit_code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

fs::path scratch() {
  const fs::path d = fs::temp_directory_path() / ("tarsus_shape_cli_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

Result run(const std::string& args) {
  const fs::path d = scratch();
  const fs::path out = d / "stdout.txt", err = d / "stderr.txt";
  const std::string cmd = std::string("'") + TARSUS_BINARY + "' " + args + " >'" + out.string() +
                          "' 2>'" + err.string() + "'";
  Result r;
  const int status = std::system(cmd.c_str());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

const char* kGoodGenome = R"({"version": 1, "splines": [
  {"thickness": 2, "control_points": [[8, 0, 8], [9, 10, 7], [8, 32, 8]]},
  {"thickness": 1, "control_points": [[2, 3, 2], [8, 12, 8], [14, 20, 3]]},
  {"thickness": 3, "control_points": [[8, 28, 8], [3, 30, 12], [12, 32, 4]]},
  {"thickness": 1, "control_points": [[8, 5, 8], [12, 9, 12], [14, 14, 14]]},
  {"thickness": 2, "control_points": [[8, 16, 8], [2, 18, 6], [3, 24, 2]]}]})";

// The "message must contain" column of tests/data/genomes/README.md.
std::vector<std::pair<std::string, std::string>> bad_fixtures() {
  const std::string readme = slurp(fs::path(TARSUS_TEST_DATA_DIR) / "genomes" / "README.md");
  std::vector<std::pair<std::string, std::string>> rows;
  std::istringstream in(readme);
  std::string line;
  const std::regex row(R"(^\|\s*(bad_[A-Za-z0-9_]+\.json)\s*\|\s*([^|]*?)\s*\|)");
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_search(line, m, row)) rows.emplace_back(m[1], m[2]);
  }
  return rows;
}

TEST(CliShape, BadGenomesExitTwoWithOneLineAndWriteNothing) {
  const fs::path d = scratch();
  const auto rows = bad_fixtures();
  ASSERT_GE(rows.size(), 10u) << "expected the fixture table in tests/data/genomes/README.md";
  for (const auto& [file, text] : rows) {
    const fs::path genome = fs::path(TARSUS_TEST_DATA_DIR) / "genomes" / file;
    ASSERT_TRUE(fs::exists(genome)) << file;
    const fs::path stl = d / "leg.stl", obj = d / "leg.obj", vox = d / "vox.json";
    const Result r = run("shape '" + genome.string() + "' --stl '" + stl.string() + "' --obj '" +
                         obj.string() + "' --voxels '" + vox.string() + "' --json");
    EXPECT_EQ(r.exit_code, 2) << file << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << file << ": " << r.err;
    EXPECT_NE(r.err.find(genome.string()), std::string::npos) << file << ": " << r.err;
    EXPECT_NE(r.err.find(text), std::string::npos) << file << " should mention '" << text << "': " << r.err;
    EXPECT_TRUE(r.out.empty()) << file;
    EXPECT_FALSE(fs::exists(stl) || fs::exists(obj) || fs::exists(vox)) << file;
  }
  fs::remove_all(d);
}

TEST(CliShape, MissingFileAndBadOutputFolderExitTwo) {
  const fs::path d = scratch();
  std::ofstream(d / "g.json") << kGoodGenome;
  Result r = run("shape '" + (d / "none.json").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("none.json"), std::string::npos);
  // The STL would be fine, the OBJ folder is missing: neither file is written.
  r = run("shape '" + (d / "g.json").string() + "' --stl '" + (d / "a.stl").string() + "' --obj '" +
          (d / "missing" / "a.obj").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(d / "a.stl"));
  // A bad bracket config.
  std::ofstream(d / "b.toml") << "[bracket]\nthickness_mm = -2\n";
  r = run("shape '" + (d / "g.json").string() + "' --bracket --bracket-config '" + (d / "b.toml").string() +
          "' --stl '" + (d / "a.stl").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bracket.thickness_mm"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "a.stl"));
  fs::remove_all(d);
}

TEST(CliShape, GoodGenomeWritesFilesAndJson) {
  const fs::path d = scratch();
  std::ofstream(d / "g.json") << kGoodGenome;
  const fs::path stl = d / "leg.stl", obj = d / "leg.obj", vox = d / "vox.json";
  const Result r = run("shape '" + (d / "g.json").string() + "' --stl '" + stl.string() + "' --obj '" +
                       obj.string() + "' --voxels '" + vox.string() + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"voxels", "occupancy_percent", "connectivity", "faces", "volume_m3", "mass_kg",
                          "com_m", "inertia_kgm2", "mesh_mass_properties"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_TRUE(j["connectivity"]["top_connected_to_bottom"].get<bool>());
  EXPECT_EQ(j["connectivity"]["components"], 1);
  const int before = j["faces"]["before_decimation"], after = j["faces"]["after_decimation"];
  EXPECT_NEAR(after, 0.1 * before, 0.02 * before + 2);
  EXPECT_NEAR(j["volume_m3"].get<double>(), j["voxels"].get<int>() * 1.25e-7, 1e-12);
  EXPECT_NEAR(j["mesh_mass_properties"]["volume_m3"].get<double>(), j["volume_m3"].get<double>(),
              0.03 * j["volume_m3"].get<double>());
  EXPECT_NEAR(j["mass_kg"].get<double>(), 1240.0 * j["volume_m3"].get<double>(), 1e-12);
  EXPECT_EQ(j["inertia_kgm2"].size(), 3u);

  // STL parses: size matches the facet count; coordinates in mm within the envelope.
  const std::string s = slurp(stl);
  ASSERT_GE(s.size(), 84u);
  std::uint32_t n = 0;
  std::memcpy(&n, s.data() + 80, 4);
  ASSERT_EQ(s.size(), 84u + 50u * n);
  EXPECT_EQ(static_cast<int>(n), after);
  float y_max = -1e9f;
  for (std::uint32_t f = 0; f < n; ++f)
    for (int v = 0; v < 3; ++v) {
      float p[3];
      std::memcpy(p, s.data() + 84 + 50 * f + 12 + 12 * v, 12);
      EXPECT_GE(p[1], -1e-3f);
      y_max = std::max(y_max, p[1]);
    }
  EXPECT_NEAR(y_max, 160.0f, 5.0f);
  EXPECT_NE(slurp(obj).find("# units: millimetres"), std::string::npos);
  const auto vj = nlohmann::json::parse(slurp(vox));
  EXPECT_EQ(vj["dims"], nlohmann::json({16, 32, 16}));
  EXPECT_DOUBLE_EQ(vj["voxel_size_m"].get<double>(), 0.005);
  EXPECT_EQ(vj["occupied"].size(), j["voxels"].get<std::size_t>());

  // Human output and stdin.
  const Result h = run("shape - < '" + (d / "g.json").string() + "'");
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.out.find("top to bottom: yes"), std::string::npos) << h.out;

  // Bracket: more faces, the plate reaches y = −5 mm.
  const Result b = run("shape '" + (d / "g.json").string() + "' --bracket --stl '" + stl.string() + "' --json");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_GT(nlohmann::json::parse(b.out)["faces"]["written"].get<int>(), after);
  const std::string sb = slurp(stl);
  std::memcpy(&n, sb.data() + 80, 4);
  float y_min = 1e9f;
  for (std::uint32_t f = 0; f < n; ++f)
    for (int v = 0; v < 3; ++v) {
      float p[3];
      std::memcpy(p, sb.data() + 84 + 50 * f + 12 + 12 * v, 12);
      y_min = std::min(y_min, p[1]);
    }
  EXPECT_NEAR(y_min, -5.0f, 1e-3f);
  fs::remove_all(d);
}

}  // namespace
