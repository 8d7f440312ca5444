#include "tarsus/shape/leg_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <utility>

#include "tarsus/core/error.hpp"
#include "tarsus/shape/decimate.hpp"
#include "tarsus/shape/mass_properties.hpp"
#include "tarsus/shape/mesh_io.hpp"
#include "tarsus/shape/mesh_topology.hpp"
#include "tarsus/shape/self_intersection.hpp"

namespace tarsus {

namespace {

std::string mm(double m) { return format_number(std::round(m * 1e6) / 1e3); }

struct Box {
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
};
Box bounds(const TriangleMesh& m) {
  Box b;
  for (const Vec3& v : m.vertices) {
    b.lo = b.lo.cwiseMin(v);
    b.hi = b.hi.cwiseMax(v);
  }
  return b;
}
std::string box_mm(const Box& b) {
  return "x [" + mm(b.lo.x()) + ", " + mm(b.hi.x()) + "], y [" + mm(b.lo.y()) + ", " + mm(b.hi.y()) +
         "], z [" + mm(b.lo.z()) + ", " + mm(b.hi.z()) + "] mm";
}

// Keeps the given triangles and only the vertices they use (renumbered in order).
TriangleMesh compact(const TriangleMesh& m, const std::vector<bool>& keep_triangle) {
  TriangleMesh out;
  std::vector<int> map(m.vertices.size(), -1);
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    if (!keep_triangle[t]) continue;
    std::array<int, 3> tri{};
    for (int c = 0; c < 3; ++c) {
      const auto v = static_cast<std::size_t>(m.triangles[t][static_cast<std::size_t>(c)]);
      if (map[v] < 0) {
        map[v] = static_cast<int>(out.vertices.size());
        out.vertices.push_back(m.vertices[v]);
      }
      tri[static_cast<std::size_t>(c)] = map[v];
    }
    out.triangles.push_back(tri);
  }
  return out;
}

// Shell id (edge/vertex-connected component) per triangle.
std::vector<int> shell_ids(const TriangleMesh& m, int& n_shells) {
  std::vector<int> parent(m.vertices.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int v) {
    while (parent[static_cast<std::size_t>(v)] != v) {
      parent[static_cast<std::size_t>(v)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(v)])];
      v = parent[static_cast<std::size_t>(v)];
    }
    return v;
  };
  for (const auto& t : m.triangles) {
    const int a = find(t[0]);
    for (int c = 1; c < 3; ++c) {
      const int b = find(t[static_cast<std::size_t>(c)]);
      if (a != b) parent[static_cast<std::size_t>(b)] = a;
    }
  }
  std::map<int, int> id;
  std::vector<int> out;
  out.reserve(m.triangles.size());
  for (const auto& t : m.triangles) {
    const int root = find(t[0]);
    const auto it = id.emplace(root, static_cast<int>(id.size())).first;
    out.push_back(it->second);
  }
  n_shells = static_cast<int>(id.size());
  return out;
}

// "N boundary edges, M edges on more than two triangles, K edges with inconsistent
// orientation" for the message on a mesh that is not a closed oriented manifold.
std::string manifold_defects(const TriangleMesh& m) {
  std::map<std::pair<int, int>, std::pair<int, int>> uses;  // undirected → (forward, backward)
  for (const auto& t : m.triangles)
    for (int c = 0; c < 3; ++c) {
      const int a = t[static_cast<std::size_t>(c)], b = t[static_cast<std::size_t>((c + 1) % 3)];
      auto& u = uses[{std::min(a, b), std::max(a, b)}];
      (a < b ? u.first : u.second) += 1;
    }
  long open = 0, nonmanifold = 0, flipped = 0, degenerate = 0;
  for (const auto& t : m.triangles)
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) ++degenerate;
  for (const auto& [e, u] : uses) {
    const int n = u.first + u.second;
    if (n == 1) ++open;
    else if (n > 2) ++nonmanifold;
    else if (u.first != 1) ++flipped;
  }
  std::string s = std::to_string(open) + " boundary (open) edges, " + std::to_string(nonmanifold) +
                  " edges on more than two triangles, " + std::to_string(flipped) +
                  " edges whose two triangles disagree in orientation";
  if (degenerate > 0) s += ", " + std::to_string(degenerate) + " degenerate triangles";
  if (open == 0 && nonmanifold == 0 && flipped == 0 && degenerate == 0)
    s += " (a vertex where two surfaces touch at a point)";
  return s;
}

}  // namespace

