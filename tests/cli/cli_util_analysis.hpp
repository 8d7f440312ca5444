#pragma once
// Shared by the cross / compare / report CLI tests: run the built binary, make small
// shape-target runs (the cheap demo objective) in a temp folder.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace tarsus::cli_test {

namespace fs = std::filesystem;

struct Result {
  int exit_code = -1;
  std::string out;
};

inline Result run(const std::string& args, bool merge_stderr = false) {
  const std::string cmd =
      std::string("'") + TARSUS_BINARY + "' " + args + (merge_stderr ? " 2>&1" : " 2>/dev/null");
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

inline fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("tarsus_analysis_cli_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A 3-generation shape-target run (population 6) without leg files.
inline fs::path small_run(const fs::path& parent, const std::string& name, int seed) {
  const fs::path cfg = parent / (name + ".toml");
  std::ofstream(cfg) << "[output]\nlegs = \"none\"\n";
  const fs::path out = parent / name;
  run("evolve --env shape-target --generations 3 --population 6 --threads 1 --seed " + std::to_string(seed) +
      " --config '" + cfg.string() + "' --out '" + out.string() + "'");
  return out;
}

}  // namespace tarsus::cli_test
