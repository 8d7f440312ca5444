#include "tarsus/env/fluid/fluid_params.hpp"

#include <cmath>
#include <sstream>
#include <toml++/toml.h>

#include "tarsus/core/error.hpp"
#include "tarsus/core/file_io.hpp"

namespace tarsus::fluid {

namespace {

const std::vector<FluidParams>& presets() {
  static const std::vector<FluidParams> all = [] {
    FluidParams water;
    water.name = "water";
    water.source = "water at 20 °C: ρ0 = 1000 kg/m³, μ = 1.0 mPa·s; d0 = 5 mm (DESIGN §3)";
    FluidParams fine = water;
    fine.name = "water-fine";
    fine.source = "as water, spacing refined 1.5× (d0 = 3.33 mm) for convergence checks";
    fine.spacing_m = 0.005 / 1.5;
    return std::vector<FluidParams>{water, fine};
  }();
  return all;
}

std::string known_names() {
  std::string s;
  for (const auto& p : presets()) s += (s.empty() ? "" : ", ") + p.name;
  return s;
}

struct Range {
  const char* key;
  double FluidParams::*field;
  double lo, hi;
  bool lo_open;
  const char* unit;
};

const Range kRanges[] = {
    {"density_kg_per_m3", &FluidParams::density_kg_per_m3, 100.0, 20000.0, false, " kg/m³"},
    {"viscosity_pa_s", &FluidParams::viscosity_pa_s, 0.0, 100.0, false, " Pa·s"},
    {"artificial_viscosity_m2_per_s", &FluidParams::artificial_viscosity_m2_per_s, 0.0, 1.0,
     false, " m²/s"},
    {"spacing_m", &FluidParams::spacing_m, 0.0005, 0.02, false, " m"},
    {"support_factor", &FluidParams::support_factor, 1.5, 3.0, false, ""},
    {"gravity_mps2", &FluidParams::gravity_mps2, 0.0, 100.0, false, " m/s²"},
    {"cfl", &FluidParams::cfl, 0.0, 1.0, true, ""},
    {"max_dt_s", &FluidParams::max_dt_s, 1e-6, 0.01, false, " s"},
    {"density_tolerance", &FluidParams::density_tolerance, 1e-6, 0.05, false, ""},
    {"divergence_tolerance", &FluidParams::divergence_tolerance, 1e-6, 0.1, false, ""},
    {"max_iterations", &FluidParams::max_iterations, 1.0, 10000.0, false, ""},
    {"boundary_offset", &FluidParams::boundary_offset, 0.0, 1.0, false, " (× spacing)"},
};

std::string range_text(const Range& r) {
  return std::string(r.lo_open ? "(" : "[") + format_number(r.lo) + ", " + format_number(r.hi) +
         "]" + r.unit;
}

std::string allowed_keys() {
  std::string s = "base, name, source";
  for (const Range& r : kRanges) s += std::string(", ") + r.key;
  return s;
}

}  // namespace

std::vector<std::string> fluid_preset_names() {
  std::vector<std::string> names;
  for (const auto& p : presets()) names.push_back(p.name);
  return names;
}

FluidParams fluid_preset(const std::string& name, const std::string& source) {
  for (const auto& p : presets())
    if (p.name == name) return p;
  throw InputError(source, "fluid",
                   "unknown fluid preset '" + name + "'; known presets: " + known_names() +
                       " (or a path to a .toml file)");
}

void validate_fluid(const FluidParams& p, const std::string& source) {
  for (const Range& r : kRanges) {
    const double v = p.*(r.field);
    const bool ok = std::isfinite(v) && (r.lo_open ? v > r.lo : v >= r.lo) && v <= r.hi;
    if (!ok)
      throw InputError(source, r.key,
                       "value " + format_number(v) + " outside the allowed range " + range_text(r));
  }
  if (p.max_iterations != std::floor(p.max_iterations))
    throw InputError(source, "max_iterations",
                     "value " + format_number(p.max_iterations) + " must be a whole number");
}

FluidParams fluid_from_toml(const std::string& text, const std::string& source) {
  toml::table t;
  try {
    t = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << "TOML syntax error at line " << e.source().begin.line << ": " << e.description();
    throw InputError(source, "", os.str());
  }
  FluidParams p;
  bool have_base = false;
  if (const toml::node* b = t.get("base")) {
    const auto s = b->value<std::string>();
    if (!s) throw InputError(source, "base", "must be a string naming a preset: " + known_names());
    p = fluid_preset(*s, source);
    have_base = true;
  }
  for (auto&& [key, node] : t) {
    const std::string k(key.str());
    (void)node;
    if (k == "base" || k == "name" || k == "source") continue;
    bool known = false;
    for (const Range& r : kRanges) known = known || k == r.key;
    if (!known) throw InputError(source, k, "unknown key; allowed: " + allowed_keys());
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
  for (const Range& r : kRanges) {
    const toml::node* n = t.get(r.key);
    if (!n) {
      if (!have_base)
        throw InputError(source, r.key,
                         "missing (give it, allowed range " + range_text(r) +
                             ", or name a preset with base = \"...\")");
      continue;
    }
    if (!n->is_number()) throw InputError(source, r.key, "must be a number in " + range_text(r));
    p.*(r.field) = n->value<double>().value();
  }
  validate_fluid(p, source);
  return p;
}

FluidParams load_fluid_file(const std::string& path) {
  return fluid_from_toml(read_text_file(path), path);
}

FluidParams resolve_fluid(const std::string& s, const std::string& source) {
  const bool is_file = s.find('/') != std::string::npos ||
                       (s.size() > 5 && s.compare(s.size() - 5, 5, ".toml") == 0);
  return is_file ? load_fluid_file(s) : fluid_preset(s, source);
}

std::string fluid_to_toml(const FluidParams& p) {
  std::ostringstream os;
  os << "# SPH water model parameters (docs/fluid.md). SI units.\n";
  os << "name = \"" << p.name << "\"\n";
  os << "source = \"" << p.source << "\"\n";
  for (const Range& r : kRanges) os << r.key << " = " << format_number(p.*(r.field)) << "\n";
  return os.str();
}

}  // namespace tarsus::fluid