LegMesh check_leg_mesh(TriangleMesh mesh, const std::string& source, const LegMeshOptions& opt) {
  LegMesh out;
  out.faces_read = mesh.face_count();
  if (mesh.empty()) throw InputError(source, "mesh", "has no triangles (empty mesh)");
  for (const Vec3& v : mesh.vertices)
    if (!v.allFinite()) throw InputError(source, "mesh", "has a non-finite vertex coordinate");

  const double h = opt.grid.voxel_size_m, tol = opt.tolerance_m;
  const Vec3 env(opt.grid.nx * h, opt.grid.ny * h, opt.grid.nz * h);  // envelope, m
  const std::string env_mm = mm(env.x()) + " × " + mm(env.y()) + " × " + mm(env.z()) + " mm";

  // Scale, before anything that depends on it.
  {
    const Box b = bounds(mesh);
    const double extent = (b.hi - b.lo).maxCoeff();
    const std::string unit = opt.unit_per_m == 1.0 ? "m" : opt.unit_per_m == 1000.0 ? "mm" : "";
    if (extent > 10.0 * env.maxCoeff()) {
      throw InputError(source, "scale",
                       "largest extent " + mm(extent) + " mm is " + format_number(std::round(extent / env.y())) +
                           "× the leg length (envelope " + env_mm + ")" +
                           (unit == "m" ? "; the file looks like millimetres: use --unit mm" : "; wrong unit?"));
    }
    if (extent < env.y() / 20.0) {
      throw InputError(source, "scale",
                       "largest extent " + mm(extent) + " mm is below 1/20 of the " + mm(env.y()) +
                           " mm leg length" +
                           (unit == "mm" ? "; the file looks like metres: use --unit m" : "; wrong unit?"));
    }
  }

  // Unused vertices (OBJ files may carry them).
  {
    std::vector<bool> used(mesh.vertices.size(), false);
    for (const auto& t : mesh.triangles)
      for (int v : t) {
        if (v < 0 || static_cast<std::size_t>(v) >= mesh.vertices.size())
          throw InputError(source, "mesh", "triangle index " + std::to_string(v) + " out of range");
        used[static_cast<std::size_t>(v)] = true;
      }
    const auto unused = std::count(used.begin(), used.end(), false);
    if (unused > 0) {
      mesh = compact(mesh, std::vector<bool>(mesh.triangles.size(), true));
      out.warnings.push_back("removed " + std::to_string(unused) + " unused vertices");
    }
  }

  // The print-only bracket: a separate shell wholly at y ≤ tolerance reaching above y = 0.
  {
    int n_shells = 0;
    const std::vector<int> shell = shell_ids(mesh, n_shells);
    if (n_shells > 1) {
      std::vector<Box> sb(static_cast<std::size_t>(n_shells));
      for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        for (int v : mesh.triangles[t]) {
          Box& b = sb[static_cast<std::size_t>(shell[t])];
          b.lo = b.lo.cwiseMin(mesh.vertices[static_cast<std::size_t>(v)]);
          b.hi = b.hi.cwiseMax(mesh.vertices[static_cast<std::size_t>(v)]);
        }
      std::vector<bool> keep(mesh.triangles.size(), true);
      int dropped = 0;
      for (int s = 0; s < n_shells; ++s) {
        const Box& b = sb[static_cast<std::size_t>(s)];
        if (b.hi.y() <= tol && b.lo.y() < -tol) {
          ++dropped;
          out.warnings.push_back("dropped a shell at " + box_mm(b) +
                                 " above the mounting face (the print-only bracket; not simulated)");
          for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
            if (shell[t] == s) keep[t] = false;
        }
      }
      if (dropped > 0 && dropped < n_shells) mesh = compact(mesh, keep);
    }
  }

  if (!is_closed_oriented_manifold(mesh))
    throw InputError(source, "mesh",
                     "is not a closed, oriented 2-manifold: " + manifold_defects(mesh) +
                         " (a leg must be a watertight solid)");
  if (mass_properties(mesh, 1.0).volume_m3 < 0.0) {
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
    out.warnings.push_back("all triangles faced inwards (negative volume): flipped them");
  }
  if (const auto hit = find_self_intersection(mesh)) {
    const auto& t = mesh.triangles[static_cast<std::size_t>(hit->first)];
    const Vec3 c = (mesh.vertices[static_cast<std::size_t>(t[0])] + mesh.vertices[static_cast<std::size_t>(t[1])] +
                    mesh.vertices[static_cast<std::size_t>(t[2])]) / 3.0;
    const std::string what = "triangles " + std::to_string(hit->first) + " and " + std::to_string(hit->second) +
                             " cross near (" + mm(c.x()) + ", " + mm(c.y()) + ", " + mm(c.z()) + ") mm";
    if (!opt.allow_self_intersection)
      throw InputError(source, "mesh",
                       "is self-intersecting: " + what + " (--allow-self-intersection evaluates it anyway)");
    out.warnings.push_back("self-intersecting (" + what +
                           "): voxels by the non-zero winding rule, overlaps counted twice in the mass");
  }

  if (opt.align) {
    const Box b = bounds(mesh);
    const Vec3 shift(0.5 * env.x() - 0.5 * (b.lo.x() + b.hi.x()), -b.lo.y(),
                     0.5 * env.z() - 0.5 * (b.lo.z() + b.hi.z()));
    for (Vec3& v : mesh.vertices) v += shift;
    if (shift.norm() > 0.0)
      out.warnings.push_back("--align: translated by (" + mm(shift.x()) + ", " + mm(shift.y()) + ", " +
                             mm(shift.z()) + ") mm into the grid frame");
  }

  // Envelope and mounting face.
  const Box b = bounds(mesh);
  const double etol = opt.envelope_tolerance_m;
  if ((b.lo.array() < -etol).any() || (b.hi.array() > env.array() + etol).any())
    throw InputError(source, "envelope",
                     "bounding box " + box_mm(b) + " leaves the " + env_mm + " grid (x, z ∈ [0, " + mm(env.x()) +
                         "], y ∈ [0, " + mm(env.y()) + "] mm, tolerance " + mm(etol) +
                         " mm); the mesh must be in the grid frame of `tarsus shape` (or use --align)");
  if (b.lo.y() > tol)
    throw InputError(source, "mounting_face",
                     "lowest y is " + mm(b.lo.y()) + " mm; the mounting face must lie on y = 0 (± " + mm(tol) +
                         " mm; or use --align)");
  const double reach = env.y() - 0.5 * h;
  if (opt.check_length && b.hi.y() < reach)
    throw InputError(source, "length",
                     "the leg reaches y = " + mm(b.hi.y()) + " mm; it must span the grid length (reach at least " +
                         mm(reach) + " mm, the centre of the bottom voxel layer; legs are " + mm(env.y()) +
                         " mm long, DESIGN §2); a leg written by `tarsus shape` or `tarsus export`: give its "
                         "voxels too (--voxels, from their --voxels)");

  if (mesh.face_count() > opt.max_faces) {
    DecimateOptions d;
    d.target_faces = opt.max_faces;
    const std::size_t before = mesh.face_count();
    mesh = decimate_quadric(mesh, d);
    out.warnings.push_back("decimated " + std::to_string(before) + " → " + std::to_string(mesh.face_count()) +
                           " triangles for the stride");
  }
  out.mesh = std::move(mesh);
  return out;
}

LegMesh load_leg_mesh(const std::string& path, const LegMeshOptions& opt) {
  return check_leg_mesh(read_mesh_file(path, opt.unit_per_m), path, opt);
}

}  // namespace tarsus
