#include "tarsus/fea/voxel_mesh.hpp"

#include "tarsus/fea/hex8.hpp"

namespace tarsus::fea {

VoxelMesh build_voxel_mesh(const VoxelGrid& g) {
  VoxelMesh m;
  m.nx = g.nx();
  m.ny = g.ny();
  m.nz = g.nz();
  m.h_m = g.voxel_size_m();
  const std::size_t lattice = static_cast<std::size_t>(m.nx + 1) * (m.ny + 1) * (m.nz + 1);
  std::vector<std::uint8_t> used(lattice, 0);
  for (int j = 0; j < g.ny(); ++j)
    for (int k = 0; k < g.nz(); ++k)
      for (int i = 0; i < g.nx(); ++i) {
        if (!g.at(i, j, k)) continue;
        m.element_voxel.push_back({i, j, k});
        for (const auto& o : kHexNodeOffsets) used[m.lattice_index(i + o[0], j + o[1], k + o[2])] = 1;
      }
  m.lattice_to_node.assign(lattice, -1);
  for (int b = 0; b <= m.ny; ++b)
    for (int c = 0; c <= m.nz; ++c)
      for (int a = 0; a <= m.nx; ++a) {
        const std::size_t li = m.lattice_index(a, b, c);
        if (!used[li]) continue;
        m.lattice_to_node[li] = m.node_count();
        m.node_lattice.push_back({a, b, c});
      }
  m.fixed.assign(m.node_lattice.size(), 0);
  m.element_nodes.reserve(m.element_voxel.size());
  for (const auto& v : m.element_voxel) {
    std::array<int, 8> nodes{};
    for (int a = 0; a < 8; ++a) {
      const auto& o = kHexNodeOffsets[a];
      nodes[a] = m.node_at(v[0] + o[0], v[1] + o[1], v[2] + o[2]);
      if (v[1] == 0 && o[1] == 0) m.fixed[nodes[a]] = 1;  // top face of the top layer
    }
    m.element_nodes.push_back(nodes);
  }
  return m;
}

}  // namespace tarsus::fea
