#include "tarsus/shape/connectivity.hpp"

#include <array>

namespace tarsus {

namespace {

constexpr std::array<std::array<int, 3>, 6> kFaceNeighbours{
    {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}};

// Flood fill from every seed, marking reached voxels. Iterative (explicit stack).
std::vector<std::uint8_t> reach_from(const VoxelGrid& g, const std::vector<std::size_t>& seeds) {
  std::vector<std::uint8_t> reached(g.size(), 0);
  std::vector<std::array<int, 3>> stack;
  for (std::size_t s : seeds) reached[s] = 1;
  for (int j = 0; j < g.ny(); ++j)
    for (int k = 0; k < g.nz(); ++k)
      for (int i = 0; i < g.nx(); ++i)
        if (reached[g.index(i, j, k)]) stack.push_back({i, j, k});
  while (!stack.empty()) {
    const auto [i, j, k] = stack.back();
    stack.pop_back();
    for (const auto& d : kFaceNeighbours) {
      const int a = i + d[0], b = j + d[1], c = k + d[2];
      if (!g.get(a, b, c)) continue;
      const std::size_t idx = g.index(a, b, c);
      if (reached[idx]) continue;
      reached[idx] = 1;
      stack.push_back({a, b, c});
    }
  }
  return reached;
}

}  // namespace

Connectivity analyze_connectivity(const VoxelGrid& g) {
  Connectivity out;
  out.labels.assign(g.size(), -1);
  std::vector<std::array<int, 3>> stack;
  for (int j = 0; j < g.ny(); ++j)
    for (int k = 0; k < g.nz(); ++k)
      for (int i = 0; i < g.nx(); ++i) {
        const std::size_t start = g.index(i, j, k);
        if (!g.at(i, j, k) || out.labels[start] >= 0) continue;
        const int label = out.component_count++;
        int size = 0;
        bool top = false, bottom = false;
        out.labels[start] = label;
        stack.push_back({i, j, k});
        while (!stack.empty()) {
          const auto [x, y, z] = stack.back();
          stack.pop_back();
          ++size;
          top |= (y == 0);
          bottom |= (y == g.ny() - 1);
          for (const auto& d : kFaceNeighbours) {
            const int a = x + d[0], b = y + d[1], c = z + d[2];
            if (!g.get(a, b, c)) continue;
            const std::size_t idx = g.index(a, b, c);
            if (out.labels[idx] >= 0) continue;
            out.labels[idx] = label;
            stack.push_back({a, b, c});
          }
        }
        out.component_sizes.push_back(size);
        out.top_connected_to_bottom |= (top && bottom);
      }
  return out;
}

VoxelGrid keep_top_connected(const VoxelGrid& g) {
  std::vector<std::size_t> seeds;
  for (int k = 0; k < g.nz(); ++k)
    for (int i = 0; i < g.nx(); ++i)
      if (g.at(i, 0, k)) seeds.push_back(g.index(i, 0, k));
  const auto reached = reach_from(g, seeds);
  VoxelGrid out(g.nx(), g.ny(), g.nz(), g.voxel_size_m());
  for (int j = 0; j < g.ny(); ++j)
    for (int k = 0; k < g.nz(); ++k)
      for (int i = 0; i < g.nx(); ++i)
        if (reached[g.index(i, j, k)]) out.set(i, j, k, true);
  return out;
}

bool spans_top_to_bottom(const VoxelGrid& g) { return analyze_connectivity(g).top_connected_to_bottom; }

}  // namespace tarsus
