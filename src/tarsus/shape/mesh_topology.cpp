#include "tarsus/shape/mesh_topology.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace tarsus {

namespace {

std::uint64_t edge_key(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

}  // namespace

bool is_closed_oriented_manifold(const TriangleMesh& m) {
  const int nv = static_cast<int>(m.vertices.size());
  if (m.triangles.empty()) return false;
  std::vector<std::uint64_t> directed;
  directed.reserve(3 * m.triangles.size());
  std::vector<int> uses(static_cast<std::size_t>(nv), 0);
  for (const auto& t : m.triangles) {
    for (int c = 0; c < 3; ++c)
      if (t[c] < 0 || t[c] >= nv) return false;
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return false;
    for (int c = 0; c < 3; ++c) {
      directed.push_back(edge_key(t[c], t[(c + 1) % 3]));
      ++uses[t[c]];
    }
  }
  if (std::any_of(uses.begin(), uses.end(), [](int u) { return u == 0; })) return false;
  // Each directed edge exactly once and its reverse exactly once ⇔ each undirected edge
  // is used by two triangles in opposite directions.
  std::sort(directed.begin(), directed.end());
  if (std::adjacent_find(directed.begin(), directed.end()) != directed.end()) return false;
  for (std::uint64_t e : directed) {
    const auto a = static_cast<int>(e >> 32), b = static_cast<int>(e & 0xffffffffu);
    if (!std::binary_search(directed.begin(), directed.end(), edge_key(b, a))) return false;
  }
  // Vertex links: triangle (v, a, b) contributes the link edge a → b. With the edge
  // checks above every link vertex has one successor and one predecessor; the link is a
  // single fan when following successors from any start visits all of them.
  std::vector<std::vector<std::pair<int, int>>> link(static_cast<std::size_t>(nv));
  for (const auto& t : m.triangles)
    for (int c = 0; c < 3; ++c) link[t[c]].emplace_back(t[(c + 1) % 3], t[(c + 2) % 3]);
  for (auto& l : link) {
    std::sort(l.begin(), l.end());
    for (std::size_t q = 0; q + 1 < l.size(); ++q)
      if (l[q].first == l[q + 1].first) return false;
    int cur = l.front().first;
    std::size_t steps = 0;
    do {
      auto it = std::lower_bound(l.begin(), l.end(), std::make_pair(cur, -1));
      if (it == l.end() || it->first != cur) return false;
      cur = it->second;
      ++steps;
    } while (cur != l.front().first && steps <= l.size());
    if (steps != l.size()) return false;
  }
  return true;
}

long euler_characteristic(const TriangleMesh& m) {
  std::vector<std::uint64_t> undirected;
  for (const auto& t : m.triangles)
    for (int c = 0; c < 3; ++c) {
      const int a = t[c], b = t[(c + 1) % 3];
      undirected.push_back(edge_key(std::min(a, b), std::max(a, b)));
    }
  std::sort(undirected.begin(), undirected.end());
  const auto e = std::unique(undirected.begin(), undirected.end()) - undirected.begin();
  return static_cast<long>(m.vertices.size()) - static_cast<long>(e) +
         static_cast<long>(m.triangles.size());
}

int shell_count(const TriangleMesh& m) {
  std::vector<int> parent(m.vertices.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<char> used(m.vertices.size(), 0);
  for (const auto& t : m.triangles)
    for (int c = 0; c < 3; ++c) {
      used[t[c]] = 1;
      parent[find(t[c])] = find(t[(c + 1) % 3]);
    }
  int n = 0;
  for (std::size_t v = 0; v < parent.size(); ++v)
    if (used[v] && find(static_cast<int>(v)) == static_cast<int>(v)) ++n;
  return n;
}

}  // namespace tarsus
