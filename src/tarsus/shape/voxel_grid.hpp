#pragma once
// The 16×32×16 occupancy grid (DESIGN §2). Index (i, j, k): i along x, j along the leg
// (y, j = 0 is the top layer where the bracket mounts), k along z. Voxel (i, j, k)
// occupies [i·h, (i+1)·h] × [j·h, (j+1)·h] × [k·h, (k+1)·h] metres in the grid frame,
// h = voxel_size_m. In the tibia frame the grid's top-face centre (x = z = nx·h/2, y = 0)
// sits on the tibia joint axis (DESIGN §3).
#include <array>
#include <cstdint>
#include <vector>

namespace tarsus {

class VoxelGrid {
 public:
  VoxelGrid() : VoxelGrid(16, 32, 16, 0.005) {}
  VoxelGrid(int nx, int ny, int nz, double voxel_size_m)
      : nx_(nx), ny_(ny), nz_(nz), h_(voxel_size_m),
        cells_(static_cast<std::size_t>(nx) * ny * nz, 0) {}

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int nz() const { return nz_; }
  double voxel_size_m() const { return h_; }
  std::size_t size() const { return cells_.size(); }

  bool in_bounds(int i, int j, int k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < nx_ && j < ny_ && k < nz_;
  }
  // Linear index; x fastest, then z, then y (so a y-layer is contiguous).
  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(j) * nz_ + k) * nx_ + i;
  }
  bool at(int i, int j, int k) const { return cells_[index(i, j, k)] != 0; }
  // Out-of-range reads are empty (convenient for neighbour queries).
  bool get(int i, int j, int k) const { return in_bounds(i, j, k) && at(i, j, k); }
  void set(int i, int j, int k, bool v) { cells_[index(i, j, k)] = v ? 1 : 0; }

  int count() const;
  // δ: percentage (0–100) of occupied voxels.
  double occupancy_percent() const { return 100.0 * count() / static_cast<double>(size()); }

  const std::vector<std::uint8_t>& cells() const { return cells_; }
  bool operator==(const VoxelGrid& o) const = default;

 private:
  int nx_, ny_, nz_;
  double h_;
  std::vector<std::uint8_t> cells_;
};

}  // namespace tarsus
