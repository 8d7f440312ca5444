#include "tarsus/analysis/reeb_graph.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <tuple>
#include <unordered_map>
#include <utility>

#include "tarsus/core/error.hpp"
#include "tarsus/shape/union_find.hpp"

namespace tarsus::analysis {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Adjacency {
  std::vector<int> offset;  // (n_vertices + 1) CSR offsets
  std::vector<int> target;
  std::vector<double> length_m;
};

Adjacency build_adjacency(const TriangleMesh& mesh) {
  const int nv = static_cast<int>(mesh.vertices.size());
  std::vector<std::pair<int, int>> edges;
  edges.reserve(mesh.triangles.size() * 3);
  for (const auto& t : mesh.triangles)
    for (int e = 0; e < 3; ++e) {
      const int a = t[e], b = t[(e + 1) % 3];
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  Adjacency adj;
  adj.offset.assign(nv + 1, 0);
  for (const auto& [a, b] : edges) {
    ++adj.offset[a + 1];
    ++adj.offset[b + 1];
  }
  for (int v = 0; v < nv; ++v) adj.offset[v + 1] += adj.offset[v];
  adj.target.resize(edges.size() * 2);
  adj.length_m.resize(edges.size() * 2);
  std::vector<int> fill(adj.offset.begin(), adj.offset.end() - 1);
  for (const auto& [a, b] : edges) {
    const double len = (mesh.vertices[a] - mesh.vertices[b]).norm();
    adj.target[fill[a]] = b;
    adj.length_m[fill[a]++] = len;
    adj.target[fill[b]] = a;
    adj.length_m[fill[b]++] = len;
  }
  return adj;
}

// Single-source shortest paths over the edge graph (Dijkstra); unreachable = +inf.
void dijkstra(const Adjacency& adj, int source, std::vector<double>& dist) {
  std::fill(dist.begin(), dist.end(), kInf);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  dist[source] = 0.0;
  queue.emplace(0.0, source);
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > dist[v]) continue;
    for (int k = adj.offset[v]; k < adj.offset[v + 1]; ++k) {
      const double nd = d + adj.length_m[k];
      const int w = adj.target[k];
      if (nd < dist[w]) {
        dist[w] = nd;
        queue.emplace(nd, w);
      }
    }
  }
}

double triangle_area(const TriangleMesh& mesh, const std::array<int, 3>& t) {
  const Vec3& p0 = mesh.vertices[t[0]];
  return 0.5 * (mesh.vertices[t[1]] - p0).cross(mesh.vertices[t[2]] - p0).norm();
}

// Area fraction of a triangle where a linear function with sorted vertex values
// s0 ≤ s1 ≤ s2 is ≤ c (the level set cuts the triangle in a triangle and a quadrilateral).
double fraction_below(double s0, double s1, double s2, double c) {
  if (c <= s0) return 0.0;
  if (c >= s2) return 1.0;
  if (c <= s1) return (c - s0) * (c - s0) / ((s1 - s0) * (s2 - s0));
  return 1.0 - (s2 - c) * (s2 - c) / ((s2 - s1) * (s2 - s0));
}

// A triangle's part inside one finest interval.
struct Piece {
  int triangle = 0;
  int interval = 0;
  double area = 0.0;
  double mu_lo = 0.0, mu_hi = 0.0;
};

// Nodes of one resolution from a labelling of the finest nodes (label = node id, dense).
struct RawNode {
  int interval = 0;
  double area = 0.0;
  double mu_lo = kInf, mu_hi = -kInf;
};

}  // namespace

