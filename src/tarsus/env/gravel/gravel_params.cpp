#include "tarsus/env/gravel/gravel_params.hpp"

#include <cmath>
#include <sstream>

#include "tarsus/core/error.hpp"
#include "tarsus/core/file_io.hpp"
#include "tarsus/env/preset_toml.hpp"

namespace tarsus::gravel {
namespace {

using Range = PresetField<GravelParams>;

// Allowed ranges: wide enough for real gravels and sands at these grain sizes, narrow
// enough that the contact step and the container stay sensible.
const Range kRanges[] = {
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
             "(REFERENCES, Gravel); μ_r 0.5: angle of repose 39.6° (pour test, docs/gravel.md)";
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
  check_preset_ranges<GravelParams>(p, kRanges, source);
}

GravelParams gravel_from_toml(const std::string& text, const std::string& source) {
  const auto read_seed = [&source](const toml::table& t, GravelParams& p) {
    if (const toml::node* n = t.get("seed")) {
      const auto v = n->value<std::int64_t>();
      if (!v || *v < 0) throw InputError(source, "seed", "must be a non-negative integer");
      p.seed = std::uint64_t(*v);
    }
  };
  // time_step_s may be left out: the contact step is then derived from the stiffness.
  GravelParams p = read_preset_table<GravelParams>(parse_preset_toml(text, source), source,
                                                   kRanges, {"seed"}, known_names(),
                                                   gravel_preset, read_seed, {"time_step_s"});
  validate_gravel(p, source);
  return p;
}

GravelParams load_gravel_file(const std::string& path) {
  return gravel_from_toml(read_text_file(path), path);
}

GravelParams resolve_gravel(const std::string& s, const std::string& source) {
  return names_preset_file(s) ? load_gravel_file(s) : gravel_preset(s, source);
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
