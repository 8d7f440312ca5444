#include "tarsus/robot/robot_config.hpp"

#include <cmath>
#include <initializer_list>
#include <numbers>
#include <set>
#include <string_view>
#include <toml++/toml.h>

#include "tarsus/core/error.hpp"
#include "tarsus/core/file_io.hpp"
#include "tarsus/core/units.hpp"

namespace tarsus {

namespace {

// Reads the keys of one table, validating each and refusing keys it does not know.
class TableReader {
 public:
  TableReader(const toml::table* table, std::string path, const std::string& source)
      : table_(table), path_(std::move(path)), source_(source) {}

  std::string field(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  }

  // A real number in [lo, hi] (integers accepted).
  void number(std::string_view key, double lo, double hi, double& out) {
    known_.insert(std::string(key));
    if (!table_) return;
    const toml::node* node = table_->get(key);
    if (!node) return;
    std::optional<double> v = node->value<double>();
    if (!v || !(node->is_floating_point() || node->is_integer())) {
      throw InputError(source_, field(key), "must be a number");
    }
    check_range(key, *v, lo, hi);
    out = *v;
  }

  void integer(std::string_view key, std::int64_t lo, std::int64_t hi, int& out) {
    known_.insert(std::string(key));
    if (!table_) return;
    const toml::node* node = table_->get(key);
    if (!node) return;
    if (!node->is_integer()) throw InputError(source_, field(key), "must be an integer");
    const std::int64_t v = *node->value<std::int64_t>();
    if (v < lo || v > hi) {
      throw InputError(source_, field(key),
                       "value " + std::to_string(v) + " outside [" + std::to_string(lo) + ", " +
                           std::to_string(hi) + "]");
    }
    out = static_cast<int>(v);
  }

  void boolean(std::string_view key, bool& out) {
    known_.insert(std::string(key));
    if (!table_) return;
    const toml::node* node = table_->get(key);
    if (!node) return;
    if (!node->is_boolean()) throw InputError(source_, field(key), "must be true or false");
    out = *node->value<bool>();
  }

  void choice(std::string_view key, std::initializer_list<const char*> allowed, std::string& out) {
    known_.insert(std::string(key));
    if (!table_) return;
    const toml::node* node = table_->get(key);
    if (!node) return;
    if (!node->is_string()) throw InputError(source_, field(key), "must be a string");
    const std::string v = *node->value<std::string>();
    std::string list;
    for (const char* a : allowed) {
      if (v == a) {
        out = v;
        return;
      }
      list += list.empty() ? "" : ", ";
      list += a;
    }
    throw InputError(source_, field(key), "value \"" + v + "\" is not one of " + list);
  }

  // A fixed-length array of numbers, each in [lo, hi].
  template <int N>
  void vector(std::string_view key, double lo, double hi, Eigen::Matrix<double, N, 1>& out) {
    known_.insert(std::string(key));
    if (!table_) return;
    const toml::node* node = table_->get(key);
    if (!node) return;
    const toml::array* arr = node->as_array();
    if (!arr || static_cast<int>(arr->size()) != N) {
      throw InputError(source_, field(key), "must be an array of " + std::to_string(N) + " numbers");
    }
    Eigen::Matrix<double, N, 1> v;
    for (int i = 0; i < N; ++i) {
      const toml::node& e = (*arr)[static_cast<std::size_t>(i)];
      std::optional<double> x = e.value<double>();
      const std::string f = field(key) + "[" + std::to_string(i) + "]";
      if (!x || !(e.is_floating_point() || e.is_integer())) {
        throw InputError(source_, f, "must be a number");
      }
      if (!std::isfinite(*x) || *x < lo || *x > hi) {
        throw InputError(source_, f,
                         "value " + format_number(*x) + " outside [" + format_number(lo) + ", " +
                             format_number(hi) + "]");
      }
      v[i] = *x;
    }
    out = v;
  }

  const toml::table* subtable(std::string_view key) {
    known_.insert(std::string(key));
    if (!table_) return nullptr;
    const toml::node* node = table_->get(key);
    if (!node) return nullptr;
    if (!node->is_table()) throw InputError(source_, field(key), "must be a table");
    return node->as_table();
  }

  // Call after reading every key: any other key is a typo or an unsupported option.
  void finish() const {
    if (!table_) return;
    for (const auto& [k, v] : *table_) {
      if (!known_.count(std::string(k.str()))) {
        throw InputError(source_, field(k.str()), "unknown key");
      }
    }
  }

 private:
  void check_range(std::string_view key, double v, double lo, double hi) const {
    if (!std::isfinite(v) || v < lo || v > hi) {
      throw InputError(source_, field(key),
                       "value " + format_number(v) + " outside [" + format_number(lo) + ", " +
                           format_number(hi) + "]");
    }
  }