std::vector<double> geodesic_integral(const TriangleMesh& mesh, int max_base_vertices,
                                      int* n_base) {
  const int nv = static_cast<int>(mesh.vertices.size());
  std::vector<double> vertex_area(nv, 0.0);
  for (const auto& t : mesh.triangles) {
    const double a = triangle_area(mesh, t) / 3.0;
    for (int v : t) vertex_area[v] += a;
  }
  const Adjacency adj = build_adjacency(mesh);
  std::vector<double> mu(nv, 0.0), dist(nv);

  if (nv <= max_base_vertices) {
    for (int b = 0; b < nv; ++b) {
      if (vertex_area[b] <= 0.0) continue;
      dijkstra(adj, b, dist);
      for (int v = 0; v < nv; ++v)
        if (dist[v] < kInf) mu[v] += dist[v] * vertex_area[b];
    }
    if (n_base) *n_base = nv;
    return mu;
  }

  // Farthest-point sampling of base vertices: the first is the vertex of largest area (ties:
  // lowest index); each next one the vertex farthest from all chosen (unreached shells first).
  std::vector<int> base;
  std::vector<std::vector<double>> base_dist;
  std::vector<double> nearest(nv, kInf);
  int next = static_cast<int>(std::max_element(vertex_area.begin(), vertex_area.end()) -
                              vertex_area.begin());
  while (static_cast<int>(base.size()) < max_base_vertices) {
    base.push_back(next);
    dijkstra(adj, next, dist);
    base_dist.push_back(dist);
    int far = -1;
    double far_d = -1.0;
    for (int v = 0; v < nv; ++v) {
      nearest[v] = std::min(nearest[v], dist[v]);
      if (vertex_area[v] > 0.0 && nearest[v] > far_d) {
        far_d = nearest[v];
        far = v;
      }
    }
    if (far < 0 || far_d <= 0.0) break;
    next = far;
  }
  // Geodesic Voronoi cells: each vertex gives its area to the nearest base vertex.
  std::vector<double> base_area(base.size(), 0.0);
  for (int v = 0; v < nv; ++v) {
    std::size_t best = 0;
    for (std::size_t b = 1; b < base.size(); ++b)
      if (base_dist[b][v] < base_dist[best][v]) best = b;
    if (base_dist[best][v] < kInf) base_area[best] += vertex_area[v];
  }
  for (std::size_t b = 0; b < base.size(); ++b)
    for (int v = 0; v < nv; ++v)
      if (base_dist[b][v] < kInf) mu[v] += base_dist[b][v] * base_area[b];
  if (n_base) *n_base = static_cast<int>(base.size());
  return mu;
}

TriangleMesh subdivide_midpoint(const TriangleMesh& mesh) {
  TriangleMesh out;
  out.vertices = mesh.vertices;
  const std::uint64_t nv = mesh.vertices.size();
  std::unordered_map<std::uint64_t, int> midpoint;
  auto mid = [&](int a, int b) {
    const std::uint64_t key = static_cast<std::uint64_t>(std::min(a, b)) * nv + static_cast<std::uint64_t>(std::max(a, b));
    const auto [it, inserted] = midpoint.emplace(key, static_cast<int>(out.vertices.size()));
    if (inserted) out.vertices.push_back(0.5 * (mesh.vertices[a] + mesh.vertices[b]));
    return it->second;
  };
  for (const auto& t : mesh.triangles) {
    const int ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
    out.triangles.push_back({t[0], ab, ca});
    out.triangles.push_back({ab, t[1], bc});
    out.triangles.push_back({ca, bc, t[2]});
    out.triangles.push_back({ab, bc, ca});
  }
  return out;
}

