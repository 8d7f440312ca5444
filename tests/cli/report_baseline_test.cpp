// `tarsus compare --baseline` and `tarsus report --baseline` on a real (tiny) soil
// experiment against the committed stock-leg soil results (baselines/results/soil.json):
// the evolved best against the best stock leg, the ratio, and the one-sided Mann–Whitney
// p checked against an exact enumeration written here.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_util_analysis.hpp"

namespace {

using namespace tarsus::cli_test;

const fs::path kSoilBaseline = fs::path(TARSUS_SOURCE_DIR) / "baselines" / "results" / "soil.json";

// Two repeats in soil, population 3, one generation of 2 children (8 strides).
class ReportBaseline : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // Per process: ctest runs each test in its own process, possibly at the same time.
    dir_ = scratch("report_baseline_" + std::to_string(::getpid()));
    std::ofstream(dir_ / "exp.toml")
        << "[ga]\npopulation = 3\nchildren = 2\ntournament_size = 2\ngenerations = 1\n"
        << "[output]\ndir = \"" << (dir_ / "run").string() << "\"\nlegs = \"none\"\n"
        << "[experiment]\nrepeats = 2\nenvironments = [\"soil\"]\n";
    const Result r = run("experiment '" + (dir_ / "exp.toml").string() + "' --threads 2 --json");
    ok_ = r.exit_code == 0;
    if (ok_) experiment_ = nlohmann::json::parse(r.out);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static fs::path dir_;
  static bool ok_;
  static nlohmann::json experiment_;
};
fs::path ReportBaseline::dir_;
bool ReportBaseline::ok_ = false;
nlohmann::json ReportBaseline::experiment_;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Exact null distribution of U1 (no ties): every choice of which n of the n + m ranks
// belong to x, equally likely. Returns P(U1 ≤ u) and P(U1 ≥ u).
std::pair<double, double> exact_tails(int n, int m, double u) {
  int total = 0, le = 0, ge = 0;
  for (unsigned mask = 0; mask < (1u << (n + m)); ++mask) {
    if (__builtin_popcount(mask) != n) continue;
    // U1 = number of (x, y) pairs with x above y = Σ over x of the y's ranked below it.
    int u1 = 0, ys_below = 0;
    for (int r = 0; r < n + m; ++r) {
      if (mask & (1u << r))
        u1 += ys_below;
      else
        ++ys_below;
    }
    ++total;
    le += u1 <= u;
    ge += u1 >= u;
  }
  return {static_cast<double>(le) / total, static_cast<double>(ge) / total};
}

