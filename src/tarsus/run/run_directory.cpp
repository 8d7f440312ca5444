#include "tarsus/run/run_directory.hpp"

#include "tarsus/core/error.hpp"
#include "tarsus/core/file_io.hpp"

namespace tarsus::run {

namespace fs = std::filesystem;

namespace {

// legs/ and the folders above it; InputError on `flag` when it cannot be created.
void make_legs_folder(const RunDirectory& dir, const std::string& flag) {
  std::error_code ec;
  fs::create_directories(dir.legs_path(), ec);
  if (ec) throw InputError(flag, "", "cannot create '" + dir.legs_path().string() + "': " + ec.message());
}

}  // namespace

RunDirectory create_run_directory(const fs::path& root, const RunConfig& config,
                                  const std::string& flag) {
  RunDirectory dir{root};
  if (dir.has_store())
    throw InputError(flag, "", "run directory '" + root.string() +
                                   "' already holds a run; use --resume to continue it or choose "
                                   "another directory");
  std::error_code ec;
  if (fs::exists(root, ec) && !fs::is_directory(root, ec))
    throw InputError(flag, "", "'" + root.string() + "' exists and is not a directory");
  make_legs_folder(dir, flag);
  write_file_atomic(dir.config_path(), config_to_toml(config));
  return dir;
}

RunConfig load_run_config(const RunDirectory& dir, const std::string& flag) {
  if (!fs::exists(dir.config_path()) || !dir.has_store())
    throw InputError(flag, "", "'" + dir.root.string() +
                                   "' is not a run directory (no config.toml and experiment.sqlite)");
  return load_config(dir.config_path().string());
}

void ensure_legs_folder(const RunDirectory& dir, const RunConfig& config, const std::string& flag) {
  if (config.legs != "none") make_legs_folder(dir, flag);
}

void save_run_config(const RunDirectory& dir, const RunConfig& config) {
  write_file_atomic(dir.config_path(), config_to_toml(config));
}

}  // namespace tarsus::run
