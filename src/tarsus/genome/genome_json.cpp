// JSON reader/writer for genomes (schema: docs/genome-format.md).
//
// Reading happens in two passes. nlohmann_json parses the text into a DOM; a parser
// callback follows along and keeps the path of the element being read ("splines[2]
// .control_points[1][0]"), so that a syntax error (a NaN literal, a truncated file) can be
// reported at the field where it happened, and so that duplicate keys and absurd nesting
// are refused while parsing. The DOM is then checked against the schema field by field;
// the limits themselves (counts, thickness, coordinate ranges) are checked by
// tarsus::validate so the reader, the random initialiser and the GA share one rule set.
#include "tarsus/genome/genome_json.hpp"

#include <cctype>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <string_view>
#include <vector>

#include "tarsus/core/error.hpp"

namespace tarsus {

namespace {

using nlohmann::json;

// The schema nests five containers deep; anything much deeper is not a genome.
constexpr int kMaxDepth = 16;
// A maximal genome pretty-printed is a few tens of kB; refuse inputs far beyond that
// before handing them to the parser.
constexpr std::size_t kMaxBytes = std::size_t{16} << 20;

// Short rendering of a JSON value for messages.
std::string show(const json& v) {
  // dump() writes a non-finite double (from 1e999) as null; say what it is.
  if (v.is_number_float() && !std::isfinite(v.get<double>())) return format_number(v.get<double>());
  std::string s = v.dump(-1, ' ', false, json::error_handler_t::replace);
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return s;
}

const char* type_name(const json& v) {
  switch (v.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::string: return "a string";
    case json::value_t::array: return "an array";
    case json::value_t::object: return "an object";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned: return "an integer";
    case json::value_t::number_float: return "a number";
    default: return "an unsupported value";
  }
}

std::string got(const json& v) {
  if (v.is_null()) return "null";
  return std::string(type_name(v)) + " (" + show(v) + ")";
}

// Follows the parser's events and knows the path of the element being parsed.
class PathTracker {
 public:
  explicit PathTracker(const std::string& source) : source_(source) {}

  bool on_event(int depth, json::parse_event_t event, const json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        element_started();
        if (depth + 1 > kMaxDepth) {
          throw InputError(source_, path(), "nesting deeper than " + std::to_string(kMaxDepth) +
                                                " levels; a genome nests 5 levels");
        }
        frames_.push_back(Frame{event == json::parse_event_t::array_start, 0, {}, false, {}});
        break;
      case json::parse_event_t::key: {
        Frame& f = frames_.back();
        f.key = parsed.get<std::string>();
        f.key_pending = true;
        if (!f.keys.insert(f.key).second) {
          throw InputError(source_, path(), "duplicate key '" + f.key + "'; each field may appear once");
        }
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        frames_.pop_back();
        element_done();
        break;
      case json::parse_event_t::value:
        element_started();
        element_done();
        break;
    }
    return true;
  }

  // Path of the element being read when the parser stopped (the innermost frame's next
  // element, or the key whose value was being read).
  std::string path() const {
    std::string p;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      const bool innermost = i + 1 == frames_.size();
      if (f.is_array) {
        const std::size_t idx = innermost ? f.count : f.count - 1;
        p += "[" + std::to_string(idx) + "]";
      } else if (!innermost || f.key_pending) {
        if (!p.empty()) p += ".";
        p += f.key;
      }
    }
    return p;
  }

  bool root_done() const { return root_done_; }

 private:
  struct Frame {
    bool is_array;
    std::size_t count;  // elements started (arrays)
    std::string key;    // last key (objects)
    bool key_pending;   // a key was read and its value is not complete yet
    std::set<std::string> keys;
  };

  void element_started() {
    if (!frames_.empty() && frames_.back().is_array) ++frames_.back().count;
  }
  void element_done() {
    if (frames_.empty()) {
      root_done_ = true;
    } else if (!frames_.back().is_array) {
      frames_.back().key_pending = false;
    }
  }