ReebGraph build_reeb_graph(const TriangleMesh& input, const ReebOptions& opt) {
  if (input.empty()) throw InputError("reeb graph", "mesh", "is empty (no triangles)");
  if (opt.resolution < 0 || opt.resolution > 8)
    throw InputError("reeb graph", "resolution",
                     "value " + std::to_string(opt.resolution) + " out of range [0, 8]");
  if (opt.max_base_vertices < 1)
    throw InputError("reeb graph", "max_base_vertices",
                     "value " + std::to_string(opt.max_base_vertices) + " must be ≥ 1");
  if (opt.subdivisions < 0 || opt.subdivisions > 3)
    throw InputError("reeb graph", "subdivisions",
                     "value " + std::to_string(opt.subdivisions) + " out of range [0, 3]");
  TriangleMesh refined;
  for (int s = 0; s < opt.subdivisions; ++s) refined = subdivide_midpoint(s == 0 ? input : refined);
  const TriangleMesh& mesh = opt.subdivisions > 0 ? refined : input;
  const int nv = static_cast<int>(mesh.vertices.size());
  const int R = opt.resolution;
  const int K = 1 << R;

  ReebGraph g;
  g.resolution = R;
  const std::vector<double> mu = geodesic_integral(mesh, opt.max_base_vertices, &g.base_vertices);
  const double mu_min = *std::min_element(mu.begin(), mu.end());
  const double mu_max = *std::max_element(mu.begin(), mu.end());
  g.mu_n.resize(nv);
  const double scale = opt.normalise_by_range ? mu_max - mu_min : mu_max;
  for (int v = 0; v < nv; ++v) g.mu_n[v] = scale > 0.0 ? (mu[v] - mu_min) / scale : 0.0;

  auto interval_of = [K](double x) { return std::clamp(static_cast<int>(std::floor(x * K)), 0, K - 1); };

  // 1. Cut every triangle at the finest interval boundaries.
  std::vector<Piece> pieces;
  std::vector<int> first_piece(mesh.triangles.size() + 1, 0);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    first_piece[t] = static_cast<int>(pieces.size());
    const auto& tri = mesh.triangles[t];
    const double area = triangle_area(mesh, tri);
    g.area_m2 += area;
    std::array<double, 3> s{g.mu_n[tri[0]], g.mu_n[tri[1]], g.mu_n[tri[2]]};
    std::sort(s.begin(), s.end());
    const int k0 = interval_of(s[0]), k2 = interval_of(s[2]);
    if (k0 == k2 || s[2] - s[0] <= 0.0) {
      pieces.push_back({static_cast<int>(t), k0, area, s[0], s[2]});
      continue;
    }
    for (int k = k0; k <= k2; ++k) {
      const double lo = static_cast<double>(k) / K, hi = static_cast<double>(k + 1) / K;
      const double f_lo = k == k0 ? 0.0 : fraction_below(s[0], s[1], s[2], lo);
      const double f_hi = k == k2 ? 1.0 : fraction_below(s[0], s[1], s[2], hi);
      const double a = area * (f_hi - f_lo);
      if (a <= 0.0) continue;
      pieces.push_back({static_cast<int>(t), k, a, std::max(lo, s[0]), std::min(hi, s[2])});
    }
  }
  first_piece[mesh.triangles.size()] = static_cast<int>(pieces.size());
  auto piece_of = [&](int t, int k) {
    for (int p = first_piece[t]; p < first_piece[t + 1]; ++p)
      if (pieces[p].interval == k) return p;
    return -1;
  };

  // 2. Finest nodes: pieces in the same interval joined across shared edges.
  UnionFind uf(pieces.size());
  std::unordered_map<std::uint64_t, int> edge_owner;  // undirected edge → first triangle
  edge_owner.reserve(mesh.triangles.size() * 2);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    for (int e = 0; e < 3; ++e) {
      const int a = std::min(tri[e], tri[(e + 1) % 3]), b = std::max(tri[e], tri[(e + 1) % 3]);
      const std::uint64_t key = static_cast<std::uint64_t>(a) * static_cast<std::uint64_t>(nv) +
                                static_cast<std::uint64_t>(b);
      const auto [it, inserted] = edge_owner.emplace(key, static_cast<int>(t));
      if (inserted) continue;
      const int other = it->second;
      const double e_lo = std::min(g.mu_n[a], g.mu_n[b]), e_hi = std::max(g.mu_n[a], g.mu_n[b]);
      for (int k = interval_of(e_lo); k <= interval_of(e_hi); ++k) {
        // The edge must run through interval k over a stretch (or lie inside it).
        const double lo = std::max(e_lo, static_cast<double>(k) / K);
        const double hi = std::min(e_hi, static_cast<double>(k + 1) / K);
        if (hi <= lo && e_hi > e_lo) continue;
        const int p = piece_of(static_cast<int>(t), k), q = piece_of(other, k);
        if (p >= 0 && q >= 0) uf.unite(p, q);
      }
    }
  }
  std::vector<int> finest_id(pieces.size(), -1);
  int n_finest = 0;
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    const int r = uf.find(static_cast<int>(p));
    if (finest_id[r] < 0) finest_id[r] = n_finest++;
    finest_id[p] = finest_id[r];
  }
  std::vector<RawNode> finest(n_finest);
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    RawNode& n = finest[finest_id[p]];
    n.interval = pieces[p].interval;
    n.area += pieces[p].area;
    n.mu_lo = std::min(n.mu_lo, pieces[p].mu_lo);
    n.mu_hi = std::max(n.mu_hi, pieces[p].mu_hi);
  }
  // Finest nodes touching across an interval boundary (inside one triangle).
  std::vector<std::pair<int, int>> touching;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int p = first_piece[t]; p + 1 < first_piece[t + 1]; ++p)
      touching.emplace_back(finest_id[p], finest_id[p + 1]);
  std::sort(touching.begin(), touching.end());
  touching.erase(std::unique(touching.begin(), touching.end()), touching.end());

  // 3. Every resolution r from the finest nodes: merge touching nodes in one interval.
  std::vector<std::vector<int>> member_of(R + 1);  // finest node → node id at resolution r
  std::vector<std::vector<RawNode>> raw(R + 1);
  for (int r = R; r >= 0; --r) {
    const int shift = R - r;
    UnionFind ufr(n_finest);
    for (const auto& [x, y] : touching)
      if ((finest[x].interval >> shift) == (finest[y].interval >> shift)) ufr.unite(x, y);
    member_of[r].assign(n_finest, -1);
    std::vector<int> id(n_finest, -1);
    int count = 0;
    for (int f = 0; f < n_finest; ++f) {
      const int root = ufr.find(f);
      if (id[root] < 0) id[root] = count++;
      member_of[r][f] = id[root];
    }
    raw[r].assign(count, RawNode{});
    for (int f = 0; f < n_finest; ++f) {
      RawNode& n = raw[r][member_of[r][f]];
      n.interval = finest[f].interval >> shift;
      n.area += finest[f].area;
      n.mu_lo = std::min(n.mu_lo, finest[f].mu_lo);
      n.mu_hi = std::max(n.mu_hi, finest[f].mu_hi);
    }
  }

  // 4. Attributes, canonical order (interval, μ range, area: independent of vertex order),
  //    parents.
  g.levels.resize(R + 1);
  std::vector<std::vector<int>> canonical(R + 1);  // raw id → sorted index
  for (int r = 0; r <= R; ++r) {
    const auto& nodes = raw[r];
    double len_sum = 0.0;
    for (const auto& n : nodes) len_sum += n.mu_hi - n.mu_lo;
    std::vector<int> order(nodes.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int x, int y) {
      return std::make_tuple(nodes[x].interval, nodes[x].mu_lo, nodes[x].mu_hi, nodes[x].area) <
             std::make_tuple(nodes[y].interval, nodes[y].mu_lo, nodes[y].mu_hi, nodes[y].area);
    });
    canonical[r].assign(nodes.size(), -1);
    for (std::size_t i = 0; i < order.size(); ++i) {
      const RawNode& n = nodes[order[i]];
      canonical[r][order[i]] = static_cast<int>(i);
      ReebNode out;
      out.interval = n.interval;
      out.a = g.area_m2 > 0.0 ? n.area / g.area_m2 : 0.0;
      out.l = len_sum > 0.0 ? (n.mu_hi - n.mu_lo) / len_sum : 1.0 / static_cast<double>(nodes.size());
      out.mu_lo = n.mu_lo;
      out.mu_hi = n.mu_hi;
      g.levels[r].push_back(out);
    }
  }
  for (int r = 1; r <= R; ++r)
    for (int f = 0; f < n_finest; ++f)
      g.levels[r][canonical[r][member_of[r][f]]].parent = canonical[r - 1][member_of[r - 1][f]];
  return g;
}

