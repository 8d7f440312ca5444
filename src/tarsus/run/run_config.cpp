#include "tarsus/run/run_config.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <toml++/toml.h>

#include "tarsus/core/error.hpp"
#include "tarsus/core/file_io.hpp"
#include "tarsus/core/version.hpp"
#include "tarsus/evo/ga.hpp"
#include "tarsus/genome/genome_json.hpp"

namespace tarsus::run {

namespace {

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    default: return "a date/time";
  }
}

// Reads the keys of one section, refusing unknown ones.
class Section {
 public:
  Section(const toml::table* t, std::string name, const std::string& source,
          std::vector<std::string> allowed)
      : t_(t), name_(std::move(name)), source_(source) {
    if (!t_) return;
    for (const auto& [k, v] : *t_) {
      const std::string key(k.str());
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        throw InputError(source_, field(key), "unknown key (allowed in [" + name_ + "]: " + list + ")");
      }
    }
  }
  void get(const char* key, int& out) const {
    if (const toml::node* n = node(key)) {
      const auto v = n->value<std::int64_t>();
      if (!n->is_integer() || !v) throw type_error(key, *n, "an integer");
      if (*v < INT32_MIN || *v > INT32_MAX)
        throw InputError(source_, field(key), "value " + std::to_string(*v) + " is too large");
      out = static_cast<int>(*v);
    }
  }
  void get(const char* key, std::uint64_t& out) const {
    if (const toml::node* n = node(key)) {
      if (!n->is_integer()) throw type_error(key, *n, "an integer");
      const std::int64_t v = *n->value<std::int64_t>();
      if (v < 0)
        throw InputError(source_, field(key),
                         "value " + std::to_string(v) + " out of range [0, 9223372036854775807]");
      out = static_cast<std::uint64_t>(v);
    }
  }
  void get(const char* key, double& out) const {
    if (const toml::node* n = node(key)) {
      if (!n->is_number()) throw type_error(key, *n, "a number");
      out = *n->value<double>();
    }
  }
  void get(const char* key, std::string& out) const {
    if (const toml::node* n = node(key)) {
      if (!n->is_string()) throw type_error(key, *n, "a string");
      out = *n->value<std::string>();
    }
  }
  void get(const char* key, std::vector<std::string>& out) const {
    if (const toml::node* n = node(key)) {
      const toml::array* a = n->as_array();
      if (!a) throw type_error(key, *n, "an array of strings");
      out.clear();
      for (const auto& e : *a) {
        if (!e.is_string()) throw type_error(key, e, "an array of strings");
        out.push_back(*e.value<std::string>());
      }
    }
  }

 private:
  const toml::node* node(const char* key) const { return t_ ? t_->get(key) : nullptr; }
  std::string field(const std::string& key) const { return name_ + "." + key; }
  InputError type_error(const char* key, const toml::node& n, const char* want) const {
    return InputError(source_, field(key), "expected " + std::string(want) + ", got " + type_name(n));
  }
  const toml::table* t_;
  std::string name_;
  const std::string& source_;
};

void check_int(const std::string& source, const std::string& field, long long v, long long lo,
               long long hi) {
  if (v < lo || v > hi)
    throw InputError(source, field,
                     "value " + std::to_string(v) + " out of range [" + std::to_string(lo) + ", " +
                         std::to_string(hi) + "]");
}

void check_choice(const std::string& source, const std::string& field, const std::string& v,
                  std::initializer_list<const char*> allowed) {
  std::string list;
  for (const char* a : allowed) {
    if (v == a) return;
    list += (list.empty() ? "" : ", ") + std::string("\"") + a + "\"";
  }
  throw InputError(source, field, "value \"" + v + "\" not one of " + list);
}

std::string quote(const std::string& s) {
  toml::table t;
  t.insert("v", s);
  std::ostringstream os;
  os << t;
  const std::string line = os.str();  // v = "..."
  return line.substr(line.find('=') + 2);
}

std::string num(double v) {
  std::string s = format_number(v);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

}  // namespace

