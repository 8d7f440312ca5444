// Multiresolution Reeb graph similarity (Hilaga et al. 2001) on the meshes the evaluation
// uses: voxel shapes → shape/build_surface (smoothed, decimated).
#include "tarsus/analysis/reeb_graph.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "tarsus/core/error.hpp"
#include "tarsus/shape/surface.hpp"

namespace {

using tarsus::TriangleMesh;
using tarsus::VoxelGrid;
using namespace tarsus::analysis;

TriangleMesh surface(const VoxelGrid& g) { return tarsus::build_surface(g).mesh; }

// A box rod of w×len×w voxels along y, centred in x and z of a 16×32×16 grid.
VoxelGrid rod(int len, int w = 4) {
  VoxelGrid g;
  const int lo = (16 - w) / 2;
  for (int j = 0; j < len; ++j)
    for (int i = lo; i < lo + w; ++i)
      for (int k = lo; k < lo + w; ++k) g.set(i, j, k, true);
  return g;
}

VoxelGrid ball(double radius) {
  VoxelGrid g(16, 32, 16, 0.005);
  for (int j = 0; j < 32; ++j)
    for (int i = 0; i < 16; ++i)
      for (int k = 0; k < 16; ++k) {
        const double dx = i + 0.5 - 8, dy = j + 0.5 - 8, dz = k + 0.5 - 8;
        g.set(i, j, k, dx * dx + dy * dy + dz * dz <= radius * radius);
      }
  return g;
}

// An L: a rod down y plus a foot along x.
VoxelGrid ell() {
  VoxelGrid g = rod(28);
  for (int i = 6; i < 16; ++i)
    for (int j = 24; j < 28; ++j)
      for (int k = 6; k < 10; ++k) g.set(i, j, k, true);
  return g;
}

TriangleMesh rotated(const TriangleMesh& m, double angle_rad, const tarsus::Vec3& axis, const tarsus::Vec3& shift) {
  const Eigen::AngleAxisd rot(angle_rad, axis.normalized());
  TriangleMesh out = m;
  for (auto& v : out.vertices) v = rot * v + shift;
  return out;
}

// Vertex indices permuted (and every triangle's vertices cycled, which keeps orientation).
TriangleMesh shuffled(const TriangleMesh& m) {
  const int n = static_cast<int>(m.vertices.size());
  std::vector<int> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  for (int i = n - 1; i > 0; --i) std::swap(perm[i], perm[(i * 7919 + 13) % (i + 1)]);
  TriangleMesh out;
  out.vertices.resize(n);
  for (int v = 0; v < n; ++v) out.vertices[perm[v]] = m.vertices[v];
  for (std::size_t t = m.triangles.size(); t-- > 0;) {
    const auto& tri = m.triangles[t];
    out.triangles.push_back({perm[tri[1]], perm[tri[2]], perm[tri[0]]});
  }
  return out;
}

TEST(ReebGraph, AttributesSumToOnePerLevelAndParentsNest) {
  const ReebGraph g = build_reeb_graph(surface(ell()));
  ASSERT_EQ(g.levels.size(), 5u);
  EXPECT_EQ(g.levels[0].size(), 1u);  // one shell
  for (std::size_t r = 0; r < g.levels.size(); ++r) {
    double a = 0, l = 0;
    for (const auto& n : g.levels[r]) {
      a += n.a;
      l += n.l;
      EXPECT_LT(n.interval, 1 << r);
      if (r > 0) {
        ASSERT_GE(n.parent, 0);
        EXPECT_EQ(g.levels[r - 1][n.parent].interval, n.interval >> 1);
      }
    }
    EXPECT_NEAR(a, 1.0, 1e-9) << "level " << r;
    EXPECT_NEAR(l, 1.0, 1e-9) << "level " << r;
  }
  // An elongated shape spreads over several intervals at the finest level.
  EXPECT_GE(g.levels[4].size(), 4u);
  // μ_n = (μ − min)/max: its minimum is 0, its maximum below 1.
  EXPECT_DOUBLE_EQ(*std::min_element(g.mu_n.begin(), g.mu_n.end()), 0.0);
  EXPECT_LT(*std::max_element(g.mu_n.begin(), g.mu_n.end()), 1.0);
}

TEST(ReebGraph, SelfSimilarityIsOne) {
  for (const VoxelGrid& v : {rod(30), rod(20, 6), ball(6.5), ell()}) {
    const ReebGraph g = build_reeb_graph(surface(v));
    EXPECT_NEAR(reeb_similarity(g, g), 1.0, 1e-12);
  }
}

TEST(ReebGraph, SymmetricAndBounded) {
  const std::vector<ReebGraph> gs{build_reeb_graph(surface(rod(30))), build_reeb_graph(surface(ball(6.5))),
                                  build_reeb_graph(surface(ell())), build_reeb_graph(surface(rod(18, 6)))};
  for (std::size_t i = 0; i < gs.size(); ++i)
    for (std::size_t j = 0; j < gs.size(); ++j) {
      const double s = reeb_similarity(gs[i], gs[j]);
      EXPECT_DOUBLE_EQ(s, reeb_similarity(gs[j], gs[i])) << i << "," << j;
      EXPECT_GE(s, 0.0);
      EXPECT_LE(s, 1.0 + 1e-12);
    }
}

TEST(ReebGraph, InvariantToRigidMotionAndVertexOrder) {
  const TriangleMesh m = surface(ell());
  const ReebGraph g = build_reeb_graph(m);
  const ReebGraph other = build_reeb_graph(surface(rod(30)));
  const double reference = reeb_similarity(g, other);
  const TriangleMesh moved = rotated(m, 1.1, {0.3, 1.0, -0.4}, {0.2, -0.05, 0.7});
  const ReebGraph gr = build_reeb_graph(moved);
  const ReebGraph gs = build_reeb_graph(shuffled(moved));
  EXPECT_NEAR(reeb_similarity(g, gr), 1.0, 1e-9);
  EXPECT_NEAR(reeb_similarity(g, gs), 1.0, 1e-9);
  EXPECT_NEAR(reeb_similarity(gr, other), reference, 1e-9);
  EXPECT_NEAR(reeb_similarity(gs, other), reference, 1e-9);
  // Also with sampled base vertices (farthest-point sampling) the result is close.
  ReebOptions few;
  few.max_base_vertices = 40;
  const double sampled = reeb_similarity(build_reeb_graph(m, few), build_reeb_graph(shuffled(moved), few));
  EXPECT_GT(sampled, 0.9);
}

TEST(ReebGraph, SphereAndRodDifferMoreThanTwoRods) {
  const ReebGraph long_rod = build_reeb_graph(surface(rod(30)));
  const ReebGraph shorter_rod = build_reeb_graph(surface(rod(27)));
  const ReebGraph sphere = build_reeb_graph(surface(ball(6.5)));
  const double rods = reeb_similarity(long_rod, shorter_rod);
  const double sphere_rod = reeb_similarity(sphere, long_rod);
  EXPECT_GT(rods, 0.85);
  EXPECT_LT(sphere_rod, rods - 0.15);
  std::printf("SIM(rod 30, rod 27) = %.4f, SIM(sphere, rod 30) = %.4f\n", rods, sphere_rod);
}

TEST(ReebGraph, ScaleInvariant) {
  const TriangleMesh m = surface(ell());
  TriangleMesh big = m;
  for (auto& v : big.vertices) v *= 2.5;
  EXPECT_NEAR(reeb_similarity(build_reeb_graph(m), build_reeb_graph(big)), 1.0, 1e-9);
}

TEST(ReebGraph, BadInput) {
  EXPECT_THROW(build_reeb_graph(TriangleMesh{}), tarsus::InputError);
  ReebOptions o;
  o.resolution = 9;
  EXPECT_THROW(build_reeb_graph(surface(rod(10)), o), tarsus::InputError);
  ReebOptions r3;
  r3.resolution = 3;
  EXPECT_THROW(reeb_similarity(build_reeb_graph(surface(rod(10))), build_reeb_graph(surface(rod(10)), r3)),
               tarsus::InputError);
}

}  // namespace