  const toml::table* table_;
  std::string path_;
  const std::string& source_;
  std::set<std::string> known_;
};

toml::table parse(const std::string& text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InputError(source, "line " + std::to_string(b.line) + ":" + std::to_string(b.column),
                     std::string(e.description()));
  }
}

void read_link(TableReader& parent, const char* name, LinkInertia& link, const std::string& source,
               const std::string& path) {
  TableReader r(parent.subtable(name), path + "." + name, source);
  r.number("mass_kg", 0.0, 10.0, link.mass_kg);
  r.vector<3>("com_m", -1.0, 1.0, link.com_m);
  Vec3 diag = link.inertia_kgm2.diagonal();
  r.vector<3>("inertia_kgm2", 0.0, 1.0, diag);
  link.inertia_kgm2 = diag.asDiagonal();
  r.finish();
}

// The table a section names ("" = the whole file), or null when the section is absent.
const toml::table* section_table(const toml::table& root, const std::string& section,
                                 const std::string& source) {
  if (section.empty()) return &root;
  const toml::node* node = root.get(section);
  if (!node) return nullptr;
  if (!node->is_table()) throw InputError(source, section, "must be a table");
  return node->as_table();
}

std::string join(const std::string& prefix, const char* name) {
  return prefix.empty() ? std::string(name) : prefix + "." + name;
}

}  // namespace

LegModel leg_model_from_toml(const std::string& text, const std::string& source,
                             const std::string& section) {
  const toml::table root = parse(text, source);
  LegModel m = default_leg_model();
  const std::string& pre = section;
  TableReader top(section_table(root, section, source), section, source);
  {
    TableReader g(top.subtable("geometry"), join(pre, "geometry"), source);
    g.number("coxa_length_m", 0.0, 1.0, m.coxa_length_m);
    g.number("femur_length_m", 0.001, 1.0, m.femur_length_m);
    Eigen::Vector2d xy(m.coxa_x_m, m.coxa_y_m);
    g.vector<2>("coxa_axis_xy_m", -10.0, 10.0, xy);
    m.coxa_x_m = xy[0];
    m.coxa_y_m = xy[1];
    g.vector<3>("tibia_attach_grid_m", -1.0, 1.0, m.tibia_attach_grid_m);
    g.number("gravity_mps2", 0.0, 100.0, m.gravity_mps2);
    g.finish();
  }
  {
    TableReader t(top.subtable("tibia"), join(pre, "tibia"), source);
    t.number("density_kg_m3", 1.0, 30000.0, m.tibia_density_kg_m3);
    std::string from = m.tibia_mass_from_mesh ? "mesh" : "voxels";
    t.choice("mass_from", {"voxels", "mesh"}, from);
    m.tibia_mass_from_mesh = from == "mesh";
    t.finish();
  }
  {
    TableReader links(top.subtable("links"), join(pre, "links"), source);
    read_link(links, "coxa", m.coxa_link, source, join(pre, "links"));
    read_link(links, "femur", m.femur_link, source, join(pre, "links"));
    links.finish();
  }
  {
    TableReader joints(top.subtable("joints"), join(pre, "joints"), source);
    for (int j = 0; j < kLegJoints; ++j) {
      const std::string path = join(pre, "joints") + "." + joint_name(j);
      TableReader r(joints.subtable(joint_name(j)), path, source);
      JointParams& p = m.joints[static_cast<std::size_t>(j)];
      double min_deg = units::rad_to_deg(p.min_rad), max_deg = units::rad_to_deg(p.max_rad);
      r.number("min_deg", -180.0, 180.0, min_deg);
      r.number("max_deg", -180.0, 180.0, max_deg);
      if (!(min_deg < max_deg)) {
        throw InputError(source, path + ".max_deg",
                         "value " + format_number(max_deg) + " must exceed min_deg " +
                             format_number(min_deg));
      }
      p.min_rad = units::deg_to_rad(min_deg);
      p.max_rad = units::deg_to_rad(max_deg);
      r.number("torque_limit_nm", 1e-3, 1000.0, p.torque_limit_nm);
      double rpm = p.speed_limit_radps * 60.0 / (2.0 * std::numbers::pi);
      r.number("speed_limit_rpm", 1e-3, 10000.0, rpm);
      p.speed_limit_radps = rpm * 2.0 * std::numbers::pi / 60.0;
      r.number("kp_nm_per_rad", 1e-3, 1e6, p.kp_nm_per_rad);
      r.number("kd_nms_per_rad", 0.0, 1e4, p.kd_nms_per_rad);
      r.number("armature_kgm2", 0.0, 10.0, p.armature_kgm2);
      r.finish();
    }
    joints.finish();
  }
  {
    TableReader s(top.subtable("servo"), join(pre, "servo"), source);
    s.boolean("feedforward", m.feedforward);
    s.integer("substeps", 1, 1000, m.substeps);
    s.finish();
  }
  top.finish();
  // The joint dynamics must be positive definite even for a massless tibia.
  for (int j = 1; j < kLegJoints; ++j) {
    if (m.joints[static_cast<std::size_t>(j)].armature_kgm2 <= 0.0 && m.femur_link.mass_kg <= 0.0) {
      throw InputError(source, join(pre, "joints") + "." + joint_name(j) + ".armature_kgm2",
                       "value 0 needs a femur link with mass (joint-space inertia would be singular)");
    }
  }
  return m;
}

