#include "tarsus/shape/decimate.hpp"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <queue>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "tarsus/shape/self_intersection.hpp"

namespace tarsus {

namespace {

// Symmetric 4×4 quadric, upper triangle: a² ab ac ad b² bc bd c² cd d².
using Quadric = std::array<double, 10>;

Quadric plane_quadric(const Vec3& n, double d, double w) {
  return {w * n.x() * n.x(), w * n.x() * n.y(), w * n.x() * n.z(), w * n.x() * d, w * n.y() * n.y(),
          w * n.y() * n.z(), w * n.y() * d,     w * n.z() * n.z(), w * n.z() * d, w * d * d};
}

double evaluate(const Quadric& q, const Vec3& p) {
  const double x = p.x(), y = p.y(), z = p.z();
  return q[0] * x * x + 2 * q[1] * x * y + 2 * q[2] * x * z + 2 * q[3] * x + q[4] * y * y +
         2 * q[5] * y * z + 2 * q[6] * y + q[7] * z * z + 2 * q[8] * z + q[9];
}

struct Candidate {
  double cost;
  int u, v;  // collapse u into v
  unsigned stamp_u, stamp_v;
  bool operator>(const Candidate& o) const {
    return std::tie(cost, u, v) > std::tie(o.cost, o.u, o.v);
  }
};

class Simplifier {
 public:
  Simplifier(const TriangleMesh& m, const DecimateOptions& opt)
      : pos_(m.vertices),
        tri_(m.triangles),
        alive_(m.triangles.size(), 1),
        faces_of_(m.vertices.size()),
        quadric_(m.vertices.size(), Quadric{}),
        stamp_(m.vertices.size(), 0),
        cos_max_(std::cos(opt.max_normal_deviation_deg * std::numbers::pi / 180.0)),
        target_(opt.target_faces),
        live_faces_(m.triangles.size()),
        lock_top_(opt.lock_top_plane),
        guard_(opt.prevent_self_intersection) {
    for (std::size_t f = 0; f < tri_.size(); ++f) {
      const auto& t = tri_[f];
      const Vec3 n = (pos_[t[1]] - pos_[t[0]]).cross(pos_[t[2]] - pos_[t[0]]);
      const double area2 = n.norm();
      if (area2 > 0.0) {
        const Vec3 un = n / area2;
        // Area-weighted plane quadric (weight = twice the area).
        const Quadric q = plane_quadric(un, -un.dot(pos_[t[0]]), area2);
        for (int c = 0; c < 3; ++c)
          for (int e = 0; e < 10; ++e) quadric_[t[c]][e] += q[e];
      }
      for (int c = 0; c < 3; ++c) faces_of_[t[c]].push_back(static_cast<int>(f));
    }
    blocked_.assign(pos_.size(), 0);
    if (guard_) init_face_grid();
    for (std::size_t v = 0; v < pos_.size(); ++v) push_edges(static_cast<int>(v), true);
  }

  TriangleMesh run() {
    while (live_faces_ > target_ && !heap_.empty()) {
      const Candidate c = heap_.top();
      heap_.pop();
      if (stamp_[c.u] != c.stamp_u || stamp_[c.v] != c.stamp_v) continue;
      if (!legal(c.u, c.v)) {
        blocked_[c.u] = 1;  // offered again when its neighbourhood changes
        continue;
      }
      collapse(c.u, c.v);
    }
    return compact();
  }

 private:
  void neighbours(int v, std::vector<int>& out) const {
    out.clear();
    for (int f : faces_of_[v])
      for (int c = 0; c < 3; ++c)
        if (tri_[f][c] != v) out.push_back(tri_[f][c]);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }

  // Candidates on the edges of v, both directions (only towards higher indices when
  // initialising, so each edge is pushed once).
  void push_edges(int v, bool higher_only = false) {
    neighbours(v, scratch_);
    for (int w : scratch_) {
      if (higher_only && w < v) continue;
      Quadric q = quadric_[v];
      for (int e = 0; e < 10; ++e) q[e] += quadric_[w][e];
      heap_.push({std::max(0.0, evaluate(q, pos_[w])), v, w, stamp_[v], stamp_[w]});
      heap_.push({std::max(0.0, evaluate(q, pos_[v])), w, v, stamp_[w], stamp_[v]});
    }
  }

