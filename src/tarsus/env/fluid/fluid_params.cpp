#include "tarsus/env/fluid/fluid_params.hpp"

#include <cmath>
#include <sstream>

#include "tarsus/core/error.hpp"
#include "tarsus/core/file_io.hpp"
#include "tarsus/env/preset_toml.hpp"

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

using Range = PresetField<FluidParams>;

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
    {"active_margin_m", &FluidParams::active_margin_m, 0.0, 10.0, false, " m (0: whole tank)"},
};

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
  check_preset_ranges<FluidParams>(p, kRanges, source);
  if (p.max_iterations != std::floor(p.max_iterations))
    throw InputError(source, "max_iterations",
                     "value " + format_number(p.max_iterations) + " must be a whole number");
}

FluidParams fluid_from_toml(const std::string& text, const std::string& source) {
  FluidParams p = read_preset_table<FluidParams>(parse_preset_toml(text, source), source, kRanges,
                                                 {}, known_names(), fluid_preset);
  validate_fluid(p, source);
  return p;
}

FluidParams load_fluid_file(const std::string& path) {
  return fluid_from_toml(read_text_file(path), path);
}

FluidParams resolve_fluid(const std::string& s, const std::string& source) {
  return names_preset_file(s) ? load_fluid_file(s) : fluid_preset(s, source);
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