TEST_F(ReportBaseline, CompareShowsEvolvedBestAgainstBestStockLeg) {
  ASSERT_TRUE(ok_);
  const nlohmann::json stock = nlohmann::json::parse(slurp(kSoilBaseline));
  const Result r = run("compare '" + (dir_ / "run").string() + "' --json --baseline '" +
                       kSoilBaseline.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.at("baselines").size(), 1u);
  const auto& c = j["baselines"][0];
  EXPECT_EQ(c.at("environment"), "soil");
  EXPECT_EQ(c.at("best_stock_leg"), stock.at("best"));
  EXPECT_DOUBLE_EQ(c.at("best_stock_fitness").get<double>(),
                   stock.at("best_fitness").get<double>());

  // x: each repeat's best, as the experiment reported it; y: the four stock legs.
  std::vector<double> x, y;
  for (const auto& run_j : experiment_.at("runs")) x.push_back(run_j.at("best").get<double>());
  for (const auto& leg : stock.at("legs")) y.push_back(leg.at("fitness").get<double>());
  ASSERT_EQ(c.at("repeat_best").size(), x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    EXPECT_DOUBLE_EQ(c["repeat_best"][i].get<double>(), x[i]);
  const double best = *std::min_element(x.begin(), x.end());
  const double best_stock = *std::min_element(y.begin(), y.end());
  EXPECT_DOUBLE_EQ(c.at("evolved_best").get<double>(), best);
  EXPECT_NEAR(c.at("ratio").get<double>(), best / best_stock, 1e-12);
  std::vector<double> xs = x;
  std::sort(xs.begin(), xs.end());
  EXPECT_NEAR(c.at("median_ratio").get<double>(), 0.5 * (xs[0] + xs[1]) / best_stock, 1e-12);
  EXPECT_EQ(c.at("repeats_beating_best_stock").get<int>(),
            std::count_if(x.begin(), x.end(), [&](double v) { return v < best_stock; }));

  // Mann–Whitney: U1 = #(x_i > y_j); one-sided "less" p = P(U1 ≤ u) by exact enumeration.
  double u1 = 0;
  for (double a : x)
    for (double b : y) u1 += a > b ? 1.0 : a == b ? 0.5 : 0.0;
  const auto& mw = c.at("mann_whitney");
  EXPECT_DOUBLE_EQ(mw.at("u1").get<double>(), u1);
  const auto [p_le, p_ge] = exact_tails(static_cast<int>(x.size()), static_cast<int>(y.size()), u1);
  EXPECT_NEAR(mw.at("p_less").get<double>(), p_le, 1e-12);
  EXPECT_NEAR(mw.at("p_two_sided").get<double>(), std::min(1.0, 2.0 * std::min(p_le, p_ge)), 1e-12);

  // The text table names the environment, the stock leg and the ratio.
  const Result text =
      run("compare '" + (dir_ / "run").string() + "' --baseline '" + kSoilBaseline.string() + "'");
  ASSERT_EQ(text.exit_code, 0);
  char ratio[32];
  std::snprintf(ratio, sizeof ratio, "%.3f", c["ratio"].get<double>());
  const auto row = text.out.find("  soil       " + stock.at("best").get<std::string>());
  ASSERT_NE(row, std::string::npos) << text.out;
  EXPECT_NE(text.out.substr(row, text.out.find('\n', row) - row).find(ratio), std::string::npos)
      << text.out;
}

TEST_F(ReportBaseline, ReportPageHasTheSameComparison) {
  ASSERT_TRUE(ok_);
  if (!fs::exists(fs::path(TARSUS_SOURCE_DIR) / "web" / "node_modules" / "three"))
    GTEST_SKIP() << "web/node_modules missing (npm ci --prefix web)";
  const Result cmp = run("compare '" + (dir_ / "run").string() + "' --json --baseline '" +
                         kSoilBaseline.string() + "'");
  ASSERT_EQ(cmp.exit_code, 0);
  const auto c = nlohmann::json::parse(cmp.out).at("baselines").at(0);
  const fs::path out = dir_ / "report";
  const Result r = run("report '" + (dir_ / "run").string() + "' -o '" + out.string() +
                       "' --baseline '" + kSoilBaseline.string() + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const std::string html = slurp(out / "index.html");
  EXPECT_NE(html.find("Evolved best against the best stock leg"), std::string::npos);
  char row[256];
  std::snprintf(row, sizeof row,
                "<tr><th>soil</th><td>%s</td><td>%.4g</td><td>%.4g</td><td>%.3f</td><td>%.3f</td>",
                c["best_stock_leg"].get<std::string>().c_str(),
                c["best_stock_fitness"].get<double>(), c["evolved_best"].get<double>(),
                c["ratio"].get<double>(), c["median_ratio"].get<double>());
  EXPECT_NE(html.find(row), std::string::npos) << row;
  char p[32];
  std::snprintf(p, sizeof p, "<td>%.3g", c["mann_whitney"]["p_less"].get<double>());
  EXPECT_NE(html.find(p), std::string::npos) << p;
  // Without --baseline the section is absent.
  const Result plain =
      run("report '" + (dir_ / "run").string() + "' -o '" + (dir_ / "plain").string() + "'");
  ASSERT_EQ(plain.exit_code, 0);
  EXPECT_EQ(slurp(dir_ / "plain" / "index.html").find("Evolved best against the best stock leg"),
            std::string::npos);
}

}  // namespace