  const std::string& source_;
  std::vector<Frame> frames_;
  bool root_done_ = false;
};

// The word around byte index i (letters, digits, sign, dot), e.g. "NaN", "-Infinity".
std::string word_at(const std::string& text, std::size_t i) {
  auto is_word = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.';
  };
  if (i >= text.size()) return {};
  std::size_t b = i, e = i;
  while (b > 0 && is_word(text[b - 1])) --b;
  while (e < text.size() && is_word(text[e])) ++e;
  return text.substr(b, e - b);
}

// Up to 20 characters from byte index i, stopping at a line end.
std::string snippet(const std::string& text, std::size_t i) {
  if (i >= text.size()) return {};
  std::string s = text.substr(i, 20);
  const auto eol = s.find_first_of("\r\n");
  return eol == std::string::npos ? s : s.substr(0, eol);
}

bool is_non_finite_word(std::string w) {
  while (!w.empty() && (w[0] == '-' || w[0] == '+')) w.erase(0, 1);
  for (char& c : w) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  // Prefixes too: the lexer stops at the first character that cannot continue a literal.
  for (const char* bad : {"nan", "inf", "infinity"}) {
    const std::string_view b(bad);
    if (!w.empty() && (b.starts_with(w) || w.starts_with(b)) && w.size() >= 2) return true;
  }
  return false;
}

std::string where(const std::string& text, std::size_t byte) {
  // nlohmann's byte is the 1-based count of characters read; report it 1-based with line
  // and column so an editor can jump there.
  std::size_t line = 1, col = 1;
  const std::size_t end = std::min(byte > 0 ? byte - 1 : 0, text.size());
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return "byte " + std::to_string(byte) + " (line " + std::to_string(line) + ", column " +
         std::to_string(col) + ")";
}

// nlohmann's message without its "[json.exception.parse_error.101] parse error at line
// 1, column 2: " prefix.
std::string parser_detail(const json::parse_error& e) {
  std::string m = e.what();
  const auto colon = m.find(": ");
  if (m.rfind("[json.exception", 0) == 0 && colon != std::string::npos) m = m.substr(colon + 2);
  return m;
}

json parse_text(const std::string& text, const std::string& source) {
  if (text.size() > kMaxBytes) {
    throw InputError(source, "", "file is " + std::to_string(text.size()) +
                                     " bytes, more than the " + std::to_string(kMaxBytes) +
                                     " a genome may have");
  }
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw InputError(source, "", "is empty (or whitespace only); expected a JSON object "
                                 "{\"version\": 1, \"splines\": [...]}");
  }
  PathTracker tracker(source);
  try {
    return json::parse(
        text,
        [&tracker](int depth, json::parse_event_t ev, json& parsed) {
          return tracker.on_event(depth, ev, parsed);
        },
        /*allow_exceptions=*/true, /*ignore_comments=*/false);
  } catch (const json::parse_error& e) {
    const std::size_t idx = e.byte > 0 ? e.byte - 1 : 0;
    const std::string at = where(text, e.byte);
    if (tracker.root_done()) {
      throw InputError(source, "",
                       "trailing garbage after the end of the JSON value at " + at + ": '" +
                           snippet(text, idx) + "'");
    }
    const std::string w = word_at(text, idx);
    if (is_non_finite_word(w)) {
      throw InputError(source, tracker.path(),
                       "'" + w + "' at " + at +
                           " is not a number: JSON has no NaN or Infinity, and every "
                           "coordinate must be a finite number in range");
    }
    if (e.byte > text.size()) {
      throw InputError(source, tracker.path(),
                       "JSON ends early at " + at + " (truncated file?): " + parser_detail(e));
    }
    throw InputError(source, tracker.path(), "JSON syntax error at " + at + ": " + parser_detail(e));
  } catch (const json::out_of_range& e) {
    // Number overflow ("1e999"): nlohmann refuses it after lexing, without a position.
    throw InputError(source, tracker.path(),
                     std::string(e.what()).substr(std::string(e.what()).find("] ") + 2) +
                         "; every coordinate must be a finite number in range");
  } catch (const json::exception& e) {
    throw InputError(source, tracker.path(), std::string("cannot read JSON: ") + e.what());
  }
}

