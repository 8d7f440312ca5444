#include "tarsus/shape/bracket.hpp"

#include <cmath>
#include <numbers>
#include <map>
#include <toml++/toml.h>
#include <vector>

#include "tarsus/core/error.hpp"

namespace tarsus {

namespace {

// Plate layout: four rectangular cells (split at the centre lines), each with one hole.
// Every cell side is divided into m equal segments, so neighbouring cells share their
// boundary points; each hole is a polygon of 4m points on the rays from its centre to the
// cell's boundary points, and the ring between them is a quad strip.
struct Layout {
  std::vector<Eigen::Vector2d> ring_outer[4];  // per cell, 4m boundary points (CCW in x–z)
  std::vector<Eigen::Vector2d> ring_hole[4];   // per cell, 4m hole points
};

}  // namespace

void validate(const BracketParams& p, const std::string& source) {
  auto positive = [&](double v, const char* key) {
    if (!std::isfinite(v) || v <= 0.0)
      throw InputError(source, std::string("bracket.") + key,
                       "= " + format_number(v * 1e3) + " mm, must be > 0");
  };
  positive(p.width_x_m, "width_x_mm");
  positive(p.depth_z_m, "depth_z_mm");
  positive(p.thickness_m, "thickness_mm");
  positive(p.hole_diameter_m, "hole_diameter_mm");
  positive(p.hole_spacing_x_m, "hole_spacing_x_mm");
  positive(p.hole_spacing_z_m, "hole_spacing_z_mm");
  if (!std::isfinite(p.overlap_m) || p.overlap_m < 0.0 || p.overlap_m > 0.005)
    throw InputError(source, "bracket.overlap_mm",
                     "= " + format_number(p.overlap_m * 1e3) + " mm, allowed [0, 5]");
  if (p.segments_per_side < 1 || p.segments_per_side > 64)
    throw InputError(source, "bracket.segments_per_side",
                     "= " + std::to_string(p.segments_per_side) + ", allowed [1, 64]");
  // Each hole must sit inside its quarter cell with at least 0.5 mm of wall around it.
  const double wall = 0.0005, r = 0.5 * p.hole_diameter_m;
  const double gap_x = std::min(0.5 * p.hole_spacing_x_m, 0.5 * (p.width_x_m - p.hole_spacing_x_m));
  const double gap_z = std::min(0.5 * p.hole_spacing_z_m, 0.5 * (p.depth_z_m - p.hole_spacing_z_m));
  if (gap_x < r + wall)
    throw InputError(source, "bracket.hole_spacing_x_mm",
                     "= " + format_number(p.hole_spacing_x_m * 1e3) +
                         " mm leaves less than 0.5 mm of wall around the " +
                         format_number(p.hole_diameter_m * 1e3) + " mm holes in a " +
                         format_number(p.width_x_m * 1e3) + " mm plate");
  if (gap_z < r + wall)
    throw InputError(source, "bracket.hole_spacing_z_mm",
                     "= " + format_number(p.hole_spacing_z_m * 1e3) +
                         " mm leaves less than 0.5 mm of wall around the " +
                         format_number(p.hole_diameter_m * 1e3) + " mm holes in a " +
                         format_number(p.depth_z_m * 1e3) + " mm plate");
}

BracketParams bracket_params_from_toml(const std::string& text, const std::string& source) {
  toml::table tbl;
  try {
    tbl = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InputError(source, "line " + std::to_string(b.line),
                     std::string("TOML syntax error: ") + std::string(e.description()));
  }
  BracketParams p;
  const toml::table* br = tbl["bracket"].as_table();
  if (!br) throw InputError(source, "bracket", "missing [bracket] table");
  for (const auto& [key, node] : tbl)
    if (key.str() != "bracket") throw InputError(source, std::string(key.str()), "unknown table or key");
  struct Field {
    const char* key;
    double* value_m;
  };
  const Field fields[] = {{"width_x_mm", &p.width_x_m},
                          {"depth_z_mm", &p.depth_z_m},
                          {"thickness_mm", &p.thickness_m},
                          {"overlap_mm", &p.overlap_m},
                          {"hole_diameter_mm", &p.hole_diameter_m},
                          {"hole_spacing_x_mm", &p.hole_spacing_x_m},
                          {"hole_spacing_z_mm", &p.hole_spacing_z_m}};
  for (const auto& [key, node] : *br) {
    const std::string k(key.str());
    bool known = false;
    for (const Field& f : fields) {
      if (k != f.key) continue;
      known = true;
      const auto v = node.value<double>();
      if (!v) throw InputError(source, "bracket." + k, "must be a number (millimetres)");
      *f.value_m = *v * 1e-3;
    }
    if (k == "segments_per_side") {
      known = true;
      const auto v = node.value<std::int64_t>();
      if (!node.is_integer() || !v) throw InputError(source, "bracket." + k, "must be an integer");
      if (*v < 1 || *v > 64)
        throw InputError(source, "bracket." + k, "= " + std::to_string(*v) + ", allowed [1, 64]");
      p.segments_per_side = static_cast<int>(*v);
    }
    if (!known) throw InputError(source, "bracket." + k, "unknown key");
  }
  validate(p, source);
  return p;
}

TriangleMesh make_bracket(const BracketParams& p, double cx, double cz) {
  validate(p, "bracket");
  const int m = p.segments_per_side;
  const double hx = 0.5 * p.width_x_m, hz = 0.5 * p.depth_z_m, r = 0.5 * p.hole_diameter_m;
  TriangleMesh mesh;
  const double y_top = p.overlap_m, y_bot = -p.thickness_m;

  // 2-D points (x, z) are shared per position: key by a rounded integer lattice.
  std::vector<Eigen::Vector2d> pts2;
  std::map<std::pair<long, long>, int> index2;
  auto point2 = [&](const Eigen::Vector2d& q) {
    const std::pair<long, long> key{std::lround(q.x() * 1e9), std::lround(q.y() * 1e9)};
    auto [it, fresh] = index2.try_emplace(key, static_cast<int>(pts2.size()));
    if (fresh) pts2.push_back(q);
    return it->second;
  };
  struct Cell {
    std::vector<int> outer, hole;  // 2-D point ids, CCW seen from +y
  };
  std::vector<Cell> cells;
  for (int sx = -1; sx <= 1; sx += 2)
    for (int sz = -1; sz <= 1; sz += 2) {
      const double x0 = sx < 0 ? cx - hx : cx, x1 = sx < 0 ? cx : cx + hx;
      const double z0 = sz < 0 ? cz - hz : cz, z1 = sz < 0 ? cz : cz + hz;
      const Eigen::Vector2d hc(cx + sx * 0.5 * p.hole_spacing_x_m, cz + sz * 0.5 * p.hole_spacing_z_m);
      // Corners in the order that is CCW seen from +y (looking down −y, x → z is CW):
      // traverse (x0,z0) → (x0,z1) → (x1,z1) → (x1,z0).
      const Eigen::Vector2d corner[4] = {{x0, z0}, {x0, z1}, {x1, z1}, {x1, z0}};
      Cell c;
      for (int side = 0; side < 4; ++side)
        for (int s = 0; s < m; ++s) {
          const double t = static_cast<double>(s) / m;
          const Eigen::Vector2d q = (1 - t) * corner[side] + t * corner[(side + 1) % 4];
          c.outer.push_back(point2(q));
          c.hole.push_back(point2(hc + r * (q - hc).normalized()));
        }
      cells.push_back(c);
    }

  // 3-D vertices: every 2-D point on the top and the bottom face.
  const int n2 = static_cast<int>(pts2.size());
  for (int layer = 0; layer < 2; ++layer)
    for (const auto& q : pts2) mesh.vertices.emplace_back(q.x(), layer == 0 ? y_top : y_bot, q.y());
  auto top = [](int id) { return id; };
  auto bot = [n2](int id) { return id + n2; };

  // Faces between the outer ring and the hole, top (normal +y) and bottom (normal −y).
  for (const Cell& c : cells) {
    const int n = static_cast<int>(c.outer.size());
    for (int s = 0; s < n; ++s) {
      const int o0 = c.outer[s], o1 = c.outer[(s + 1) % n];
      const int h0 = c.hole[s], h1 = c.hole[(s + 1) % n];
      mesh.triangles.push_back({top(o0), top(o1), top(h1)});
      mesh.triangles.push_back({top(o0), top(h1), top(h0)});
      mesh.triangles.push_back({bot(o0), bot(h1), bot(o1)});
      mesh.triangles.push_back({bot(o0), bot(h0), bot(h1)});
      // Hole wall: its outward normal points into the hole (towards the axis).
      mesh.triangles.push_back({top(h0), top(h1), bot(h1)});
      mesh.triangles.push_back({top(h0), bot(h1), bot(h0)});
    }
  }
  // Outer side walls: boundary edges of the top face that are used once.
  std::map<std::pair<int, int>, int> edge_use;
  for (const Cell& c : cells) {
    const int n = static_cast<int>(c.outer.size());
    for (int s = 0; s < n; ++s) ++edge_use[{c.outer[s], c.outer[(s + 1) % n]}];
  }
  for (const auto& [e, count] : edge_use) {
    if (edge_use.count({e.second, e.first})) continue;  // interior: shared by two cells
    const int a = e.first, b = e.second;  // top face traverses a → b
    mesh.triangles.push_back({top(b), top(a), bot(a)});
    mesh.triangles.push_back({top(b), bot(a), bot(b)});
  }
  return mesh;
}

TriangleMesh merge_meshes(const TriangleMesh& a, const TriangleMesh& b) {
  TriangleMesh out = a;
  const int off = static_cast<int>(a.vertices.size());
  out.vertices.insert(out.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (const auto& t : b.triangles) out.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
  return out;
}

TriangleMesh with_bracket(const TriangleMesh& leg, const BracketParams& p, const VoxelGrid& grid) {
  return merge_meshes(leg, make_bracket(p, 0.5 * grid.nx() * grid.voxel_size_m(), 0.5 * grid.nz() * grid.voxel_size_m()));
}

}  // namespace tarsus