  bool legal(int u, int v) {
    if (dead_vertex(u) || dead_vertex(v)) return false;
    // A vertex on the locked plane y = 0 may only merge into another one on it.
    if (lock_top_ && pos_[u].y() == 0.0 && pos_[v].y() != 0.0) return false;
    // Faces on the edge and their opposite vertices.
    int shared = 0;
    std::array<int, 2> opposite{-1, -1};
    for (int f : faces_of_[u]) {
      const auto& t = tri_[f];
      if (t[0] != v && t[1] != v && t[2] != v) continue;
      if (shared == 2) return false;
      for (int c = 0; c < 3; ++c)
        if (t[c] != u && t[c] != v) opposite[shared] = t[c];
      ++shared;
    }
    if (shared != 2 || opposite[0] == opposite[1]) return false;
    // Link condition: common neighbours are exactly the two opposite vertices.
    neighbours(u, nu_);
    neighbours(v, nv_);
    common_.clear();
    std::set_intersection(nu_.begin(), nu_.end(), nv_.begin(), nv_.end(),
                          std::back_inserter(common_));
    if (common_.size() != 2) return false;
    for (int o : opposite) {
      if (!std::binary_search(common_.begin(), common_.end(), o)) return false;
      if (faces_of_[o].size() <= 3) return false;  // would leave a degenerate fold
    }
    // Normal flips of the faces of u that survive (they move from u to v).
    for (int f : faces_of_[u]) {
      const auto& t = tri_[f];
      if (t[0] == v || t[1] == v || t[2] == v) continue;
      std::array<Vec3, 3> p{pos_[t[0]], pos_[t[1]], pos_[t[2]]};
      const Vec3 n0 = (p[1] - p[0]).cross(p[2] - p[0]);
      for (int c = 0; c < 3; ++c)
        if (t[c] == u) p[c] = pos_[v];
      const Vec3 n1 = (p[1] - p[0]).cross(p[2] - p[0]);
      const double l0 = n0.norm(), l1 = n1.norm();
      if (l1 <= 1e-12 * (1.0 + l0)) return false;
      if (l0 > 0.0 && n0.dot(n1) < cos_max_ * l0 * l1) return false;
    }
    return !guard_ || !collapse_crosses(u, v);
  }

  // Face grid for the guard: cubic cells over the mesh's box, about four of the input's
  // faces per cell (measured: 29 ms of processor time per random leg against 34 ms with
  // cells sized for the target count; 9 ms without the guard). A face is listed in every cell its
  // box touches; a moved face is listed again for its new box (stale entries are harmless: the pair
  // test checks the boxes).
  void init_face_grid() {
    lo_ = Vec3::Constant(1e300);
    Vec3 hi = Vec3::Constant(-1e300);
    for (const Vec3& p : pos_) {
      lo_ = lo_.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const Vec3 ext = (hi - lo_).cwiseMax(Vec3::Constant(1e-9));
    const double faces = static_cast<double>(std::max<std::size_t>(tri_.size() / 4, 64));
    cell_ = std::max(std::cbrt(ext.x() * ext.y() * ext.z() / faces), ext.maxCoeff() / 128.0);
    for (int a = 0; a < 3; ++a) dims_[a] = std::max(1, static_cast<int>(std::ceil(ext[a] / cell_)));
    cells_.assign(static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2], {});
    visit_.assign(tri_.size(), 0);
    for (std::size_t f = 0; f < tri_.size(); ++f) list_face(static_cast<int>(f));
  }

