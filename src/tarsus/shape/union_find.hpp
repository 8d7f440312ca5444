#pragma once
// Disjoint sets over 0..n−1 with path halving. unite() makes the smaller root the
// representative, so the classes (and their roots) do not depend on the order of unions.
#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

namespace tarsus {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

}  // namespace tarsus
