#include "tarsus/run/record_json.hpp"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

namespace tarsus::run {

using nlohmann::json;

namespace {
json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
double get_num(const json& j, const char* key, double if_null) {
  const json& v = j.at(key);
  return v.is_null() ? if_null : v.get<double>();
}
}  // namespace

std::string status_name(EvalStatus s) { return s == EvalStatus::kOk ? "ok" : "rejected"; }

std::string record_to_json(const EvaluationRecord& r) {
  json j;
  j["status"] = status_name(r.status);
  j["reject_kind"] = r.reject_kind;
  j["reject_reason"] = r.reject_reason;
  j["fitness"] = num(r.fitness);
  j["torque_mean_nm"] = num(r.torque_mean_nm);
  j["env_torque_mean_nm"] = num(r.env_torque_mean_nm);
  j["occupancy_percent"] = num(r.occupancy_percent);
  j["voxel_count"] = r.voxel_count;
  json joints = json::array();
  for (const auto& js : r.joints)
    joints.push_back({{"mean_abs_nm", num(js.mean_abs_nm)},
                      {"peak_abs_nm", num(js.peak_abs_nm)},
                      {"saturated_fraction", num(js.saturated_fraction)},
                      {"max_tracking_error_rad", num(js.max_tracking_error_rad)}});
  j["joints"] = joints;
  return j.dump();
}

EvaluationRecord record_from_json(const std::string& text) {
  const json j = json::parse(text);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EvaluationRecord r;
  r.status = j.at("status").get<std::string>() == "ok" ? EvalStatus::kOk : EvalStatus::kRejected;
  r.reject_kind = j.at("reject_kind").get<std::string>();
  r.reject_reason = j.at("reject_reason").get<std::string>();
  r.fitness = get_num(j, "fitness", std::numeric_limits<double>::infinity());
  r.torque_mean_nm = get_num(j, "torque_mean_nm", nan);
  r.env_torque_mean_nm = get_num(j, "env_torque_mean_nm", nan);
  r.occupancy_percent = get_num(j, "occupancy_percent", nan);
  r.voxel_count = j.at("voxel_count").get<int>();
  const json& joints = j.at("joints");
  for (std::size_t i = 0; i < r.joints.size() && i < joints.size(); ++i) {
    r.joints[i].mean_abs_nm = get_num(joints[i], "mean_abs_nm", nan);
    r.joints[i].peak_abs_nm = get_num(joints[i], "peak_abs_nm", nan);
    r.joints[i].saturated_fraction = get_num(joints[i], "saturated_fraction", nan);
    r.joints[i].max_tracking_error_rad = get_num(joints[i], "max_tracking_error_rad", nan);
  }
  return r;
}

}  // namespace tarsus::run
