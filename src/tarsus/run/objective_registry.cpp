#include "tarsus/core/error.hpp"
#include "tarsus/run/objective.hpp"
#include "tarsus/run/shape_target_objective.hpp"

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
  // Environments: the soil, gravel and fluid stride evaluations register here once they
  // exist (sim/). Until then `--env soil` fails with "not available" (exit 2).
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
