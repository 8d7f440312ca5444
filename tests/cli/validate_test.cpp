// `tarsus validate`: runs the built binary (TARSUS_BINARY) on a filtered, quick subset.
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

namespace {

struct Result {
  int exit_code = -1;
  std::string out;
};

Result run(const std::string& args) {
  const std::string cmd = std::string("'") + TARSUS_BINARY + "' " + args + " 2>/dev/null";
  Result r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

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
