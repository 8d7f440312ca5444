#include "tarsus/env/gravel/gravel_params.hpp"

#include <cmath>
#include <sstream>
#include <toml++/toml.h>

#include "tarsus/core/error.hpp"
#include "tarsus/core/file_io.hpp"

namespace tarsus::gravel {
namespace {

struct Range {
  const char* key;
  double GravelParams::*field;
  double lo, hi;
  bool lo_open;
};

// Allowed ranges: wide enough for real gravels and sands at these grain sizes, narrow
// enough that the contact step and the container stay sensible.
constexpr Range kRanges[] = {
    {"diameter_m", &GravelParams::diameter_m, 0.002, 0.03, false},
    {"diameter_spread", &GravelParams::diameter_spread, 0.0, 0.4, false},
    {"density_kg_per_m3", &GravelParams::density_kg_per_m3, 500.0, 8000.0, false},
    {"youngs_modulus_pa", &GravelParams::youngs_modulus_pa, 1e6, 1e10, false},
    {"poisson_ratio", &GravelParams::poisson_ratio, 0.0, 0.49, false},
    {"restitution", &GravelParams::restitution, 0.05, 0.95, false},
    {"friction", &GravelParams::friction, 0.0, 2.0, false},
    {"rolling_friction", &GravelParams::rolling_friction, 0.0, 1.0, false},
    {"wall_friction", &GravelParams::wall_friction, 0.0, 2.0, false},
    {"time_step_s", &GravelParams::time_step_s, 0.0, 1e-3, false},
};

std::string range_text(const Range& r) {
  return std::string(r.lo_open ? "(" : "[") + format_number(r.lo) + ", " + format_number(r.hi) + "]";
}

std::string known_names() {
  std::string s;
  for (const auto& n : gravel_preset_names()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

std::vector<std::string> gravel_preset_names() { return {"gravel-8mm", "gravel-8mm-graded"}; }

GravelParams gravel_preset(const std::string& name, const std::string& source) {
  GravelParams p;  // defaults are gravel-8mm (DESIGN §3)
  p.source = "DESIGN §3: 8 mm spheres, 2650 kg/m³, μ 0.6, e 0.3; E softened to 5e7 Pa "
             "(REFERENCES, Gravel); μ_r for a 30–45° angle of repose";
  if (name == "gravel-8mm") return p;
  if (name == "gravel-8mm-graded") {
    p.name = name;
    p.diameter_spread = 0.2;
    p.source = "gravel-8mm with diameters uniform in 6.4–9.6 mm";
    return p;
  }
  throw InputError(source, "material",
                   "unknown gravel preset '" + name + "'; known: " + known_names() +
                       " (or a path to a .toml file)");
}

void validate_gravel(const GravelParams& p, const std::string& source) {
  for (const Range& r : kRanges) {
    const double v = p.*(r.field);
    const bool ok = std::isfinite(v) && (r.lo_open ? v > r.lo : v >= r.lo) && v <= r.hi;
    if (!ok)
      throw InputError(source, r.key,
                       "value " + format_number(v) + " outside the allowed range " + range_text(r));
  }
}

GravelParams gravel_from_toml(const std::string& text, const std::string& source) {
  toml::table t;
  try {
    t = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << "TOML syntax error at line " << e.source().begin.line << ": " << e.description();
    throw InputError(source, "", os.str());
  }
  GravelParams p;
  bool have_base = false;
  if (const toml::node* b = t.get("base")) {
    const auto s = b->value<std::string>();
    if (!s) throw InputError(source, "base", "must be a string naming a preset: " + known_names());
    p = gravel_preset(*s, source);
    have_base = true;
  }
  for (auto&& [key, node] : t) {
    const std::string k(key.str());
    (void)node;
    if (k == "base" || k == "name" || k == "source" || k == "seed") continue;
    bool known = false;
    for (const Range& r : kRanges) known = known || k == r.key;
    if (!known) {
      std::string allowed = "base, name, source, seed";
      for (const Range& r : kRanges) allowed += std::string(", ") + r.key;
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
  if (const toml::node* n = t.get("seed")) {
    const auto v = n->value<std::int64_t>();
    if (!v || *v < 0) throw InputError(source, "seed", "must be a non-negative integer");
    p.seed = std::uint64_t(*v);
  }
  for (const Range& r : kRanges) {
    const toml::node* n = t.get(r.key);
    if (!n) {
      if (!have_base && std::string(r.key) != "time_step_s")
        throw InputError(source, r.key,
                         "missing (give it, allowed range " + range_text(r) +
                             ", or name a preset with base = \"...\")");
      continue;
    }
    if (!n->is_number()) throw InputError(source, r.key, "must be a number in " + range_text(r));
    p.*(r.field) = n->value<double>().value();
  }
  validate_gravel(p, source);
  return p;
}

GravelParams load_gravel_file(const std::string& path) {
  return gravel_from_toml(read_text_file(path), path);
}

GravelParams resolve_gravel(const std::string& s, const std::string& source) {
  const bool is_file = s.find('/') != std::string::npos ||
                       (s.size() > 5 && s.compare(s.size() - 5, 5, ".toml") == 0);
  return is_file ? load_gravel_file(s) : gravel_preset(s, source);
}

std::string gravel_to_toml(const GravelParams& p) {
  std::ostringstream os;
  os << "# Gravel DEM parameters (docs/gravel.md). SI units.\n";
  os << "name = \"" << p.name << "\"\n";
  os << "source = \"" << p.source << "\"\n";
  os << "seed = " << p.seed << "\n";
  for (const Range& r : kRanges) os << r.key << " = " << format_number(p.*(r.field)) << "\n";
  return os.str();
}

std::string gravel_key_text(const GravelParams& p) {
  std::ostringstream os;
  os << "seed=" << p.seed;
  for (const Range& r : kRanges) os << ";" << r.key << "=" << format_number(p.*(r.field));
  return os.str();
}

DemMaterial dem_material(const GravelParams& p) {
  DemMaterial m;
  m.density_kg_per_m3 = p.density_kg_per_m3;
  m.youngs_modulus_pa = p.youngs_modulus_pa;
  m.poisson_ratio = p.poisson_ratio;
  m.restitution = p.restitution;
  m.friction = p.friction;
  m.rolling_friction = p.rolling_friction;
  m.wall_friction = p.wall_friction;
  return m;
}

}  // namespace tarsus::gravel
