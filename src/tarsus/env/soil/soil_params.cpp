#include "tarsus/env/soil/soil_params.hpp"

#include <cmath>
#include <sstream>

#include "tarsus/core/error.hpp"
#include "tarsus/core/file_io.hpp"
#include "tarsus/env/preset_toml.hpp"

namespace tarsus::soil {

namespace {

// Wong, Theory of Ground Vehicles (REFERENCES.md, Soil): n, k_c, k_φ, c, φ. Wong's table has
// no K, K_e, R: K = 0.01 m and R = 3e4 Pa·s/m are Chrono's SCM defaults; K_e = 2e8 Pa/m is
// Chrono's "mid" value, 20–200× the Bekker secant stiffness at 10 mm sinkage, so the elastic
// rebound stays small. Densities are typical bulk values (chosen; only the lateral term uses them).
SoilParams make(const char* name, const char* source, double n, double kc, double kphi,
                double c, double phi, double k, double ke, double r, double rho) {
  SoilParams p;
  p.name = name;
  p.source = source;
  p.n = n;
  p.k_c = kc;
  p.k_phi = kphi;
  p.cohesion_pa = c;
  p.friction_angle_deg = phi;
  p.shear_modulus_m = k;
  p.elastic_modulus_pa_per_m = ke;
  p.damping_pa_s_per_m = r;
  p.density_kg_per_m3 = rho;
  return p;
}

const std::vector<SoilParams>& presets() {
  static const std::vector<SoilParams> all = {
      make("dry-sand", "Wong, Theory of Ground Vehicles; K, K_e, R chosen (Chrono SCM)", 1.1,
           0.99e3, 1528.43e3, 1.04e3, 28.0, 0.01, 2e8, 3e4, 1600.0),
      make("sandy-loam", "Wong, Theory of Ground Vehicles (15 % moisture); K, K_e, R chosen", 0.7,
           5.27e3, 1515.04e3, 1.72e3, 29.0, 0.01, 2e8, 3e4, 1600.0),
      make("clay", "Wong, Theory of Ground Vehicles (clayey soil); K, K_e, R chosen", 0.5,
           13.19e3, 692.15e3, 4.14e3, 13.0, 0.01, 2e8, 3e4, 1800.0),
      make("lete-sand", "Wong, Theory of Ground Vehicles; K, K_e, R from Chrono's LETE preset", 0.79,
           102e3, 5301e3, 1.3e3, 31.1, 0.012, 4e8, 3e4, 1600.0),
      make("chrono-soft", "Project Chrono SCMTerrain demo, soft soil", 1.1, 0.0, 0.2e6, 0.0, 30.0,
           0.01, 4e7, 3e4, 1500.0),
      make("chrono-mid", "Project Chrono SCMTerrain demo, mid soil", 1.1, 0.0, 2e6, 0.0, 30.0,
           0.01, 2e8, 3e4, 1600.0),
  };
  return all;
}

std::string known_names() {
  std::string s;
  for (const auto& p : presets()) s += (s.empty() ? "" : ", ") + p.name;
  return s;
}

using Range = PresetField<SoilParams>;

const Range kRanges[] = {
    {"n", &SoilParams::n, 0.0, 2.0, true, ""},
    {"k_c", &SoilParams::k_c, -1e7, 1e9, false, " N/m^(n+1)"},
    {"k_phi", &SoilParams::k_phi, 0.0, 1e10, false, " N/m^(n+2)"},
    {"cohesion_pa", &SoilParams::cohesion_pa, 0.0, 1e6, false, " Pa"},
    {"friction_angle_deg", &SoilParams::friction_angle_deg, 0.0, 60.0, false, " deg"},
    {"shear_modulus_m", &SoilParams::shear_modulus_m, 0.0, 1.0, true, " m"},
    {"elastic_modulus_pa_per_m", &SoilParams::elastic_modulus_pa_per_m, 1e4, 1e11, false, " Pa/m"},
    {"damping_pa_s_per_m", &SoilParams::damping_pa_s_per_m, 0.0, 1e8, false, " Pa·s/m"},
    {"density_kg_per_m3", &SoilParams::density_kg_per_m3, 100.0, 5000.0, false, " kg/m³"},
};

}  // namespace

std::vector<std::string> soil_preset_names() {
  std::vector<std::string> names;
  for (const auto& p : presets()) names.push_back(p.name);
  return names;
}

SoilParams soil_preset(const std::string& name, const std::string& source) {
  for (const auto& p : presets())
    if (p.name == name) return p;
  throw InputError(source, "soil",
                   "unknown soil preset '" + name + "'; known presets: " + known_names() +
                       " (or a path to a .toml file)");
}

void validate_soil(const SoilParams& p, const std::string& source) {
  check_preset_ranges<SoilParams>(p, kRanges, source);
  // The Bekker modulus must stay positive for patches down to b = 5 mm.
  if (p.k_c / 0.005 + p.k_phi <= 0.0)
    throw InputError(source, "k_c",
                     "value " + format_number(p.k_c) + " makes k_c/b + k_phi <= 0 for b = 5 mm "
                     "(need k_c > -0.005·k_phi = " + format_number(-0.005 * p.k_phi) + ")");
}

SoilParams soil_from_toml(const std::string& text, const std::string& source) {
  const auto read_lateral = [&source](const toml::table& t, SoilParams& p) {
    if (const toml::node* n = t.get("lateral_resistance")) {
      if (!n->is_boolean()) throw InputError(source, "lateral_resistance", "must be true or false");
      p.lateral_resistance = n->value<bool>().value();
    }
  };
  SoilParams p = read_preset_table<SoilParams>(parse_preset_toml(text, source), source, kRanges,
                                               {"lateral_resistance"}, known_names(),
                                               soil_preset, read_lateral);
  validate_soil(p, source);
  return p;
}

SoilParams load_soil_file(const std::string& path) {
  return soil_from_toml(read_text_file(path), path);
}

SoilParams resolve_soil(const std::string& name_or_file, const std::string& source) {
  return names_preset_file(name_or_file) ? load_soil_file(name_or_file)
                                          : soil_preset(name_or_file, source);
}

std::string soil_to_toml(const SoilParams& p) {
  std::ostringstream os;
  os.precision(17);
  os << "# Soil Contact Model parameters (docs/soil.md). SI units, Bekker p = (k_c/b + k_phi)*z^n.\n";
  os << "name = \"" << p.name << "\"\n";
  os << "source = \"" << p.source << "\"\n";
  for (const Range& r : kRanges) os << r.key << " = " << format_number(p.*(r.field)) << "\n";
  os << "lateral_resistance = " << (p.lateral_resistance ? "true" : "false") << "\n";
  return os.str();
}

}  // namespace tarsus::soil
