// `tarsus fea`: runs the built binary (TARSUS_BINARY), and ccx on its exported deck.
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "cli_util.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

using tarsus::cli_test::Result;
using tarsus::cli_test::run;

fs::path scratch() {
  const fs::path d = fs::temp_directory_path() / ("tarsus_fea_cli_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& s) { std::ofstream(p) << s; }

// A side × length × side beam along y, optionally with layer `gap` empty.
std::string beam_json(int side, int length, int gap = -1) {
  nlohmann::json j;
  j["dims"] = {side, length, side};
  j["voxel_size_m"] = 0.005;
  j["occupied"] = nlohmann::json::array();
  for (int y = 0; y < length; ++y)
    for (int z = 0; z < side; ++z)
      for (int x = 0; x < side; ++x)
        if (y != gap) j["occupied"].push_back({x, y, z});
  return j.dump();
}

TEST(CliFea, BeamWithLoadSurvivesAndPrintsTheFields) {
  const fs::path d = scratch();
  write(d / "beam.json", beam_json(3, 12));
  const Result r = run("fea --voxels '" + (d / "beam.json").string() + "' --load 10,0,0 --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j.at("survives").get<bool>());
  EXPECT_EQ(j.at("elements"), 108);
  EXPECT_EQ(j.at("failed_elements"), 0);
  EXPECT_GT(j.at("max_displacement_m").get<double>(), 0.0);
  EXPECT_GT(j.at("max_von_mises_pa").get<double>(), 0.0);
  const Result human = run("fea --voxels '" + (d / "beam.json").string() + "' --load 10,0,0");
  EXPECT_NE(human.out.find("survives yes"), std::string::npos) << human.out;
  EXPECT_NE(human.out.find("max_displacement_m"), std::string::npos);
  fs::remove_all(d);
}

TEST(CliFea, ExportedDeckSolvedByCcxMatchesWithinOnePercent) {
  const fs::path d = scratch();
  write(d / "beam.json", beam_json(3, 12));
  const Result r = run("fea --voxels '" + (d / "beam.json").string() +
                       "' --load 10,-3,2 --json --export-inp '" + (d / "beam.inp").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const double ours = nlohmann::json::parse(r.out).at("max_displacement_m").get<double>();
  ASSERT_EQ(std::system("command -v ccx >/dev/null 2>&1"), 0)
      << "ccx not on PATH: run scripts/install-deps.sh --test (Debian calculix-ccx)";
  ASSERT_EQ(std::system(("cd '" + d.string() + "' && ccx -i beam > ccx.log 2>&1").c_str()), 0);
  std::ifstream dat(d / "beam.dat");
  std::string line;
  bool in_block = false;
  double ccx_max = 0.0;
  int nodes = 0;
  while (std::getline(dat, line)) {
    if (line.find("displacements (vx,vy,vz)") != std::string::npos) {
      in_block = true;
      continue;
    }
    std::istringstream ls(line);
    int id = 0;
    double x = 0, y = 0, z = 0;
    if (in_block && (ls >> id >> x >> y >> z)) {
      ccx_max = std::max(ccx_max, std::sqrt(x * x + y * y + z * z));
      ++nodes;
    }
  }
  EXPECT_EQ(nodes, 4 * 13 * 4);
  EXPECT_NEAR(ours, ccx_max, 0.01 * ccx_max) << "tarsus " << ours << " ccx " << ccx_max;
  fs::remove_all(d);
}

TEST(CliFea, DisconnectedLegIsRejectedBeforeSolving) {
  const fs::path d = scratch();
  write(d / "gap.json", beam_json(2, 10, 5));
  const Result r = run("fea --voxels '" + (d / "gap.json").string() + "' --load 0,5,0 --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j.at("survives").get<bool>());
  EXPECT_EQ(j.at("rounds"), 0);
  EXPECT_EQ(j.at("floating_voxels_removed"), 16);
  EXPECT_NE(j.at("reason").get<std::string>().find("before solving"), std::string::npos);
  fs::remove_all(d);
}

TEST(CliFea, ThinNeckFailsWithItsLayerRange) {
  nlohmann::json j = nlohmann::json::parse(beam_json(3, 12));
  nlohmann::json occ = nlohmann::json::array();
  for (const auto& v : j["occupied"])
    if (v[1] != 6 || (v[0] == 1 && v[2] == 1)) occ.push_back(v);
  j["occupied"] = occ;
  const fs::path d = scratch();
  write(d / "neck.json", j.dump());
  // 3750 N pulls the 5 mm neck to 150 MPa (3× strength); the rest sees 1/9 of that.
  const Result r = run("fea --voxels '" + (d / "neck.json").string() + "' --load 0,3750,0 --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto out = nlohmann::json::parse(r.out);
  EXPECT_FALSE(out.at("survives").get<bool>());
  EXPECT_GE(out.at("failed_elements").get<int>(), 1);
  EXPECT_GE(out.at("failed_layer_range")[0].get<int>(), 5);
  EXPECT_LE(out.at("failed_layer_range")[1].get<int>(), 7);
  fs::remove_all(d);
}

TEST(CliFea, GenomeInput) {
  const fs::path d = scratch();
  ASSERT_EQ(run("random-genome --seed 4 -o '" + (d / "g.json").string() + "'").exit_code, 0);
  const Result r = run("fea '" + (d / "g.json").string() + "' --load 0,50,10 --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_GT(nlohmann::json::parse(r.out).at("input_voxels").get<int>(), 0);
  fs::remove_all(d);
}

void expect_input_error(const std::string& json_text, const std::string& needle,
                        const std::string& extra = "--load 1,0,0") {
  const fs::path d = scratch();
  write(d / "v.json", json_text);
  const fs::path out = d / "never.inp";
  const Result r = run("fea --voxels '" + (d / "v.json").string() + "' " + extra +
                           " --export-inp '" + out.string() + "'",
                       true);
  EXPECT_EQ(r.exit_code, 2) << json_text << "\n" << r.out;
  EXPECT_NE(r.out.find(needle), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(d);
}

TEST(CliFea, BadVoxelFilesExitTwoNamingTheField) {
  expect_input_error("{", "not valid JSON");
  expect_input_error("[]", "must be a JSON object");
  expect_input_error(R"({"dims":[2,2],"voxel_size_m":0.005,"occupied":[]})", "dims");
  expect_input_error(R"({"dims":[2,0,2],"voxel_size_m":0.005,"occupied":[]})", "dims[1]");
  expect_input_error(R"({"dims":[2,2,2.5],"voxel_size_m":0.005,"occupied":[]})", "dims[2]");
  expect_input_error(R"({"dims":[2,2,2],"voxel_size_m":-1,"occupied":[]})", "voxel_size_m");
  expect_input_error(R"({"dims":[2,2,2],"occupied":[]})", "voxel_size_m");
  expect_input_error(R"({"dims":[2,2,2],"voxel_size_m":0.005,"occupied":[[0,0,0],[0,2,0]]})",
                     "occupied[1][1]");
  expect_input_error(R"({"dims":[2,2,2],"voxel_size_m":0.005,"occupied":[[0,0,0],[0,0,0]]})",
                     "duplicate");
  expect_input_error(R"({"dims":[2,2,2],"voxel_size_m":0.005,"occupied":[[0,0]]})", "occupied[0]");
  expect_input_error(R"({"dims":[2,2,2],"voxel_size_m":0.005,"occupied":[],"x":1})", "'x'");
}

TEST(CliFea, BadFlagsExitTwo) {
  const std::string ok = beam_json(2, 4);
  expect_input_error(ok, "--load", "--load 1,2");
  expect_input_error(ok, "--load", "--load 1,a,3");
  expect_input_error(ok, "exactly one load", "");
  expect_input_error(ok, "unknown environment", "--env mud");
  expect_input_error(ok, "only with --env", "--load 1,0,0 --preset clay");
  expect_input_error(ok, "--solver", "--load 1,0,0 --solver lu");
  EXPECT_EQ(run("fea --load 1,0,0").exit_code, 2);  // no input
}

}  // namespace