// Exact integer: JSON integers, or numbers with an integral value such as 2.0 (accepted
// because some writers emit every number as a float; 2.5 is refused).
bool as_int(const json& v, long long& out) {
  // Values beyond ±2^62 are clamped: they are out of every range anyway.
  constexpr long long kBig = 1LL << 62;
  if (v.is_number_unsigned()) {
    const auto u = v.get<unsigned long long>();
    out = u > static_cast<unsigned long long>(kBig) ? kBig : static_cast<long long>(u);
    return true;
  }
  if (v.is_number_integer()) {
    out = v.get<long long>();
    return true;
  }
  if (v.is_number_float()) {
    const double d = v.get<double>();
    if (!std::isfinite(d) || std::floor(d) != d) return false;
    out = std::fabs(d) > 4.0e18 ? (d > 0 ? kBig : -kBig) : static_cast<long long>(d);
    return true;
  }
  return false;
}

void check_keys(const json& obj, const std::string& source, const std::string& path,
                std::initializer_list<const char*> allowed) {
  std::string list;
  for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
  for (const auto& [key, value] : obj.items()) {
    bool ok = false;
    for (const char* a : allowed) ok = ok || key == a;
    if (!ok) {
      throw InputError(source, path.empty() ? key : path + "." + key,
                       "unknown field '" + key + "' (allowed fields: " + list + ")");
    }
  }
  for (const char* a : allowed) {
    if (!obj.contains(a)) {
      throw InputError(source, path.empty() ? a : path + "." + a, "missing required field");
    }
  }
}

int read_int_field(const json& v, const std::string& source, const std::string& path,
                   const std::string& range) {
  long long n = 0;
  if (!as_int(v, n)) {
    throw InputError(source, path, "expected an integer in " + range + ", got " + got(v));
  }
  if (n > 1000000000LL || n < -1000000000LL) {
    throw InputError(source, path, "value " + show(v) + " out of range " + range);
  }
  return static_cast<int>(n);
}

Spline read_spline(const json& js, const std::string& source, const std::string& path,
                   const GenomeLimits& lim) {
  if (!js.is_object()) {
    throw InputError(source, path,
                     "expected an object {\"thickness\": ..., \"control_points\": [...]}, got " +
                         got(js));
  }
  check_keys(js, source, path, {"thickness", "control_points"});
  const std::string trange =
      "[" + std::to_string(lim.min_thickness) + ", " + std::to_string(lim.max_thickness) + "] voxels";
  Spline sp;
  sp.thickness = read_int_field(js["thickness"], source, path + ".thickness", trange);
  if (sp.thickness < lim.min_thickness || sp.thickness > lim.max_thickness) {
    throw InputError(source, path + ".thickness",
                     "value " + show(js["thickness"]) + " out of range " + trange);
  }
  const json& cps = js["control_points"];
  const std::string cpath = path + ".control_points";
  const std::string crange = std::to_string(lim.min_control_points) + " to " +
                             std::to_string(lim.max_control_points);
  if (!cps.is_array()) {
    throw InputError(source, cpath,
                     "expected an array of " + crange + " points [x, y, z], got " + got(cps));
  }
  const int m = static_cast<int>(cps.size());
  if (m < lim.min_control_points || m > lim.max_control_points) {
    throw InputError(source, cpath,
                     "has " + std::to_string(m) + " points, allowed " + crange);
  }
  std::vector<Vec3> pts;
  pts.reserve(cps.size());
  for (std::size_t p = 0; p < cps.size(); ++p) {
    const json& pt = cps[p];
    const std::string ppath = cpath + "[" + std::to_string(p) + "]";
    if (!pt.is_array() || pt.size() != 3) {
      throw InputError(source, ppath,
                       "expected a point [x, y, z] of exactly 3 numbers, got " + got(pt));
    }
    Vec3 v;
    for (int a = 0; a < 3; ++a) {
      const json& c = pt[static_cast<std::size_t>(a)];
      if (!c.is_number()) {
        throw InputError(source, ppath + "[" + std::to_string(a) + "]",
                         "expected a number in [0, " + format_number(lim.coordinate_max(a)) +
                             "] voxels, got " + got(c));
      }
      // + 0.0 turns -0 into +0 so that equal genomes have one canonical text.
      v[a] = c.get<double>() + 0.0;
    }
    pts.push_back(v);
  }
  sp.curve = Bezier(std::move(pts));
  return sp;
}

}  // namespace

