#include "tarsus/fea/material.hpp"

#include <cmath>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "tarsus/core/error.hpp"
#include "tarsus/core/file_io.hpp"

namespace tarsus::fea {

namespace {

double number_in(const toml::table& t, const std::string& source, const std::string& key,
                 double lo, double hi, bool lo_open, bool hi_open) {
  const toml::node* n = t.get(key);
  if (n == nullptr) throw InputError(source, key, "missing (a number is required)");
  std::optional<double> v = n->value<double>();
  if (!n->is_number() || !v) throw InputError(source, key, "must be a number");
  const double x = *v;
  const bool ok = std::isfinite(x) && (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
  if (!ok) {
    std::ostringstream range;
    range << (lo_open ? "(" : "[") << format_number(lo) << ", " << format_number(hi)
          << (hi_open ? ")" : "]");
    throw InputError(source, key, "value " + format_number(x) + " outside " + range.str());
  }
  return x;
}

}  // namespace

Material material_from_toml(const std::string& text, const std::string& source) {
  toml::table t;
  try {
    t = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream where;
    where << "line " << e.source().begin.line;
    throw InputError(source, where.str(), std::string(e.description()));
  }
  static const std::set<std::string> known{"name", "youngs_modulus_pa", "poisson_ratio",
                                           "tensile_strength_pa", "density_kgpm3"};
  for (const auto& [k, v] : t) {
    if (!known.count(std::string(k.str())))
      throw InputError(source, std::string(k.str()),
                       "unknown key (allowed: name, youngs_modulus_pa, poisson_ratio, "
                       "tensile_strength_pa, density_kgpm3)");
  }
  Material m;
  if (const toml::node* n = t.get("name")) {
    if (!n->is_string()) throw InputError(source, "name", "must be a string");
    m.name = *n->value<std::string>();
  }
  m.youngs_modulus_pa = number_in(t, source, "youngs_modulus_pa", 0.0, 1e13, true, false);
  m.poisson_ratio = number_in(t, source, "poisson_ratio", -1.0, 0.5, true, true);
  m.tensile_strength_pa = number_in(t, source, "tensile_strength_pa", 0.0, 1e11, true, false);
  m.density_kgpm3 = number_in(t, source, "density_kgpm3", 0.0, 1e5, true, false);
  return m;
}

Material load_material(const std::string& path) {
  return material_from_toml(read_text_file(path), path);
}

}  // namespace tarsus::fea
