#pragma once
// Helpers shared by the shape tests: an independent breadth-first flood fill.
#include <array>
#include <deque>
#include <vector>

#include "tarsus/shape/voxel_grid.hpp"

namespace tarsus::test {

struct BfsComponents {
  int count = 0;
  std::vector<int> sizes;
  bool top_to_bottom = false;
  std::vector<int> label;  // per voxel (i, j, k) in the test's own order i + nx(j + ny k)
};

// Face-adjacent components by breadth-first search over (i, j, k), written without the
// library's indexing helpers.
inline BfsComponents bfs_components(const VoxelGrid& g) {
  const int nx = g.nx(), ny = g.ny(), nz = g.nz();
  auto id = [&](int i, int j, int k) { return i + nx * (j + ny * k); };
  BfsComponents out;
  out.label.assign(static_cast<std::size_t>(nx) * ny * nz, -1);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        if (!g.at(i, j, k) || out.label[id(i, j, k)] >= 0) continue;
        std::deque<std::array<int, 3>> queue{{i, j, k}};
        out.label[id(i, j, k)] = out.count;
        int size = 0;
        bool top = false, bottom = false;
        while (!queue.empty()) {
          const auto c = queue.front();
          queue.pop_front();
          ++size;
          top = top || c[1] == 0;
          bottom = bottom || c[1] == ny - 1;
          for (int axis = 0; axis < 3; ++axis)
            for (int step : {-1, 1}) {
              auto n = c;
              n[axis] += step;
              if (n[0] < 0 || n[1] < 0 || n[2] < 0 || n[0] >= nx || n[1] >= ny || n[2] >= nz) continue;
              if (!g.at(n[0], n[1], n[2]) || out.label[id(n[0], n[1], n[2])] >= 0) continue;
              out.label[id(n[0], n[1], n[2])] = out.count;
              queue.push_back(n);
            }
        }
        out.sizes.push_back(size);
        out.top_to_bottom = out.top_to_bottom || (top && bottom);
        ++out.count;
      }
  return out;
}

}  // namespace tarsus::test
