#pragma once
// A leg mesh as a picture: orthographic front and side views in one SVG 1.1 document,
// for docs and reports (no renderer or browser needed).
//
// Three views in the grid frame (voxel_grid.hpp), the leg hanging down the page as it
// hangs from the joint (+y down): front = seen from −z, +x (the sweep direction) to the
// right; side = seen from +x (the leg coming toward the viewer), +z to the right; oblique =
// 35° round from the front toward +x and 25° from above. Each view draws the triangles
// that face the viewer, back to front (painter's algorithm: exact for convex parts, close
// enough for a leg at this size), grey by Lambert shading with a light from the upper left
// front. The 80 × 160 × 80 mm envelope is outlined (dashed) and the joint axis
// (x = z = 40 mm, y = 0) marked with a red dot.
#include <string>

#include "tarsus/shape/mesh.hpp"

namespace tarsus {

struct MeshSvgOptions {
  double px_per_mm = 1.5;   // scale of both views
  std::string title;        // drawn above the views and as the SVG <title>; may be empty
  std::string description;  // the SVG <desc>; may be empty
};

// `mesh` in metres (grid frame). An empty mesh gives the envelope outlines only.
std::string mesh_svg(const TriangleMesh& mesh, const MeshSvgOptions& opt = {});

}  // namespace tarsus