RunConfig config_from_toml(const std::string& text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InputError(source, "line " + std::to_string(b.line) + ", column " + std::to_string(b.column),
                     std::string(e.description()));
  }
  static const std::vector<std::string> kSections = {"run",   "ga",   "genome", "output", "experiment",
                                                     "robot", "gait", "env",    "fea", "provenance"};
  toml::table passthrough;
  for (const auto& [k, v] : root) {
    const std::string key(k.str());
    if (std::find(kSections.begin(), kSections.end(), key) == kSections.end())
      throw InputError(source, key,
                       "unknown section (allowed: [run], [ga], [genome], [output], [experiment], "
                       "[robot], [gait], [env], [fea])");
    if (!v.is_table()) throw InputError(source, key, "expected a table [" + key + "], got " + type_name(v));
    if (key == "robot" || key == "gait" || key == "env" || key == "fea") passthrough.insert(key, *v.as_table());
  }
  RunConfig c;
  Section run(root["run"].as_table(), "run", source, {"seed", "env", "threads"});
  run.get("seed", c.seed);
  run.get("env", c.env);
  run.get("threads", c.threads);
  Section ga(root["ga"].as_table(), "ga", source,
             {"population", "children", "generations", "tournament_size", "crossover_probability",
              "coordinate_mutation_probability", "mutation_sigma_fraction", "p_thickness",
              "p_control_point", "p_spline"});
  ga.get("population", c.ga.population);
  ga.get("children", c.ga.children);
  ga.get("generations", c.ga.generations);
  ga.get("tournament_size", c.ga.tournament_size);
  ga.get("crossover_probability", c.ga.crossover_probability);
  ga.get("coordinate_mutation_probability", c.ga.coordinate_mutation_probability);
  ga.get("mutation_sigma_fraction", c.ga.mutation_sigma_fraction);
  ga.get("p_thickness", c.ga.p_thickness);
  ga.get("p_control_point", c.ga.p_control_point);
  ga.get("p_spline", c.ga.p_spline);
  GenomeLimits& l = c.ga.limits;
  Section genome(root["genome"].as_table(), "genome", source,
                 {"min_splines", "max_splines", "min_control_points", "max_control_points",
                  "min_thickness", "max_thickness", "x_max", "y_max", "z_max"});
  genome.get("min_splines", l.min_splines);
  genome.get("max_splines", l.max_splines);
  genome.get("min_control_points", l.min_control_points);
  genome.get("max_control_points", l.max_control_points);
  genome.get("min_thickness", l.min_thickness);
  genome.get("max_thickness", l.max_thickness);
  genome.get("x_max", l.x_max);
  genome.get("y_max", l.y_max);
  genome.get("z_max", l.z_max);
  Section out(root["output"].as_table(), "output", source, {"dir", "legs", "legs_format"});
  out.get("dir", c.out_dir);
  out.get("legs", c.legs);
  out.get("legs_format", c.legs_format);
  Section ex(root["experiment"].as_table(), "experiment", source,
             {"repeats", "environments", "generations"});
  ex.get("repeats", c.repeats);
  ex.get("environments", c.environments);
  if (const toml::node* n = root["experiment"]["generations"].node()) {
    const toml::table* t = n->as_table();
    if (!t)
      throw InputError(source, "experiment.generations",
                       "expected a table of environment = generations (e.g. { soil = 100 }), got " +
                           type_name(*n));
    for (const auto& [k, v] : *t) {
      const std::string key(k.str());
      if (!v.is_integer())
        throw InputError(source, "experiment.generations." + key, "expected an integer, got " + type_name(v));
      const auto g = *v.value<std::int64_t>();
      check_int(source, "experiment.generations." + key, g, 0, 1000000);
      c.env_generations[key] = static_cast<int>(g);
    }
  }
  if (!passthrough.empty()) {
    std::ostringstream os;
    os << passthrough << "\n";
    c.passthrough_toml = os.str();
  }
  validate(c, source);
  return c;
}

RunConfig load_config(const std::string& path) { return config_from_toml(read_text_file(path), path); }