LegModel load_leg_model(const std::string& path) {
  return leg_model_from_toml(read_text_file(path), path);
}

Gait gait_from_toml(const std::string& text, const std::string& source,
                    const std::string& section) {
  const toml::table root = parse(text, source);
  Gait g;
  TableReader top(section_table(root, section, source), section, source);
  TableReader s(top.subtable("stride"), join(section, "stride"), source);
  s.number("period_s", 1e-3, 3600.0, g.period_s);
  s.integer("steps", 1, 10'000'000, g.steps);
  double coxa_deg = units::rad_to_deg(g.coxa_amplitude_rad);
  double femur_deg = units::rad_to_deg(g.femur_amplitude_rad);
  s.number("coxa_amplitude_deg", 0.0, 90.0, coxa_deg);
  s.number("femur_amplitude_deg", 0.0, 90.0, femur_deg);
  g.coxa_amplitude_rad = units::deg_to_rad(coxa_deg);
  g.femur_amplitude_rad = units::deg_to_rad(femur_deg);
  s.number("tibia_ratio", -2.0, 2.0, g.tibia_ratio);
  s.number("foot_depth_m", -0.5, 0.5, g.foot_depth_m);
  s.finish();
  top.finish();
  const double dt = g.dt_s();
  if (dt > 0.01 || dt < 1e-6) {
    throw InputError(source, join(section, "stride.steps"),
                     "time step period_s/steps = " + format_number(dt) +
                         " s outside [1e-06, 0.01]");
  }
  return g;
}

Gait load_gait(const std::string& path) { return gait_from_toml(read_text_file(path), path); }

void check_gait_against_model(const Gait& gait, const LegModel& model, const std::string& source) {
  // The profile's extremes (s ∈ [0, 1]) and peak speeds, from the closed form.
  const double w = std::numbers::pi / gait.period_s;
  const double lo[kLegJoints] = {-gait.coxa_amplitude_rad, 0.0,
                                 std::min(0.0, gait.tibia_ratio * gait.femur_amplitude_rad)};
  const double hi[kLegJoints] = {gait.coxa_amplitude_rad, gait.femur_amplitude_rad,
                                 std::max(0.0, gait.tibia_ratio * gait.femur_amplitude_rad)};
  const double speed[kLegJoints] = {gait.coxa_amplitude_rad * w, gait.femur_amplitude_rad * w,
                                    std::abs(gait.tibia_ratio) * gait.femur_amplitude_rad * w};
  for (int j = 0; j < kLegJoints; ++j) {
    const JointParams& p = model.joints[static_cast<std::size_t>(j)];
    if (lo[j] < p.min_rad || hi[j] > p.max_rad) {
      throw InputError(source, std::string("joints.") + joint_name(j),
                       "the gait commands [" + format_number(units::rad_to_deg(lo[j])) + ", " +
                           format_number(units::rad_to_deg(hi[j])) + "] deg, outside the range [" +
                           format_number(units::rad_to_deg(p.min_rad)) + ", " +
                           format_number(units::rad_to_deg(p.max_rad)) + "] deg");
    }
    if (speed[j] > p.speed_limit_radps) {
      throw InputError(source, std::string("joints.") + joint_name(j) + ".speed_limit_rpm",
                       "the gait commands " + format_number(speed[j]) +
                           " rad/s, above the limit " + format_number(p.speed_limit_radps) + " rad/s");
    }
  }
}

void load_robot_and_gait(const std::string& robot_path, const std::string& gait_path,
                         LegModel& model, Gait& gait) {
  if (!robot_path.empty()) model = load_leg_model(robot_path);
  if (!gait_path.empty()) gait = load_gait(gait_path);
  check_gait_against_model(gait, model, robot_path.empty() ? std::string("--robot (defaults)")
                                                           : robot_path);
}

}  // namespace tarsus