namespace {

TEST(ReebGraph, MidpointSubdivisionKeepsTheSurface) {
  const TriangleMesh m = surface(ell());
  const TriangleMesh s = subdivide_midpoint(m);
  EXPECT_EQ(s.triangles.size(), 4 * m.triangles.size());
  // Closed surface: V − E + F is unchanged (new vertices = edges, new edges = 2E + 3F).
  const long e = static_cast<long>(3 * m.triangles.size() / 2);
  EXPECT_EQ(static_cast<long>(s.vertices.size()), static_cast<long>(m.vertices.size()) + e);
  double a = 0, b = 0;
  for (const auto& t : m.triangles)
    a += 0.5 * (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).norm();
  for (const auto& t : s.triangles)
    b += 0.5 * (s.vertices[t[1]] - s.vertices[t[0]]).cross(s.vertices[t[2]] - s.vertices[t[0]]).norm();
  EXPECT_NEAR(a, b, 1e-12);
}

}  // namespace

// Re-meshing and a small synthetic set (rods, forks, plates). Shapes are boxes of voxels
// (a "box" is [i0, i1) × [j0, j1) × [k0, k1) in a 16×32×16 grid), meshed like a leg.
namespace {

struct Box {
  int i0, i1, j0, j1, k0, k1;
};

// The union of boxes at `refine` voxels per unit (refine = 2: a 32×64×32 grid of 2.5 mm).
VoxelGrid boxes(const std::vector<Box>& bs, int refine = 1) {
  VoxelGrid g(16 * refine, 32 * refine, 16 * refine, 0.005 / refine);
  for (const Box& b : bs)
    for (int j = b.j0 * refine; j < b.j1 * refine; ++j)
      for (int i = b.i0 * refine; i < b.i1 * refine; ++i)
        for (int k = b.k0 * refine; k < b.k1 * refine; ++k) g.set(i, j, k, true);
  return g;
}

std::vector<Box> rod_boxes(int len, int w) { return {{8 - w / 2, 8 - w / 2 + w, 0, len, 8 - w / 2, 8 - w / 2 + w}}; }
// A stem down to y = split, a bridge, two prongs `gap` voxels apart down to y = len.
std::vector<Box> fork_boxes(int split, int len, int gap) {
  const int l0 = 8 - gap / 2 - 3, r0 = 8 + (gap + 1) / 2;
  return {{6, 10, 0, split, 6, 10}, {l0, r0 + 3, split - 3, split, 6, 10}, {l0, l0 + 3, split, len, 6, 10},
          {r0, r0 + 3, split, len, 6, 10}};
}
std::vector<Box> plate_boxes(int len, int width, int thick) {
  return {{8 - width / 2, 8 - width / 2 + width, 0, len, 8 - thick / 2, 8 - thick / 2 + thick}};
}

struct Shape {
  std::string name, cls;
  std::vector<Box> b;
};

const std::vector<Shape>& synthetic_shapes() {
  static const std::vector<Shape> shapes = {
      {"rod 30x4", "rod", rod_boxes(30, 4)},           {"rod 26x4", "rod", rod_boxes(26, 4)},
      {"rod 30x3", "rod", rod_boxes(30, 3)},           {"fork 14/30 gap 4", "fork", fork_boxes(14, 30, 4)},
      {"fork 12/30 gap 6", "fork", fork_boxes(12, 30, 6)}, {"fork 16/28 gap 4", "fork", fork_boxes(16, 28, 4)},
      {"plate 28x14x2", "plate", plate_boxes(28, 14, 2)}, {"plate 24x14x2", "plate", plate_boxes(24, 14, 2)},
      {"plate 28x12x3", "plate", plate_boxes(28, 12, 3)}};
  return shapes;
}

// Rods, forks and plates: every shape's most similar other shape is of its own class, and
// every class is more similar within itself (mean over pairs) than to each other class.
// Measured (R = 4, defaults): within rods 0.966, forks 0.950, plates 0.937; rod–plate 0.920,
// rod–fork 0.79, fork–plate 0.76. Rods and plates are both one-branch shapes, so MRG tells
// them apart only by how area is spread along μ: their margin is small (≥ 0.01 per shape).
TEST(ReebGraph, SimilarSyntheticShapesScoreHigher) {
  const auto& shapes = synthetic_shapes();
  std::vector<ReebGraph> g;
  for (const auto& s : shapes) g.push_back(build_reeb_graph(surface(boxes(s.b))));
  const std::size_t n = g.size();
  std::vector<std::vector<double>> sim(n, std::vector<double>(n));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) sim[i][j] = reeb_similarity(g[i], g[j]);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t best = i == 0 ? 1 : 0;
    for (std::size_t j = 0; j < n; ++j)
      if (j != i && sim[i][j] > sim[i][best]) best = j;
    EXPECT_EQ(shapes[best].cls, shapes[i].cls) << shapes[i].name << " is closest to " << shapes[best].name;
  }
  const std::vector<std::string> classes = {"rod", "fork", "plate"};
  auto mean_between = [&](const std::string& a, const std::string& b) {
    double s = 0;
    int k = 0;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        if (i != j && shapes[i].cls == a && shapes[j].cls == b) s += sim[i][j], ++k;
    return s / k;
  };
  for (const auto& a : classes)
    for (const auto& b : classes)
      if (a != b) {
        EXPECT_GT(mean_between(a, a), mean_between(a, b) + 0.01) << a << " vs " << b;
        std::printf("SIM %s-%s %.3f (within %s %.3f)\n", a.c_str(), b.c_str(), mean_between(a, b), a.c_str(),
                    mean_between(a, a));
      }
  EXPECT_GT(mean_between("fork", "fork"), mean_between("fork", "rod") + 0.1);  // a branch is clear
}

