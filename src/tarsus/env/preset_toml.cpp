#include "tarsus/env/preset_toml.hpp"

#include <sstream>

namespace tarsus {

std::string preset_range_text(double lo, double hi, bool lo_open, const char* unit) {
  return std::string(lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) + "]" +
         unit;
}

toml::table parse_preset_toml(const std::string& text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << "TOML syntax error at line " << e.source().begin.line << ": " << e.description();
    throw InputError(source, "", os.str());
  }
}

bool names_preset_file(const std::string& s) {
  return s.find('/') != std::string::npos ||
         (s.size() > 5 && s.compare(s.size() - 5, 5, ".toml") == 0);
}

}  // namespace tarsus
