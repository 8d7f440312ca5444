#pragma once
// The hexahedral mesh of a voxel grid: one C3D8 element per occupied voxel, nodes on the
// lattice of voxel corners (shared between neighbours). Node (a, b, c) of the lattice sits
// at (a·h, b·h, c·h) in the grid frame (y along the leg, y = 0 the top face).
#include <array>
#include <cstdint>
#include <vector>

#include "tarsus/core/vec.hpp"
#include "tarsus/shape/voxel_grid.hpp"

namespace tarsus::fea {

struct VoxelMesh {
  int nx = 0, ny = 0, nz = 0;  // voxel counts; the lattice has (nx+1)(ny+1)(nz+1) points
  double h_m = 0.0;             // voxel edge
  std::vector<std::array<int, 3>> element_voxel;  // (n_elements) voxel (i, j, k)
  std::vector<std::array<int, 8>> element_nodes;  // (n_elements) node ids, C3D8 order
  std::vector<std::array<int, 3>> node_lattice;   // (n_nodes) lattice point (a, b, c)
  std::vector<int> lattice_to_node;               // (lattice size) node id or −1
  std::vector<std::uint8_t> fixed;                // (n_nodes) 1: all three dofs held at 0

  int element_count() const { return static_cast<int>(element_nodes.size()); }
  int node_count() const { return static_cast<int>(node_lattice.size()); }
  std::size_t lattice_index(int a, int b, int c) const {
    return (static_cast<std::size_t>(b) * (nz + 1) + c) * (nx + 1) + a;
  }
  // Node id at lattice point, −1 when out of range or unused.
  int node_at(int a, int b, int c) const {
    if (a < 0 || b < 0 || c < 0 || a > nx || b > ny || c > nz) return -1;
    return lattice_to_node[lattice_index(a, b, c)];
  }
  Vec3 node_position_m(int node) const {
    const auto& p = node_lattice[node];
    return Vec3(p[0] * h_m, p[1] * h_m, p[2] * h_m);
  }
};

// Builds the mesh of every occupied voxel. Elements in grid index order (j, k, i), nodes
// in lattice order (b, c, a). Fixed: the nodes of the top face (y = 0) of layer j = 0.
VoxelMesh build_voxel_mesh(const VoxelGrid& grid);

}  // namespace tarsus::fea
