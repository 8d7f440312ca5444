#pragma once
// What the evaluator calls: an Objective scores one genome and returns an EvaluationRecord.
// Objectives are registered by environment name (STYLE 6) and built per worker thread from
// the run's configuration text, so no environment state is ever shared between threads.
//
// To add an environment (e.g. "soil"): implement Objective in its module (sim/), then add
// one entry to register_builtin_objectives() in objective_registry.cpp.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "tarsus/core/rng.hpp"
#include "tarsus/genome/genome.hpp"
#include "tarsus/sim/evaluation_record.hpp"

namespace tarsus::run {

// Where an evaluation sits in a run; an objective that needs randomness draws it from
// rng() so results depend on (seed, generation, individual) only.
struct EvalContext {
  std::uint64_t seed = 0;
  int repeat = 0;
  int generation = 0;
  int individual = 0;
  static constexpr std::uint64_t kEvaluationPurpose = 4;
  Rng rng() const {
    return Rng(seed, static_cast<std::uint64_t>(generation),
               static_cast<std::uint64_t>(individual), kEvaluationPurpose);
  }
};

class Objective {
 public:
  virtual ~Objective() = default;
  // May throw: the evaluator turns any exception into a rejection carrying its message.
  virtual EvaluationRecord evaluate(const Genome& genome, const EvalContext& ctx) const = 0;
  // True when one instance may be called from several threads at once. The evaluator
  // still builds one instance per worker; the flag documents the plug-in (pagmo style).
  virtual bool thread_safe() const { return false; }
};

// Builds a fresh objective (called once per worker thread).
using ObjectiveFactory = std::function<std::unique_ptr<Objective>()>;

struct ObjectiveEntry {
  std::string name;         // the --env value
  std::string description;  // one line for --help and error messages
  bool is_environment = true;  // false for test/demo objectives
  // Makes a per-worker factory from the run's whole TOML configuration text (the entry
  // reads its own sections: [env], [robot], [gait]). May throw InputError.
  std::function<ObjectiveFactory(const std::string& config_toml, const std::string& source)>
      make;
};

class ObjectiveRegistry {
 public:
  void add(ObjectiveEntry entry);
  const ObjectiveEntry* find(const std::string& name) const;
  std::vector<std::string> names() const;
  // Throws InputError(source, field, "environment 'x' is not available ...; available: ...")
  const ObjectiveEntry& get(const std::string& name, const std::string& source,
                            const std::string& field) const;

 private:
  std::vector<ObjectiveEntry> entries_;
};

// The registry with every objective built into this binary.
const ObjectiveRegistry& builtin_objectives();

}  // namespace tarsus::run
