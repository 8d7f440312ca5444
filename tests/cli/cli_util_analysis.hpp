#pragma once
// Shared by the cross / compare / report CLI tests: run the built binary, make small
// shape-target runs (the cheap demo objective) in a temp folder.
#include <sys/wait.h>

#include "cli_util.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace tarsus::cli_test {

namespace fs = std::filesystem;

using tarsus::cli_test::Result;
using tarsus::cli_test::run;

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
