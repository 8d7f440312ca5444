#pragma once
// Multiresolution Reeb graphs (Hilaga, Shinagawa, Kohmura, Kunii, SIGGRAPH 2001,
// "Topology matching for fully automatic similarity estimation of 3D shapes").
//
// 1. μ(v) = ∫_S g(v, p) dp, g the geodesic distance over the surface (Hilaga eq. 2),
//    approximated as Σ_b g(v, b)·area(b) over base vertices b (Dijkstra on the mesh's edge
//    graph). With at most max_base_vertices vertices every vertex is a base vertex with a
//    third of its triangles' area; otherwise base vertices are chosen by geodesic farthest-
//    point sampling and each carries the area of its geodesic Voronoi cell.
// 2. μ_n(v) = (μ(v) − min μ) / max μ (Hilaga eq. 3): scale-invariant; a round shape has a
//    nearly constant μ (μ_n ≈ 0 everywhere), an elongated one a wide μ_n range.
// 3. At resolution r the range [0, 1) is split into 2^r intervals. μ_n is linear on each
//    triangle, so every triangle is cut exactly at the interval boundaries (its area in an
//    interval has a closed form); R-nodes are the connected components of the surface
//    restricted to each interval (pieces of edge-adjacent triangles in the same interval
//    that share a stretch of their common edge are connected). Nodes at resolution r are
//    unions of nodes at r + 1 (the parent relation of Hilaga §4.2).
// 4. Attributes (Hilaga §4.3): a(m) = area(m) / area(S); l(m) = len(m) / Σ_n len(n) over the
//    nodes of the same resolution, len(m) = max μ_n − min μ_n within m.
// 5. Matching (Hilaga §4.4, MPAIR): coarse to fine; at each resolution a pair (m, n) is a
//    candidate when both lie in the same μ_n interval and their parents were matched to each
//    other (at resolution 0 every pair is a candidate); candidates are taken greedily by
//    decreasing sim(m, n) = w·min(a(m), a(n)) + (1 − w)·min(l(m), l(n)) (Hilaga eq. 5), ties
//    to the pair with the smaller attribute difference, each node matched at most once.
//    (The paper's further rule of extending matches along graph edges is not applied.)
// 6. SIM(M, N) = Σ over matched pairs of sim / (R + 1): each resolution contributes at most
//    w·Σa + (1 − w)·Σl = 1, so SIM(M, M) = 1 and 0 ≤ SIM ≤ 1.
#include <vector>

#include "tarsus/shape/mesh.hpp"

namespace tarsus::analysis {

struct ReebOptions {
  int resolution = 4;             // R: finest resolution, 2^R intervals (0..8)
  int max_base_vertices = 2048;   // all vertices are base vertices up to this count
  // Midpoint subdivisions (each splits a triangle in 4) before μ is computed: the shape is
  // unchanged, but Dijkstra on a decimated mesh's few long edges overestimates geodesics.
  int subdivisions = 1;
  double weight_area = 0.5;       // w in sim(m, n)
  // μ_n = (μ − min)/max (Hilaga eq. 3) when false; (μ − min)/(max − min) when true.
  bool normalise_by_range = false;
};

struct ReebNode {
  int interval = 0;    // index of the μ_n interval at this resolution, 0 .. 2^r − 1
  double a = 0.0;      // area share
  double l = 0.0;      // μ-length share
  double mu_lo = 0.0;  // μ_n range covered by the node
  double mu_hi = 0.0;
  int parent = -1;     // node index at resolution r − 1 (−1 at r = 0)
};

struct ReebGraph {
  int resolution = 0;
  std::vector<std::vector<ReebNode>> levels;  // (R + 1) levels, each sorted canonically
  std::vector<double> mu_n;                   // (n_vertices) normalised μ per vertex
  double area_m2 = 0.0;
  int base_vertices = 0;
};

// Unnormalised μ per vertex (Hilaga eq. 2 with base vertices); vertices on another shell
// than a base vertex do not count it. Returns the base vertex count in *n_base if given.
std::vector<double> geodesic_integral(const TriangleMesh& mesh, int max_base_vertices,
                                      int* n_base = nullptr);

// Splits every triangle into 4 at its edge midpoints (shared midpoints: stays a manifold).
TriangleMesh subdivide_midpoint(const TriangleMesh& mesh);

// Throws InputError for an empty mesh or options out of range.
ReebGraph build_reeb_graph(const TriangleMesh& mesh, const ReebOptions& opt = {});

// SIM(M, N) in [0, 1]; the graphs must have the same resolution (InputError otherwise).
double reeb_similarity(const ReebGraph& m, const ReebGraph& n, double weight_area = 0.5);

}  // namespace tarsus::analysis