double reeb_similarity(const ReebGraph& m, const ReebGraph& n, double weight_area) {
  if (m.resolution != n.resolution || m.levels.size() != n.levels.size())
    throw InputError("reeb similarity", "resolution",
                     "graphs of resolution " + std::to_string(m.resolution) + " and " +
                         std::to_string(n.resolution) + " cannot be compared");
  const double w = weight_area;
  auto sim = [w](const ReebNode& x, const ReebNode& y) {
    return w * std::min(x.a, y.a) + (1.0 - w) * std::min(x.l, y.l);
  };
  struct Candidate {
    double sim, diff;
    int i, j;
  };
  double total = 0.0;
  std::vector<int> prev_match;  // node of m at r − 1 → matched node of n (−1: none)
  for (std::size_t r = 0; r < m.levels.size(); ++r) {
    const auto& lm = m.levels[r];
    const auto& ln = n.levels[r];
    std::vector<Candidate> cand;
    for (std::size_t i = 0; i < lm.size(); ++i)
      for (std::size_t j = 0; j < ln.size(); ++j) {
        if (lm[i].interval != ln[j].interval) continue;
        if (r > 0 && (lm[i].parent < 0 || prev_match[lm[i].parent] != ln[j].parent)) continue;
        cand.push_back({sim(lm[i], ln[j]),
                        std::abs(lm[i].a - ln[j].a) + std::abs(lm[i].l - ln[j].l),
                        static_cast<int>(i), static_cast<int>(j)});
      }
    // Greedy by decreasing sim; ties to the closer pair, then a symmetric index order.
    std::sort(cand.begin(), cand.end(), [](const Candidate& x, const Candidate& y) {
      if (x.sim != y.sim) return x.sim > y.sim;
      if (x.diff != y.diff) return x.diff < y.diff;
      return std::make_pair(std::min(x.i, x.j), std::max(x.i, x.j)) <
             std::make_pair(std::min(y.i, y.j), std::max(y.i, y.j));
    });
    std::vector<int> match_m(lm.size(), -1);
    std::vector<char> used_n(ln.size(), 0);
    for (const auto& c : cand) {
      if (match_m[c.i] >= 0 || used_n[c.j]) continue;
      match_m[c.i] = c.j;
      used_n[c.j] = 1;
      total += c.sim;
    }
    prev_match = std::move(match_m);
  }
  return total / static_cast<double>(m.levels.size());
}

}  // namespace tarsus::analysis