// Re-meshing: the same shape meshed differently. Tolerances (measured minimum over the nine
// shapes in brackets): twice the voxel resolution (32×64×32 of 2.5 mm, ~4× the faces)
// SIM ≥ 0.90 [0.907]; the decimated surface split at edge midpoints (same surface, 4× the
// faces) SIM ≥ 0.90 [0.946]; decimation to 5 % instead of 10 % of the faces (also changes
// the shape slightly) SIM ≥ 0.85 [0.874]; the shape rotated 90° about the leg axis in the
// grid (re-voxelised, re-meshed) SIM ≥ 0.93 [0.944]. Rigid motions and scaling of one mesh:
// 1e-9 (above). Between classes SIM is 0.76–0.92, so re-meshing moves SIM less than a change
// of class, except rod ↔ plate (0.920) which is within the re-meshing tolerance.
TEST(ReebGraph, InvariantToRemeshingWithinTolerance) {
  for (const auto& s : synthetic_shapes()) {
    const TriangleMesh m = surface(boxes(s.b));
    const ReebGraph g = build_reeb_graph(m);
    tarsus::SurfaceOptions coarse;
    coarse.keep_fraction = 0.05;
    std::vector<Box> turned;
    for (const Box& b : s.b) turned.push_back({b.k0, b.k1, b.j0, b.j1, 16 - b.i1, 16 - b.i0});
    const double fine = reeb_similarity(g, build_reeb_graph(surface(boxes(s.b, 2))));
    const double split = reeb_similarity(g, build_reeb_graph(subdivide_midpoint(m)));
    const double decimated = reeb_similarity(g, build_reeb_graph(tarsus::build_surface(boxes(s.b), coarse).mesh));
    const double rotated90 = reeb_similarity(g, build_reeb_graph(surface(boxes(turned))));
    EXPECT_GE(fine, 0.90) << s.name;
    EXPECT_GE(split, 0.90) << s.name;
    EXPECT_GE(decimated, 0.85) << s.name;
    EXPECT_GE(rotated90, 0.93) << s.name;
    std::printf("%-18s SIM vs 2x resolution %.3f, midpoint split %.3f, 5 %% decimation %.3f, 90 deg %.3f\n",
                s.name.c_str(), fine, split, decimated, rotated90);
  }
}

}  // namespace
