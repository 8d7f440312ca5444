// `tarsus baseline`: every stock leg evaluated in soil; the STL files regenerate exactly;
// the legs drawn and the fitness charted as SVG;
// bad input exits 2 with one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_util.hpp"

namespace {

namespace fs = std::filesystem;
using tarsus::cli_test::Result;
using tarsus::cli_test::run;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("tarsus_baseline_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(BaselineCli, SoilEvaluatesEveryStockLeg) {
  const fs::path d = scratch("soil");
  const Result r = run("baseline --env soil --json --out '" + (d / "soil.json").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("environment"), "soil");
  ASSERT_EQ(j.at("legs").size(), 4u);
  for (const auto& leg : j.at("legs")) {
    EXPECT_EQ(leg.at("status"), "ok") << leg.dump();
    const double tau = leg.at("torque_mean_nm"), delta = leg.at("occupancy_percent");
    EXPECT_GT(tau, 0.0);
    EXPECT_NEAR(leg.at("fitness").get<double>(), tau + tau * delta / 5.0, 1e-9 * tau);
  }
  EXPECT_TRUE(j.at("best").is_string());
  EXPECT_EQ(nlohmann::json::parse(slurp(d / "soil.json")), j);
  // The same numbers as `evaluate --mesh baselines/<leg>.stl`.
  const Result e = run("evaluate --mesh '" + std::string(TARSUS_SOURCE_DIR) +
                       "/baselines/square_rod.stl' --env soil --json");
  ASSERT_EQ(e.exit_code, 0) << e.out;
  for (const auto& leg : j.at("legs")) {
    if (leg.at("leg") == "square_rod") {
      EXPECT_DOUBLE_EQ(leg.at("fitness").get<double>(),
                       nlohmann::json::parse(e.out).at("fitness").get<double>());
    }
  }
}

TEST(BaselineCli, WriteStlReproducesTheCommittedFiles) {
  const fs::path d = scratch("stl");
  const Result r = run("baseline --write-stl '" + d.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* leg : {"cylinder_round_foot", "square_rod", "paddle_foot", "forked_foot"})
    EXPECT_EQ(slurp(d / (std::string(leg) + ".stl")),
              slurp(fs::path(TARSUS_SOURCE_DIR) / "baselines" / (std::string(leg) + ".stl")))
        << leg;
}

TEST(BaselineCli, DrawsTheLegsAndTheFitnessChart) {
  const fs::path d = scratch("svg");
  const Result r = run("baseline --write-svg '" + d.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* leg : {"cylinder_round_foot", "square_rod", "paddle_foot", "forked_foot"}) {
    const std::string svg = slurp(d / (std::string(leg) + ".svg"));
    EXPECT_NE(svg.find("<title>" + std::string(leg) + "</title>"), std::string::npos) << leg;
    EXPECT_NE(svg.find("<polygon"), std::string::npos) << leg;
  }
  // The chart: one stacked pair of bars per leg, labelled with its fitness.
  const Result e = run("baseline --env soil --no-fea --json --svg '" + (d / "soil.svg").string() +
                       "' --out '" + (d / "soil.json").string() + "'");
  ASSERT_EQ(e.exit_code, 0) << e.out;
  const std::string chart = slurp(d / "soil.svg");
  EXPECT_NE(chart.find("<title>Stock legs in soil</title>"), std::string::npos);
  for (const auto& leg : nlohmann::json::parse(e.out).at("legs")) {
    char label[32];
    std::snprintf(label, sizeof label, ">%.3f<", leg.at("fitness").get<double>());
    EXPECT_NE(chart.find(label), std::string::npos) << label;
  }
  // The same chart from the stored result, without evaluating.
  const Result f = run("baseline --from '" + (d / "soil.json").string() + "' --svg '" +
                       (d / "again.svg").string() + "'");
  ASSERT_EQ(f.exit_code, 0) << f.out;
  EXPECT_EQ(slurp(d / "again.svg"), chart);
  EXPECT_EQ(run("baseline --from '" + (d / "soil.svg").string() + "' --svg '" +
                (d / "x.svg").string() + "'")
                .exit_code,
            2);
  EXPECT_FALSE(fs::exists(d / "x.svg"));
  // --write-svg evaluates nothing, so it refuses --env.
  EXPECT_EQ(run("baseline --write-svg '" + d.string() + "' --env soil").exit_code, 2);
}

TEST(BaselineCli, BadInputExitsTwoWithOneLine) {
  const fs::path d = scratch("bad");
  std::ofstream(d / "broken.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  for (const std::string& args :
       {std::string("--env nowhere"), std::string(""), "--env soil --dir '" + d.string() + "'",
        "--env soil --dir '" + (d / "missing").string() + "'",
        "--write-stl '" + d.string() + "' --env soil",
        "--env soil --svg '" + (d / "no" / "chart.svg").string() + "'",
        std::string("--env soil --lanes 3"), std::string("--env gravel --lanes 0"),
        std::string("--env gravel --lanes 16")}) {
    const Result r = run("baseline " + args, true);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  }
}

}  // namespace
