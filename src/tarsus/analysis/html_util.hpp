#pragma once
// Text helpers shared by the report writers (report.cpp, run_page.cpp, svg_figures.cpp).
#include <cctype>
#include <string>

namespace tarsus::analysis {

// Escapes & < > " for HTML/SVG text and attribute values.
inline std::string html_escape(const std::string& s) {
  std::string o;
  o.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

inline void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t pos = s.find(from); pos != std::string::npos;
       pos = s.find(from, pos + to.size()))
    s.replace(pos, from.size(), to);
}

// Letters, digits, '_' and '-' kept; anything else becomes '_' (a file-name stem).
inline std::string file_safe(std::string s) {
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) c = '_';
  return s;
}

// A JSON text that can sit inside <script>…</script> ("</" cannot close the block).
inline std::string script_safe(std::string json) {
  replace_all(json, "</", "<\\/");
  return json;
}

}  // namespace tarsus::analysis
