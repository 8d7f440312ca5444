#pragma once
// A run's configuration (TOML; every field documented in configs/default.toml).
// Sections read here: [run], [ga], [genome], [output], [experiment]. Sections [robot],
// [gait], [env] and [fea] belong to robot/, env/ and the stride objective: they are kept
// verbatim (re-serialised) and handed to the objective; [provenance] is written by tarsus
// and ignored when read.
// Unknown sections or keys, wrong types and out-of-range values throw
// InputError(file, "section.key", "value ... allowed ...").
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "tarsus/evo/ga_config.hpp"

namespace tarsus::run {

inline constexpr int kStoreSchemaVersion = 1;

struct RunConfig {
  // [run]
  std::uint64_t seed = 1;
  std::string env = "soil";
  int threads = 0;  // 0 = all cores
  // [ga] and [genome]
  evo::GaConfig ga;
  // [output]
  std::string out_dir = "runs/evolve";
  std::string legs = "best";        // "best": best leg per generation + final population; "none"
  std::string legs_format = "stl";  // "stl" or "obj"
  // [experiment] (tarsus experiment)
  int repeats = 10;
  std::vector<std::string> environments = {"soil", "gravel", "fluid"};
  // generations = { soil = 100 }: environments that run another number of generations
  // than [ga] generations (their costs differ 50–1000×); the others use ga.generations.
  std::map<std::string, int> env_generations;
  int generations_for(const std::string& env) const;
  // [robot], [gait], [env], [fea] as TOML text.
  std::string passthrough_toml;
};

RunConfig config_from_toml(const std::string& text, const std::string& source);
RunConfig load_config(const std::string& path);
// Range checks on everything (also after command-line overrides).
void validate(const RunConfig& c, const std::string& source);
// The complete configuration, every field explicit, plus a [provenance] section with the
// tarsus version, genome format and store schema. config_from_toml(config_to_toml(c)) == c.
std::string config_to_toml(const RunConfig& c);

}  // namespace tarsus::run
