#pragma once
// JSON and text helpers shared by the analysis outputs: non-finite numbers become null.
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace tarsus::analysis {

inline nlohmann::json json_number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

inline nlohmann::json json_numbers(const std::vector<double>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (double x : v) a.push_back(json_number(x));
  return a;
}

// text followed by spaces to width characters on screen (UTF-8: "±" and "–" are one
// character of two or three bytes, which printf's "%-*s" counts as two or three).
inline std::string pad_right(const std::string& text, int width) {
  int shown = 0;
  for (unsigned char c : text)
    if ((c & 0xC0) != 0x80) ++shown;  // not a continuation byte
  return shown >= width ? text : text + std::string(static_cast<std::size_t>(width - shown), ' ');
}

// "1.23 ± 0.045" with 4 significant digits; "–" for NaN parts.
inline std::string format_mean_se(double mean, double se) {
  if (!std::isfinite(mean)) return "–";
  char buf[64];
  if (std::isfinite(se)) std::snprintf(buf, sizeof buf, "%.4g ± %.2g", mean, se);
  else std::snprintf(buf, sizeof buf, "%.4g", mean);
  return buf;
}

}  // namespace tarsus::analysis
