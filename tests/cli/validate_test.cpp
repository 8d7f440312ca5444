// `tarsus validate`: runs the built binary (TARSUS_BINARY) on a filtered, quick subset.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli_util.hpp"

namespace {

using tarsus::cli_test::Result;
using tarsus::cli_test::run;

TEST(ValidateCli, SoilPlateCasesPassAsJson) {
  const Result r = run("validate --quick --json --filter soil/plate-sinkage/dry-sand");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.at("total").get<int>(), 2);  // two plate sizes in the quick set
  EXPECT_EQ(j.at("failed").get<int>(), 0);
  for (const auto& row : j.at("results")) {
    EXPECT_TRUE(row.at("pass").get<bool>());
    EXPECT_EQ(row.at("quantity"), "sinkage_m");
    EXPECT_LE(row.at("error").get<double>(), row.at("tolerance").get<double>());
  }
}

TEST(ValidateCli, TableHasTheColumns) {
  const Result r = run("validate --quick --filter soil/shear-saturation/dry-sand");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* col : {"case", "quantity", "measured", "reference", "error", "tol", "pass"})
    EXPECT_NE(r.out.find(col), std::string::npos) << col;
  EXPECT_NE(r.out.find("1 of 1 results"), std::string::npos) << r.out;
}

TEST(ValidateCli, EmptySelectionIsSuccess) {
  const Result r = run("validate --json --filter no-such-case");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(r.out).at("total").get<int>(), 0);
}

}  // namespace