  std::array<int, 6> cell_range(const Vec3& lo, const Vec3& hi) const {
    std::array<int, 6> r{};
    for (int a = 0; a < 3; ++a) {
      r[a] = std::clamp(static_cast<int>(std::floor((lo[a] - lo_[a]) / cell_)), 0, dims_[a] - 1);
      r[a + 3] =
          std::clamp(static_cast<int>(std::floor((hi[a] - lo_[a]) / cell_)), 0, dims_[a] - 1);
    }
    return r;
  }

  void list_face(int f) {
    const auto& t = tri_[f];
    const Vec3 lo = pos_[t[0]].cwiseMin(pos_[t[1]]).cwiseMin(pos_[t[2]]);
    const Vec3 hi = pos_[t[0]].cwiseMax(pos_[t[1]]).cwiseMax(pos_[t[2]]);
    const auto r = cell_range(lo, hi);
    for (int z = r[2]; z <= r[5]; ++z)
      for (int y = r[1]; y <= r[4]; ++y)
        for (int x = r[0]; x <= r[3]; ++x)
          cells_[(static_cast<std::size_t>(z) * dims_[1] + y) * dims_[0] + x].push_back(f);
  }

  // Would a face moved by collapsing u into v cross any face of the collapsed mesh? Faces
  // are compared as they would be after the collapse (u renamed v; the two faces on the
  // edge gone).
  bool collapse_crosses(int u, int v) {
    auto after = [&](int f, std::array<int, 3>& t, std::array<Vec3, 3>& p) {
      t = tri_[f];
      for (int c = 0; c < 3; ++c) {
        if (t[c] == u) t[c] = v;
        p[c] = pos_[t[c]];
      }
    };
    for (int f : faces_of_[u]) {
      const auto& tf = tri_[f];
      if (tf[0] == v || tf[1] == v || tf[2] == v) continue;  // removed by the collapse
      std::array<int, 3> ta{};
      std::array<Vec3, 3> pa;
      after(f, ta, pa);
      const Vec3 lo = pa[0].cwiseMin(pa[1]).cwiseMin(pa[2]),
                 hi = pa[0].cwiseMax(pa[1]).cwiseMax(pa[2]);
      const auto r = cell_range(lo, hi);
      ++visit_stamp_;
      for (int z = r[2]; z <= r[5]; ++z)
        for (int y = r[1]; y <= r[4]; ++y)
          for (int x = r[0]; x <= r[3]; ++x)
            for (int g : cells_[(static_cast<std::size_t>(z) * dims_[1] + y) * dims_[0] + x]) {
              if (g == f || !alive_[g] || visit_[g] == visit_stamp_) continue;
              visit_[g] = visit_stamp_;
              const auto& tg = tri_[g];
              const bool has_u = tg[0] == u || tg[1] == u || tg[2] == u;
              const bool has_v = tg[0] == v || tg[1] == v || tg[2] == v;
              if (has_u && has_v) continue;  // removed by the collapse
              std::array<int, 3> tb{};
              std::array<Vec3, 3> pb;
              after(g, tb, pb);
              const Vec3 glo = pb[0].cwiseMin(pb[1]).cwiseMin(pb[2]),
                         ghi = pb[0].cwiseMax(pb[1]).cwiseMax(pb[2]);
              if ((glo.array() > hi.array()).any() || (lo.array() > ghi.array()).any()) continue;
              if (triangles_cross(ta, pa, tb, pb)) return true;
            }
    }
    return false;
  }

  bool dead_vertex(int v) const { return faces_of_[v].empty(); }

  void collapse(int u, int v) {
    for (int f : faces_of_[u]) {
      auto& t = tri_[f];
      if (t[0] == v || t[1] == v || t[2] == v) {
        alive_[f] = 0;
        --live_faces_;
        for (int c = 0; c < 3; ++c)
          if (t[c] != u) {
            auto& l = faces_of_[t[c]];
            l.erase(std::remove(l.begin(), l.end(), f), l.end());
          }
      } else {
        for (int c = 0; c < 3; ++c)
          if (t[c] == u) t[c] = v;
        faces_of_[v].push_back(f);
        if (guard_) list_face(f);
      }
    }
    faces_of_[u].clear();
    for (int e = 0; e < 10; ++e) quadric_[v][e] += quadric_[u][e];
    ++stamp_[v];
    ++stamp_[u];
    // New costs around v. The ring's neighbourhoods changed, so candidates of ring
    // vertices that were refused before are offered again.
    neighbours(v, ring_);
    push_edges(v);
    for (int w : ring_)
      if (blocked_[w]) {
        blocked_[w] = 0;
        push_edges(w);
      }
  }