Genome genome_from_json(const std::string& text, const std::string& source,
                        const GenomeLimits& limits) {
  const json doc = parse_text(text, source);
  if (!doc.is_object()) {
    throw InputError(source, "",
                     "top level must be a JSON object {\"version\": 1, \"splines\": [...]}, got " +
                         got(doc));
  }
  // Version first: a file from another format version should say so, not list its fields
  // as unknown.
  if (!doc.contains("version")) {
    throw InputError(source, "version",
                     "missing required field (this reader understands version " +
                         std::to_string(kGenomeFormatVersion) + ")");
  }
  {
    long long ver = 0;
    const json& v = doc["version"];
    if (!as_int(v, ver)) {
      throw InputError(source, "version",
                       "expected the integer " + std::to_string(kGenomeFormatVersion) + ", got " +
                           got(v));
    }
    if (ver != kGenomeFormatVersion) {
      throw InputError(source, "version",
                       "unsupported version " + show(v) + "; this reader understands " +
                           std::to_string(kGenomeFormatVersion));
    }
  }
  check_keys(doc, source, "", {"version", "splines"});
  const json& sps = doc["splines"];
  const std::string srange =
      std::to_string(limits.min_splines) + " to " + std::to_string(limits.max_splines);
  if (!sps.is_array()) {
    throw InputError(source, "splines", "expected an array of " + srange + " splines, got " + got(sps));
  }
  const int n = static_cast<int>(sps.size());
  if (n < limits.min_splines || n > limits.max_splines) {
    throw InputError(source, "splines",
                     "has " + std::to_string(n) + " splines, allowed " + srange);
  }
  Genome g;
  g.splines.reserve(sps.size());
  for (std::size_t i = 0; i < sps.size(); ++i)
    g.splines.push_back(read_spline(sps[i], source, "splines[" + std::to_string(i) + "]", limits));
  // Coordinate ranges, finiteness (1e999 parses as inf) and anything else the shared rules
  // check.
  validate(g, limits, source);
  return g;
}

std::string genome_to_json(const Genome& g, int indent) {
  if (indent < 0) {
    json doc;
    doc["version"] = kGenomeFormatVersion;
    json sps = json::array();
    for (const Spline& sp : g.splines) {
      json pts = json::array();
      for (const Vec3& p : sp.curve.control_points()) pts.push_back({p.x(), p.y(), p.z()});
      sps.push_back({{"thickness", sp.thickness}, {"control_points", std::move(pts)}});
    }
    doc["splines"] = std::move(sps);
    // nlohmann writes the shortest text that reads back to the same double, and sorts keys,
    // so this is canonical.
    return doc.dump(-1);
  }
  // Human layout: one control point per line.
  const std::string i1(static_cast<std::size_t>(indent), ' ');
  const std::string nl = "\n";
  auto num = [](double v) { return json(v).dump(); };
  std::string out = "{" + nl;
  out += i1 + "\"version\": " + std::to_string(kGenomeFormatVersion) + "," + nl;
  out += i1 + "\"splines\": [" + nl;
  for (std::size_t s = 0; s < g.splines.size(); ++s) {
    const Spline& sp = g.splines[s];
    const std::string i2 = i1 + i1, i3 = i2 + i1, i4 = i3 + i1;
    out += i2 + "{" + nl;
    out += i3 + "\"thickness\": " + std::to_string(sp.thickness) + "," + nl;
    out += i3 + "\"control_points\": [" + nl;
    const auto& pts = sp.curve.control_points();
    for (std::size_t p = 0; p < pts.size(); ++p) {
      out += i4 + "[" + num(pts[p].x()) + ", " + num(pts[p].y()) + ", " + num(pts[p].z()) + "]" +
             (p + 1 < pts.size() ? "," : "") + nl;
    }
    out += i3 + "]" + nl;
    out += i2 + "}" + (s + 1 < g.splines.size() ? "," : "") + nl;
  }
  out += i1 + "]" + nl + "}" + nl;
  return out;
}

}  // namespace tarsus
