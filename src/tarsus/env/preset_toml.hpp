#pragma once
// The shared reader for material presets in TOML (soil, gravel and fluid parameters).
// A file gives every ranged number, or names a preset with `base = "<preset>"` and
// overrides some; `name` and `source` are optional strings; any other key is refused.
// Each model keeps its own table of ranged fields and reads its few non-numeric keys
// (e.g. `seed`, `lateral_resistance`) in the `read_extras` callback.
#include <cmath>
#include <functional>
#include <span>
#include <string>
#include <toml++/toml.h>
#include <vector>

#include "tarsus/core/error.hpp"

namespace tarsus {

template <class P>
struct PresetField {
  const char* key;
  double P::*field;
  double lo, hi;
  bool lo_open;  // (lo, hi] instead of [lo, hi]
  const char* unit = "";
};

// "[lo, hi] unit" or "(lo, hi] unit".
std::string preset_range_text(double lo, double hi, bool lo_open, const char* unit);
// Parses TOML; a syntax error becomes InputError(source, "", "TOML syntax error at line …").
toml::table parse_preset_toml(const std::string& text, const std::string& source);
// True when a --material style argument names a file (has a '/' or ends in .toml).
bool names_preset_file(const std::string& name_or_file);

template <class P>
std::string preset_range_text(const PresetField<P>& f) {
  return preset_range_text(f.lo, f.hi, f.lo_open, f.unit);
}

// Every ranged field finite and inside its range, else InputError naming the key.
template <class P>
void check_preset_ranges(const P& p, std::span<const PresetField<P>> fields,
                         const std::string& source) {
  for (const auto& f : fields) {
    const double v = p.*(f.field);
    const bool ok = std::isfinite(v) && (f.lo_open ? v > f.lo : v >= f.lo) && v <= f.hi;
    if (!ok)
      throw InputError(source, f.key,
                       "value " + format_number(v) + " outside the allowed range " +
                           preset_range_text(f));
  }
}

// Reads a parsed preset table into a P: `base` (via preset(name, source)), unknown keys,
// `name`, `source`, then read_extras(t, p), then the ranged numbers. Without `base` every
// ranged key must be present except those in may_be_missing. Range checks are left to
// the caller's validate function.
template <class P>
P read_preset_table(const toml::table& t, const std::string& source,
                    std::span<const PresetField<P>> fields,
                    const std::vector<std::string>& extra_keys, const std::string& known_names,
                    const std::function<P(const std::string&, const std::string&)>& preset,
                    const std::function<void(const toml::table&, P&)>& read_extras = {},
                    const std::vector<std::string>& may_be_missing = {}) {
  P p;
  bool have_base = false;
  if (const toml::node* b = t.get("base")) {
    const auto s = b->value<std::string>();
    if (!s) throw InputError(source, "base", "must be a string naming a preset: " + known_names);
    p = preset(*s, source);
    have_base = true;
  }
  for (auto&& [key, node] : t) {
    (void)node;
    const std::string k(key.str());
    bool known = k == "base" || k == "name" || k == "source";
    for (const auto& e : extra_keys) known = known || k == e;
    for (const auto& f : fields) known = known || k == f.key;
    if (!known) {
      std::string allowed = "base, name, source";
      for (const auto& e : extra_keys) allowed += ", " + e;
      for (const auto& f : fields) allowed += std::string(", ") + f.key;
      throw InputError(source, k, "unknown key; allowed: " + allowed);
    }
  }
  if (const toml::node* n = t.get("name")) {
    const auto s = n->value<std::string>();
    if (!s || s->empty()) throw InputError(source, "name", "must be a non-empty string");
    p.name = *s;
  } else if (!have_base) {
    p.name = source;
  }
  if (const toml::node* n = t.get("source")) {
    const auto s = n->value<std::string>();
    if (!s) throw InputError(source, "source", "must be a string");
    p.source = *s;
  } else {
    p.source = "user file " + source;
  }
  if (read_extras) read_extras(t, p);
  for (const auto& f : fields) {
    const toml::node* n = t.get(f.key);
    if (!n) {
      bool optional = have_base;
      for (const auto& m : may_be_missing) optional = optional || m == f.key;
      if (!optional)
        throw InputError(source, f.key,
                         "missing (give it, allowed range " + preset_range_text(f) +
                             ", or name a preset with base = \"...\")");
      continue;
    }
    if (!n->is_number())
      throw InputError(source, f.key, "must be a number in " + preset_range_text(f));
    p.*(f.field) = n->value<double>().value();
  }
  return p;
}

}  // namespace tarsus
