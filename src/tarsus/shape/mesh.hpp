#pragma once
// A plain indexed triangle mesh, the form every physics module consumes. Coordinates in
// metres in the grid frame (see voxel_grid.hpp) unless a function says otherwise;
// triangles counter-clockwise seen from outside (outward normals).
// OpenMesh is used inside shape/ for smoothing and decimation; it does not leak out.
#include <array>
#include <vector>

#include "tarsus/core/vec.hpp"

namespace tarsus {

struct TriangleMesh {
  std::vector<Vec3> vertices;                 // (n_vertices) metres
  std::vector<std::array<int, 3>> triangles;  // (n_triangles) vertex indices, CCW outward

  std::size_t face_count() const { return triangles.size(); }
  bool empty() const { return triangles.empty(); }
};

}  // namespace tarsus
