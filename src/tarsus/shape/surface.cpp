#include "tarsus/shape/surface.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "tarsus/shape/decimate.hpp"
#include "tarsus/shape/self_intersection.hpp"
#include "tarsus/shape/union_find.hpp"

namespace tarsus {

namespace {

// Polygons of the cuberille surface with split (manifold) vertices, in voxel units.
// A polygon is a voxel face quad, with a midpoint inserted on each of its edges that lies
// on a grid edge shared by two diagonal voxels (see build_polygons); such polygons are
// fanned around an extra centre vertex.
struct Polygon {
  std::array<int, 8> v{};  // CCW seen from outside
  int n = 0;
  int centre = -1;  // centre vertex when n > 4
};
struct PolySurface {
  std::vector<Vec3> vertices;
  std::vector<Polygon> polygons;
};

// Builds the cuberille surface. Quad corners start as separate slots (face·4 + corner);
// gluing two quads along a shared grid edge unites the slots at its ends, and each
// resulting class becomes one vertex. On a grid edge with four quads (two full voxels
// diagonal across it, i.e. 6-separated there) each voxel's own two quads are glued, and
// each of the two copies of the edge gets its own midpoint vertex: the two copies may
// still share both end vertices (the voxels meet again around both corners), and the
// midpoints keep the mesh a simplicial complex in that case.
PolySurface build_polygons(const VoxelGrid& g) {
  const int nx = g.nx(), ny = g.ny(), nz = g.nz();
  auto corner_index = [&](int i, int j, int k) {
    return (static_cast<std::size_t>(j) * (nz + 1) + k) * (nx + 1) + i;
  };
  struct Face {
    std::array<std::array<int, 3>, 4> corners;
    std::size_t voxel;
  };
  std::vector<Face> faces;
  for (int j = 0; j < ny; ++j)
    for (int k = 0; k < nz; ++k)
      for (int i = 0; i < nx; ++i) {
        if (!g.at(i, j, k)) continue;
        const std::array<int, 3> v{i, j, k};
        for (int a = 0; a < 3; ++a)
          for (int s = -1; s <= 1; s += 2) {
            std::array<int, 3> n = v;
            n[a] += s;
            if (g.get(n[0], n[1], n[2])) continue;
            // Quad on the face of axis a; b, c cyclic so e_b × e_c = e_a (outward for s > 0).
            const int b = (a + 1) % 3, c = (a + 2) % 3;
            static constexpr int kUV[2][4][2] = {{{0, 0}, {0, 1}, {1, 1}, {1, 0}},
                                                 {{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
            Face f;
            f.voxel = g.index(i, j, k);
            for (int q = 0; q < 4; ++q) {
              std::array<int, 3> p = v;
              if (s > 0) p[a] += 1;
              p[b] += kUV[s > 0][q][0];
              p[c] += kUV[s > 0][q][1];
              f.corners[q] = p;
            }
            faces.push_back(f);
          }
      }

  // Grid edge (lower corner × 3 + axis) → incident slots (face·4 + local edge); ≤ 4.
  const std::size_t n_edges = corner_index(nx, ny, nz) * 3 + 3;
  std::vector<std::array<int, 4>> edge_faces(n_edges, {-1, -1, -1, -1});
  std::vector<std::uint8_t> edge_count(n_edges, 0);
  auto edge_of = [&](const std::array<int, 3>& p, const std::array<int, 3>& q) {
    int axis = 0;
    while (p[axis] == q[axis]) ++axis;
    const std::array<int, 3>& lo = p[axis] < q[axis] ? p : q;
    return corner_index(lo[0], lo[1], lo[2]) * 3 + static_cast<std::size_t>(axis);
  };
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int e = 0; e < 4; ++e) {
      const std::size_t key = edge_of(faces[f].corners[e], faces[f].corners[(e + 1) % 4]);
      edge_faces[key][edge_count[key]++] = static_cast<int>(f * 4 + e);
    }

  UnionFind uf(faces.size() * 4);
  // Face f's edge e runs corner e → e+1; glued edges run in opposite directions.
  auto glue = [&](int s1, int s2) {
    const int f1 = s1 / 4, e1 = s1 % 4, f2 = s2 / 4, e2 = s2 % 4;
    uf.unite(f1 * 4 + e1, f2 * 4 + (e2 + 1) % 4);
    uf.unite(f1 * 4 + (e1 + 1) % 4, f2 * 4 + e2);
  };
  PolySurface out;
  std::vector<int> midpoint(faces.size() * 4, -1);  // per slot (face·4 + local edge)
  for (std::size_t key = 0; key < n_edges; ++key) {
    const int n = edge_count[key];
    if (n == 0) continue;
    const auto& s = edge_faces[key];
    if (n == 2) {
      glue(s[0], s[1]);
    } else if (n == 4) {
      for (int p = 0; p < 4; ++p)
        for (int q = p + 1; q < 4; ++q)
          if (faces[s[p] / 4].voxel == faces[s[q] / 4].voxel) {
            glue(s[p], s[q]);
            const Face& f = faces[s[p] / 4];
            const auto& a = f.corners[s[p] % 4];
            const auto& b = f.corners[(s[p] % 4 + 1) % 4];
            midpoint[s[p]] = midpoint[s[q]] = static_cast<int>(out.vertices.size());
            out.vertices.emplace_back(0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]),
                                      0.5 * (a[2] + b[2]));
          }
    } else {
      throw std::logic_error("cuberille: grid edge with an odd number of faces");
    }
  }

  std::vector<int> vertex_of_root(faces.size() * 4, -1);
  out.polygons.resize(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    Polygon& poly = out.polygons[f];
    for (int q = 0; q < 4; ++q) {
      const int r = uf.find(static_cast<int>(f * 4 + q));
      if (vertex_of_root[r] < 0) {
        vertex_of_root[r] = static_cast<int>(out.vertices.size());
        const auto& p = faces[f].corners[q];
        out.vertices.emplace_back(p[0], p[1], p[2]);
      }
      poly.v[poly.n++] = vertex_of_root[r];
      if (midpoint[f * 4 + q] >= 0) poly.v[poly.n++] = midpoint[f * 4 + q];
    }
    if (poly.n > 4) {
      Vec3 c = Vec3::Zero();
      for (int q = 0; q < 4; ++q) {
        const auto& p = faces[f].corners[q];
        c += Vec3(p[0], p[1], p[2]);
      }
      poly.centre = static_cast<int>(out.vertices.size());
      out.vertices.push_back(c / 4.0);
    }
  }
  return out;
}

// Taubin λ|μ smoothing with the uniform umbrella operator over polygon edges (and the
// spokes to centre vertices).
void taubin_smooth(PolySurface& s, const SurfaceOptions& opt) {
  const std::size_t nv = s.vertices.size();
  // Neighbour lists in CSR form. Each polygon edge a → b adds b to a's list; on a closed
  // oriented surface the neighbouring polygon holds b → a, so every neighbour is listed
  // exactly once. Spokes are added in both directions.
  std::vector<int> degree(nv, 0);
  for (const auto& p : s.polygons)
    for (int e = 0; e < p.n; ++e) {
      ++degree[p.v[e]];
      if (p.centre >= 0) {
        ++degree[p.v[e]];
        ++degree[p.centre];
      }
    }
  std::vector<int> start(nv + 1, 0);
  for (std::size_t v = 0; v < nv; ++v) start[v + 1] = start[v] + degree[v];
  std::vector<int> nbr(static_cast<std::size_t>(start[nv]));
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (const auto& p : s.polygons)
    for (int e = 0; e < p.n; ++e) {
      nbr[fill[p.v[e]]++] = p.v[(e + 1) % p.n];
      if (p.centre >= 0) {
        nbr[fill[p.v[e]]++] = p.centre;
        nbr[fill[p.centre]++] = p.v[e];
      }
    }
  std::vector<char> on_top(nv);
  for (std::size_t v = 0; v < nv; ++v) on_top[v] = s.vertices[v].y() == 0.0;

  std::vector<Vec3> lap(nv);
  auto step = [&](double w) {
    for (std::size_t v = 0; v < nv; ++v) {
      Vec3 sum = Vec3::Zero();
      for (int q = start[v]; q < start[v + 1]; ++q) sum += s.vertices[nbr[q]];
      lap[v] = sum / (start[v + 1] - start[v]) - s.vertices[v];
    }
    for (std::size_t v = 0; v < nv; ++v) {
      if (on_top[v]) lap[v].y() = 0.0;
      s.vertices[v] += w * lap[v];
    }
  };
  for (int it = 0; it < opt.smooth_iterations; ++it) {
    step(opt.taubin_lambda);
    step(opt.taubin_mu);
  }
}

TriangleMesh triangulate(const PolySurface& s) {
  TriangleMesh m;
  m.vertices = s.vertices;
  m.triangles.reserve(2 * s.polygons.size());
  for (const auto& p : s.polygons) {
    const auto& q = p.v;
    if (p.centre >= 0) {
      for (int e = 0; e < p.n; ++e) m.triangles.push_back({p.centre, q[e], q[(e + 1) % p.n]});
    } else if ((s.vertices[q[0]] - s.vertices[q[2]]).squaredNorm() <=
               (s.vertices[q[1]] - s.vertices[q[3]]).squaredNorm()) {
      // Split along the shorter diagonal (after smoothing the quads are not planar).
      m.triangles.push_back({q[0], q[1], q[2]});
      m.triangles.push_back({q[0], q[2], q[3]});
    } else {
      m.triangles.push_back({q[0], q[1], q[3]});
      m.triangles.push_back({q[1], q[2], q[3]});
    }
  }
  return m;
}

// Moves every vertex v along its (area-weighted) normal by w_v·δ, δ = (V_target − V)/A_w,
// four passes: first order in δ the volume changes by A_w·δ, A_w = Σ over faces of the
// area times the mean weight of its corners (with every w_v = 1, the area). Vertices on
// y = 0 move within the plane.
void offset_to_volume(TriangleMesh& m, double target_volume, const std::vector<double>& weight) {
  std::vector<Vec3> normal(m.vertices.size());
  for (int pass = 0; pass < 4; ++pass) {
    std::fill(normal.begin(), normal.end(), Vec3::Zero());
    double volume = 0.0, area = 0.0;
    for (const auto& t : m.triangles) {
      const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
      const Vec3 n = (b - a).cross(c - a);  // twice the area, outward
      volume += a.dot(b.cross(c)) / 6.0;
      const double w = weight[t[0]] + weight[t[1]] + weight[t[2]];
      area += w == 3.0 ? 0.5 * n.norm() : 0.5 * n.norm() * w / 3.0;
      for (int q = 0; q < 3; ++q) normal[t[q]] += n;
    }
    if (area <= 0.0) return;
    const double delta = (target_volume - volume) / area;
    for (std::size_t v = 0; v < m.vertices.size(); ++v) {
      Vec3 n = normal[v];
      if (m.vertices[v].y() == 0.0) n.y() = 0.0;
      const double len = n.norm();
      if (len > 0.0 && weight[v] > 0.0) m.vertices[v] += (weight[v] * delta / len) * n;
    }
  }
}

// Volume restoration that never makes the surface cross itself. The offset can close a
// thin gap (a narrow slot between two splines, two parts meeting along a voxel edge), so
// after each try the weight of every vertex of a crossing face is halved (1, ½, ¼, then 0:
// that vertex stays where decimation left it) and the offset redone, the other vertices
// carrying more of the volume. A mesh without crossings takes one try and comes out
// exactly as before; if crossings remain after kMaxTries the decimated surface is kept. A surface
// that crosses itself before the offset (OpenMesh's decimater has no guard) gets the plain offset.
void restore_volume(TriangleMesh& m, double target_volume) {
  constexpr int kMaxTries = 12;
  std::vector<double> weight(m.vertices.size(), 1.0);
  if (find_self_intersection(m)) {
    offset_to_volume(m, target_volume, weight);
    return;
  }
  const std::vector<Vec3> decimated = m.vertices;
  for (int attempt = 0; attempt < kMaxTries; ++attempt) {
    m.vertices = decimated;
    offset_to_volume(m, target_volume, weight);
    const auto crossings = find_self_intersections(m);
    if (crossings.empty()) return;
    std::vector<char> hit(m.vertices.size(), 0);
    for (const auto& [a, b] : crossings)
      for (int t : {a, b})
        for (int q = 0; q < 3; ++q) hit[m.triangles[t][q]] = 1;
    for (std::size_t v = 0; v < weight.size(); ++v)
      if (hit[v]) weight[v] = weight[v] > 0.2 ? 0.5 * weight[v] : 0.0;  // 1, ½, ¼, then 0
  }
  m.vertices = decimated;
}

}  // namespace

TriangleMesh cuberille_surface(const VoxelGrid& grid) { return triangulate(build_polygons(grid)); }

SurfaceResult build_surface(const VoxelGrid& grid, const SurfaceOptions& opt) {
  SurfaceResult res;
  PolySurface poly = build_polygons(grid);
  if (poly.polygons.empty()) return res;
  taubin_smooth(poly, opt);
  TriangleMesh tri = triangulate(poly);
  res.faces_before_decimation = tri.triangles.size();
  if (opt.decimate) {
    DecimateOptions d;
    d.target_faces = static_cast<std::size_t>(
        std::lround(opt.keep_fraction * static_cast<double>(tri.triangles.size())));
    d.max_normal_deviation_deg = opt.max_normal_deviation_deg;
    d.prevent_self_intersection = opt.prevent_self_intersection;
    res.mesh = opt.use_openmesh ? decimate_openmesh(tri, d) : decimate_quadric(tri, d);
  } else {
    res.mesh = std::move(tri);
  }
  res.faces_after_decimation = res.mesh.triangles.size();
  if (opt.restore_volume) {
    if (opt.prevent_self_intersection)
      restore_volume(res.mesh, static_cast<double>(grid.count()));
    else
      offset_to_volume(res.mesh, static_cast<double>(grid.count()),
                       std::vector<double>(res.mesh.vertices.size(), 1.0));
  }
  const double h = grid.voxel_size_m();
  for (Vec3& p : res.mesh.vertices) p *= h;
  return res;
}

}  // namespace tarsus
