#include "tarsus/fea/loads_file.hpp"

#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "tarsus/core/error.hpp"
#include "tarsus/core/file_io.hpp"

namespace tarsus::fea {

namespace {

// A TOML float (shortest round-trip digits, always with a '.' or an exponent).
std::string num(double v) {
  std::string s = format_number(v);
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string vec(const Vec3& v) { return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]"; }

class Reader {
 public:
  Reader(const toml::table& t, std::string source, std::string prefix)
      : t_(t), source_(std::move(source)), prefix_(std::move(prefix)) {}

  void known(const std::set<std::string>& keys) const {
    for (const auto& [k, v] : t_) {
      (void)v;
      if (keys.count(std::string(k.str()))) continue;
      std::string list;
      for (const auto& key : keys) list += (list.empty() ? "" : ", ") + key;
      throw InputError(source_, prefix_ + std::string(k.str()), "unknown key (allowed: " + list + ")");
    }
  }

  double number(const std::string& key, double lo, double hi, bool required, double fallback = 0.0) const {
    const toml::node* n = t_.get(key);
    if (n == nullptr) {
      if (required) throw InputError(source_, prefix_ + key, "missing (a number in " + range(lo, hi) + ")");
      return fallback;
    }
    const std::optional<double> v = n->value<double>();
    if (!n->is_number() || !v) throw InputError(source_, prefix_ + key, "must be a number in " + range(lo, hi));
    if (!(std::isfinite(*v) && *v >= lo && *v <= hi))
      throw InputError(source_, prefix_ + key, "value " + format_number(*v) + " outside " + range(lo, hi));
    return *v;
  }

  std::int64_t integer(const std::string& key, std::int64_t lo, std::int64_t hi) const {
    const toml::node* n = t_.get(key);
    if (n == nullptr) return 0;
    if (!n->is_integer())
      throw InputError(source_, prefix_ + key,
                       "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    const std::int64_t v = *n->value<std::int64_t>();
    if (v < lo || v > hi)
      throw InputError(source_, prefix_ + key,
                       "value " + std::to_string(v) + " outside [" + std::to_string(lo) + ", " +
                           std::to_string(hi) + "]");
    return v;
  }

  std::string string(const std::string& key, bool required) const {
    const toml::node* n = t_.get(key);
    if (n == nullptr) {
      if (required) throw InputError(source_, prefix_ + key, "missing (a string)");
      return {};
    }
    if (!n->is_string()) throw InputError(source_, prefix_ + key, "must be a string");
    return *n->value<std::string>();
  }

  Vec3 vector(const std::string& key, double max_norm, bool unit) const {
    const toml::node* n = t_.get(key);
    const std::string what = "an array of 3 finite numbers [x, y, z]";
    if (n == nullptr) throw InputError(source_, prefix_ + key, "missing (" + what + ")");
    const toml::array* a = n->as_array();
    if (a == nullptr || a->size() != 3) throw InputError(source_, prefix_ + key, "must be " + what);
    Vec3 v;
    for (int i = 0; i < 3; ++i) {
      const toml::node& e = *a->get(static_cast<std::size_t>(i));
      const std::optional<double> x = e.value<double>();
      if (!e.is_number() || !x || !std::isfinite(*x))
        throw InputError(source_, prefix_ + key + "[" + std::to_string(i) + "]", "must be a finite number");
      v[i] = *x;
    }
    if (v.norm() > max_norm)
      throw InputError(source_, prefix_ + key, "magnitude " + format_number(v.norm()) + " above " + format_number(max_norm));
    if (unit) {
      if (!(v.norm() > 1e-9)) throw InputError(source_, prefix_ + key, "must not be the zero vector (a direction)");
      v.normalize();
    }
    return v;
  }

 private:
  static std::string range(double lo, double hi) { return "[" + format_number(lo) + ", " + format_number(hi) + "]"; }
  const toml::table& t_;
  std::string source_;
  std::string prefix_;
};

}  // namespace

std::string loads_to_toml(const StoredLoads& s) {
  const EnvironmentLoads& l = s.loads;
  const LoadsProvenance& p = s.provenance;
  std::ostringstream o;
  o << "# FEA loads of environment '" << l.environment << "', preset '" << s.preset
    << "' (docs/fea.md). Design value =\n# safety_factor × the " << format_number(p.percentile)
    << "th percentile of the per-stride peaks over " << p.legs << " random legs.\n"
    << "# Vectors in the leg's grid frame (y down the leg). Do not edit by hand; regenerate:\n"
    << "#   " << p.command << "\n"
    << "environment = " << quote(l.environment) << "\n"
    << "preset = " << quote(s.preset) << "\n"
    << "contact_pressure_pa = " << num(l.contact_pressure_pa) << "\n"
    << "pressure_direction = " << vec(l.pressure_direction) << "\n"
    << "immersion_depth_m = " << num(l.immersion_depth_m) << "\n"
    << "peak_foot_force_n = " << vec(l.peak_foot_force_n) << "\n\n"
    << "[provenance]\n"
    << "legs = " << p.legs << "\n"
    << "seed = " << p.seed << "\n"
    << "percentile = " << num(p.percentile) << "\n"
    << "safety_factor = " << num(p.safety_factor) << "\n"
    << "contact_pressure_percentile_pa = " << num(p.contact_pressure_percentile_pa) << "\n"
    << "peak_foot_force_percentile_n = " << num(p.peak_foot_force_percentile_n) << "\n"
    << "pressure_source = " << quote(p.pressure_source) << "\n"
    << "stride_steps = " << p.stride_steps << "\n"
    << "screened_legs = " << p.screened_legs << "\n"
    << "screen_rejected = " << p.screen_rejected << "\n"
    << "date_utc = " << quote(p.date_utc) << "\n"
    << "tool_version = " << quote(p.tool_version) << "\n"
    << "command = " << quote(p.command) << "\n";
  return o.str();
}

StoredLoads loads_from_toml(const std::string& text, const std::string& source) {
  toml::table t;
  try {
    t = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw InputError(source, "line " + std::to_string(e.source().begin.line), std::string(e.description()));
  }
  const Reader r(t, source, "");
  r.known({"environment", "preset", "contact_pressure_pa", "pressure_direction", "immersion_depth_m",
           "peak_foot_force_n", "provenance"});
  StoredLoads s;
  EnvironmentLoads& l = s.loads;
  l.environment = r.string("environment", true);
  if (l.environment.empty()) throw InputError(source, "environment", "must not be empty");
  s.preset = r.string("preset", false);
  l.contact_pressure_pa = r.number("contact_pressure_pa", 0.0, 1e10, true);
  l.pressure_direction = r.vector("pressure_direction", 1e6, true);
  l.immersion_depth_m = r.number("immersion_depth_m", 0.0, 10.0, true);
  l.peak_foot_force_n = r.vector("peak_foot_force_n", 1e7, false);

  LoadsProvenance& p = s.provenance;
  p.preset = s.preset;
  if (const toml::node* n = t.get("provenance")) {
    const toml::table* pt = n->as_table();
    if (pt == nullptr) throw InputError(source, "provenance", "must be a table [provenance]");
    const Reader q(*pt, source, "provenance.");
    q.known({"legs", "seed", "percentile", "safety_factor", "contact_pressure_percentile_pa",
             "peak_foot_force_percentile_n", "pressure_source", "stride_steps", "screened_legs",
             "screen_rejected", "date_utc", "tool_version", "command"});
    p.legs = static_cast<int>(q.integer("legs", 0, 1000000));
    p.seed = static_cast<std::uint64_t>(q.integer("seed", 0, std::numeric_limits<std::int64_t>::max()));
    p.percentile = q.number("percentile", 0.0, 100.0, false);
    p.safety_factor = q.number("safety_factor", 1.0, 100.0, false, 1.0);
    p.contact_pressure_percentile_pa = q.number("contact_pressure_percentile_pa", 0.0, 1e10, false);
    p.peak_foot_force_percentile_n = q.number("peak_foot_force_percentile_n", 0.0, 1e7, false);
    p.pressure_source = q.string("pressure_source", false);
    p.stride_steps = static_cast<int>(q.integer("stride_steps", 0, 100000000));
    p.screened_legs = static_cast<int>(q.integer("screened_legs", 0, 1000000));
    p.screen_rejected = static_cast<int>(q.integer("screen_rejected", 0, 1000000));
    p.date_utc = q.string("date_utc", false);
    p.tool_version = q.string("tool_version", false);
    p.command = q.string("command", false);
  }
  l.provenance = p.command.empty() ? "file " + source
                                   : "file " + source + " (" + p.command + ", " + p.date_utc + ")";
  return s;
}

StoredLoads load_loads_file(const std::string& path) { return loads_from_toml(read_text_file(path), path); }

}  // namespace tarsus::fea