  TriangleMesh compact() const {
    TriangleMesh out;
    std::vector<int> remap(pos_.size(), -1);
    for (std::size_t f = 0; f < tri_.size(); ++f) {
      if (!alive_[f]) continue;
      std::array<int, 3> t{};
      for (int c = 0; c < 3; ++c) {
        int& r = remap[tri_[f][c]];
        if (r < 0) {
          r = static_cast<int>(out.vertices.size());
          out.vertices.push_back(pos_[tri_[f][c]]);
        }
        t[c] = r;
      }
      out.triangles.push_back(t);
    }
    return out;
  }

  std::vector<Vec3> pos_;
  std::vector<std::array<int, 3>> tri_;
  std::vector<char> alive_;
  std::vector<std::vector<int>> faces_of_;
  std::vector<Quadric> quadric_;
  std::vector<unsigned> stamp_;
  std::vector<char> blocked_;
  double cos_max_;
  std::size_t target_;
  std::size_t live_faces_;
  bool lock_top_;
  bool guard_;
  // Self-intersection guard: face grid (see init_face_grid).
  Vec3 lo_ = Vec3::Zero();
  double cell_ = 1.0;
  std::array<int, 3> dims_{1, 1, 1};
  std::vector<std::vector<int>> cells_;
  std::vector<unsigned> visit_;
  unsigned visit_stamp_ = 0;
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<>> heap_;
  std::vector<int> scratch_, nu_, nv_, common_, ring_;
};

using OMesh = OpenMesh::TriMesh_ArrayKernelT<OpenMesh::DefaultTraitsDouble>;

}  // namespace

TriangleMesh decimate_quadric(const TriangleMesh& mesh, const DecimateOptions& opt) {
  return Simplifier(mesh, opt).run();
}

TriangleMesh decimate_openmesh(const TriangleMesh& in, const DecimateOptions& opt) {
  OMesh om;
  std::vector<OMesh::VertexHandle> vh;
  vh.reserve(in.vertices.size());
  for (const Vec3& p : in.vertices) vh.push_back(om.add_vertex(OMesh::Point(p.x(), p.y(), p.z())));
  for (const auto& t : in.triangles) {
    const auto fh = om.add_face(vh[t[0]], vh[t[1]], vh[t[2]]);
    if (!fh.is_valid()) throw std::logic_error("decimate_openmesh: mesh is not manifold");
  }
  om.request_vertex_status();
  om.request_edge_status();
  om.request_face_status();
  om.request_face_normals();
  om.update_face_normals();
  OpenMesh::Decimater::DecimaterT<OMesh> dec(om);
  OpenMesh::Decimater::ModQuadricT<OMesh>::Handle quadric;
  OpenMesh::Decimater::ModNormalFlippingT<OMesh>::Handle flipping;
  dec.add(quadric);
  dec.add(flipping);
  dec.module(quadric).unset_max_err();
  dec.module(flipping).set_max_normal_deviation(opt.max_normal_deviation_deg);
  dec.initialize();
  dec.decimate_to_faces(0, opt.target_faces);
  om.garbage_collection();
  TriangleMesh out;
  for (const auto v : om.vertices()) {
    const auto& p = om.point(v);
    out.vertices.emplace_back(p[0], p[1], p[2]);
  }
  for (const auto f : om.faces()) {
    std::array<int, 3> t{};
    int c = 0;
    for (const auto v : om.fv_range(f)) t[c++] = v.idx();
    out.triangles.push_back(t);
  }
  return out;
}

}  // namespace tarsus