void validate(const RunConfig& c, const std::string& source) {
  try {
    evo::validate(c.ga);
  } catch (const InputError& e) {
    throw e.with_source(source);
  }
  const GenomeLimits& l = c.ga.limits;
  check_int(source, "genome.min_splines", l.min_splines, 1, 64);
  check_int(source, "genome.max_splines", l.max_splines, l.min_splines, 64);
  check_int(source, "genome.min_control_points", l.min_control_points, 2, 16);
  check_int(source, "genome.max_control_points", l.max_control_points, l.min_control_points, 16);
  check_int(source, "genome.min_thickness", l.min_thickness, 1, 16);
  check_int(source, "genome.max_thickness", l.max_thickness, l.min_thickness, 16);
  const std::pair<const char*, double> extents[] = {{"genome.x_max", l.x_max}, {"genome.y_max", l.y_max},
                                                    {"genome.z_max", l.z_max}};
  for (const auto& [f, v] : extents)
    if (!(v > 0.0 && v <= 1024.0))
      throw InputError(source, f, "value " + format_number(v) + " out of range (0, 1024] voxels");
  check_int(source, "run.threads", c.threads, 0, 4096);
  if (c.env.empty()) throw InputError(source, "run.env", "must not be empty");
  if (c.out_dir.empty()) throw InputError(source, "output.dir", "must not be empty");
  check_choice(source, "output.legs", c.legs, {"best", "none"});
  check_choice(source, "output.legs_format", c.legs_format, {"stl", "obj"});
  check_int(source, "experiment.repeats", c.repeats, 1, 10000);
  if (c.environments.empty())
    throw InputError(source, "experiment.environments", "must list at least one environment");
  for (const auto& [env, g] : c.env_generations) {
    if (std::find(c.environments.begin(), c.environments.end(), env) == c.environments.end()) {
      std::string list;
      for (const auto& e : c.environments) list += (list.empty() ? "" : ", ") + e;
      throw InputError(source, "experiment.generations." + env,
                       "\"" + env + "\" is not one of experiment.environments (" + list + ")");
    }
    check_int(source, "experiment.generations." + env, g, 0, 1000000);
  }
}

int RunConfig::generations_for(const std::string& e) const {
  const auto it = env_generations.find(e);
  return it == env_generations.end() ? ga.generations : it->second;
}

std::string config_to_toml(const RunConfig& c) {
  const auto& g = c.ga;
  const auto& l = g.limits;
  std::ostringstream o;
  o << "# The exact configuration of this run, written by tarsus.\n\n"
    << "[provenance]\n"
    << "tarsus_version = " << quote(kVersion) << "\n"
    << "genome_format = " << kGenomeFormatVersion << "\n"
    << "store_schema = " << kStoreSchemaVersion << "\n\n"
    << "[run]\nseed = " << c.seed << "\nenv = " << quote(c.env) << "\nthreads = " << c.threads << "\n\n"
    << "[ga]\npopulation = " << g.population << "\nchildren = " << g.children
    << "\ngenerations = " << g.generations << "\ntournament_size = " << g.tournament_size
    << "\ncrossover_probability = " << num(g.crossover_probability)
    << "\ncoordinate_mutation_probability = " << num(g.coordinate_mutation_probability)
    << "\nmutation_sigma_fraction = " << num(g.mutation_sigma_fraction)
    << "\np_thickness = " << num(g.p_thickness) << "\np_control_point = " << num(g.p_control_point)
    << "\np_spline = " << num(g.p_spline) << "\n\n"
    << "[genome]\nmin_splines = " << l.min_splines << "\nmax_splines = " << l.max_splines
    << "\nmin_control_points = " << l.min_control_points
    << "\nmax_control_points = " << l.max_control_points << "\nmin_thickness = " << l.min_thickness
    << "\nmax_thickness = " << l.max_thickness << "\nx_max = " << num(l.x_max)
    << "\ny_max = " << num(l.y_max) << "\nz_max = " << num(l.z_max) << "\n\n"
    << "[output]\ndir = " << quote(c.out_dir) << "\nlegs = " << quote(c.legs)
    << "\nlegs_format = " << quote(c.legs_format) << "\n\n"
    << "[experiment]\nrepeats = " << c.repeats << "\nenvironments = [";
  for (std::size_t i = 0; i < c.environments.size(); ++i)
    o << (i ? ", " : "") << quote(c.environments[i]);
  o << "]\n";
  if (!c.env_generations.empty()) {  // written only when used: older run directories resume
    o << "generations = { ";
    bool first = true;
    for (const auto& [env, n] : c.env_generations) {
      const bool bare = !env.empty() && std::all_of(env.begin(), env.end(), [](char ch) {
        return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
      });
      o << (first ? "" : ", ") << (bare ? env : quote(env)) << " = " << n;
      first = false;
    }
    o << " }\n";
  }
  if (!c.passthrough_toml.empty()) o << "\n" << c.passthrough_toml;
  return o.str();
}

}  // namespace tarsus::run
