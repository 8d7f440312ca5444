#include "tarsus/core/error.hpp"
#include "tarsus/run/objective.hpp"
#include "tarsus/env/registry.hpp"
#include "tarsus/run/shape_target_objective.hpp"
#include "tarsus/run/stride_objective.hpp"

namespace tarsus::run {

void ObjectiveRegistry::add(ObjectiveEntry entry) { entries_.push_back(std::move(entry)); }

const ObjectiveEntry* ObjectiveRegistry::find(const std::string& name) const {
  for (const auto& e : entries_)
    if (e.name == name) return &e;
  return nullptr;
}

std::vector<std::string> ObjectiveRegistry::names() const {
  std::vector<std::string> n;
  for (const auto& e : entries_) n.push_back(e.name);
  return n;
}

const ObjectiveEntry& ObjectiveRegistry::get(const std::string& name, const std::string& source,
                                             const std::string& field) const {
  if (const ObjectiveEntry* e = find(name)) return *e;
  std::string list;
  for (const auto& e : entries_) list += (list.empty() ? "" : ", ") + e.name;
  throw InputError(source, field,
                   "environment '" + name + "' is not available in this build (available: " +
                       (list.empty() ? "none" : list) + ")");
}

namespace {
ObjectiveRegistry make_builtin() {
  ObjectiveRegistry r;
  // Every environment model: one stride per genome (run/stride_objective.hpp).
  for (const std::string& env : environment_names()) {
    r.add({env, "one stride of the leg through the " + env + " environment (sim/evaluate)", true,
           [env](const std::string& config_toml, const std::string& source) {
             return make_stride_objective_factory(env, config_toml, source);
           }});
  }
  r.add({"shape-target",
         "demo/test objective, not an environment: voxel mismatch to a target rod shape",
         false, [](const std::string&, const std::string&) -> ObjectiveFactory {
           return [] { return std::make_unique<ShapeTargetObjective>(); };
         }});
  return r;
}
}  // namespace

const ObjectiveRegistry& builtin_objectives() {
  static const ObjectiveRegistry registry = make_builtin();
  return registry;
}

}  // namespace tarsus::run
