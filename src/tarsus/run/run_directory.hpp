#pragma once
// The run directory (DESIGN §7, docs/run-directory.md):
//   RUN_DIR/config.toml        the exact configuration used (every field, versions)
//   RUN_DIR/experiment.sqlite  the experiment store
//   RUN_DIR/legs/              STL/OBJ of the best leg per generation and the final population
#include <filesystem>
#include <string>

#include "tarsus/run/run_config.hpp"

namespace tarsus::run {

struct RunDirectory {
  std::filesystem::path root;
  std::filesystem::path config_path() const { return root / "config.toml"; }
  std::filesystem::path store_path() const { return root / "experiment.sqlite"; }
  std::filesystem::path legs_path() const { return root / "legs"; }
  bool has_store() const { return std::filesystem::exists(store_path()); }
};

// A fresh run: refuses (InputError on `flag`) a directory that already holds a store,
// then creates the folders and writes config.toml atomically.
RunDirectory create_run_directory(const std::filesystem::path& root, const RunConfig& config,
                                  const std::string& flag);
// An existing run: loads its config.toml (InputError when missing).
RunConfig load_run_config(const RunDirectory& dir, const std::string& flag);
// An existing run about to continue: creates legs/ again when the configuration writes
// legs and the folder is gone (a directory restored from a checkpoint, or copied without
// it), so the first leg written does not fail hours into the resumed run. InputError on
// `flag` when it cannot be created.
void ensure_legs_folder(const RunDirectory& dir, const RunConfig& config, const std::string& flag);
// Rewrites config.toml (e.g. after extending generations on resume).
void save_run_config(const RunDirectory& dir, const RunConfig& config);

}  // namespace tarsus::run
