#include "tarsus/shape/voxel_json.hpp"

#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>

#include "tarsus/core/error.hpp"

namespace tarsus {

namespace {

constexpr int kMaxDim = 256;

}  // namespace

VoxelGrid voxel_grid_from_json(const std::string& text, const std::string& src) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(src, "", std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw InputError(src, "", "must be a JSON object with dims, voxel_size_m, occupied");
  for (const auto& [key, value] : j.items()) {
    if (key != "dims" && key != "voxel_size_m" && key != "occupied")
      throw InputError(src, key, "unknown field (allowed: dims, voxel_size_m, occupied)");
  }
  for (const char* key : {"dims", "voxel_size_m", "occupied"})
    if (!j.contains(key)) throw InputError(src, key, "missing");
  const auto& dims = j["dims"];
  if (!dims.is_array() || dims.size() != 3)
    throw InputError(src, "dims", "must be an array of 3 integers [nx, ny, nz]");
  int n[3];
  for (int a = 0; a < 3; ++a) {
    const auto& d = dims[a];
    const std::string f = "dims[" + std::to_string(a) + "]";
    if (!d.is_number_integer()) throw InputError(src, f, "must be an integer in [1, 256]");
    const auto v = d.get<std::int64_t>();
    if (v < 1 || v > kMaxDim)
      throw InputError(src, f, "value " + std::to_string(v) + " outside [1, 256]");
    n[a] = static_cast<int>(v);
  }
  const auto& hs = j["voxel_size_m"];
  if (!hs.is_number()) throw InputError(src, "voxel_size_m", "must be a number in (0, 1] metres");
  const double h = hs.get<double>();
  if (!(std::isfinite(h) && h > 0.0 && h <= 1.0))
    throw InputError(src, "voxel_size_m", "value " + format_number(h) + " outside (0, 1] metres");
  const auto& occ = j["occupied"];
  if (!occ.is_array()) throw InputError(src, "occupied", "must be an array of [i, j, k] triples");
  VoxelGrid g(n[0], n[1], n[2], h);
  for (std::size_t e = 0; e < occ.size(); ++e) {
    const std::string f = "occupied[" + std::to_string(e) + "]";
    const auto& v = occ[e];
    if (!v.is_array() || v.size() != 3) throw InputError(src, f, "must be an array of 3 integers [i, j, k]");
    int c[3];
    for (int a = 0; a < 3; ++a) {
      const std::string fa = f + "[" + std::to_string(a) + "]";
      if (!v[a].is_number_integer())
        throw InputError(src, fa, "must be an integer in [0, " + std::to_string(n[a] - 1) + "]");
      const auto x = v[a].get<std::int64_t>();
      if (x < 0 || x >= n[a])
        throw InputError(src, fa, "value " + std::to_string(x) + " outside [0, " + std::to_string(n[a] - 1) +
                                      "] (dims[" + std::to_string(a) + "] = " + std::to_string(n[a]) + ")");
      c[a] = static_cast<int>(x);
    }
    if (g.at(c[0], c[1], c[2])) throw InputError(src, f, "duplicate voxel");
    g.set(c[0], c[1], c[2], true);
  }
  return g;
}

std::string voxel_grid_to_json(const VoxelGrid& g) {
  nlohmann::json occ = nlohmann::json::array();
  for (int j = 0; j < g.ny(); ++j)
    for (int k = 0; k < g.nz(); ++k)
      for (int i = 0; i < g.nx(); ++i)
        if (g.at(i, j, k)) occ.push_back({i, j, k});
  const nlohmann::json out = {{"dims", {g.nx(), g.ny(), g.nz()}}, {"voxel_size_m", g.voxel_size_m()}, {"occupied", occ}};
  return out.dump() + "\n";
}

}  // namespace tarsus
