#pragma once
// A leg that comes as a mesh file (a hand-designed tibia, a stock leg of baselines/, or a
// leg exported by `tarsus shape --stl`), read and checked for tarsus evaluate --mesh.
//
// Frame: the mesh must already be in the grid frame that `tarsus shape` writes
// (voxel_grid.hpp): mounting face on the plane y = 0, the leg along +y, inside the
// 80 × 160 × 80 mm envelope x ∈ [0, 80], y ∈ [0, 160], z ∈ [0, 80] mm, the tibia joint
// axis through (40, 0, 40) mm. Nothing is rotated: a leg modelled along another axis is
// refused. With `align` the mesh is translated (not rotated, not scaled) so its lowest y
// is 0 and its x/z bounding-box centre is the grid's centre, with a warning.
//
// Checks, in this order, each a one-line InputError(path, field, problem):
//   empty (no triangles), non-finite coordinates;
//   scale: a bounding box over 10× the envelope or under 1/20 of the leg length is refused
//     with a hint at the unit (a millimetre file read with --unit m is 1000× too big);
//   open / non-manifold: every edge shared by exactly two triangles in opposite
//     directions and every vertex a single fan (mesh_topology.hpp);
//   self-intersecting (self_intersection.hpp), unless allow_self_intersection (then a
//     warning: the voxels follow the non-zero winding rule, the mass counts overlaps
//     twice). The decimated, volume-restored legs that `tarsus shape`/`export` write
//     self-intersect often (8 of 12 random legs), so their export needs the flag;
//     docs/baselines.md;
//   envelope: bounding box within the grid ± envelope_tolerance (voxels are only counted
//     inside the grid); lowest y within ± tolerance of 0
//     (the mounting face); lowest point (max y) at least at the centre of the bottom voxel
//     layer (157.5 mm: every leg spans the grid length, DESIGN §2), unless check_length is
//     off (the leg's own voxels are given: their top-to-bottom check decides; the smoothed
//     tip of a thin leg that `tarsus shape`/`export` writes can end a few millimetres short).
// Repairs, each with a warning: unused vertices removed; a shell that lies wholly at
// y ≤ tolerance and above y = 0 (the print-only bracket of `tarsus shape --bracket`)
// dropped; a mesh whose triangles all face inwards (negative volume) flipped; more than
// max_faces triangles decimated (decimate.hpp) to max_faces for the stride.
#include <string>
#include <vector>

#include "tarsus/shape/mesh.hpp"
#include "tarsus/shape/voxelize.hpp"

namespace tarsus {

struct LegMeshOptions {
  double unit_per_m = 1000.0;  // file units per metre: 1000 = millimetres, 1 = metres
  bool align = false;          // translate into the grid frame (see above)
  double tolerance_m = 0.001;  // mounting face (lowest y) and bracket-shell tolerance
  // Envelope tolerance: half a voxel; the smoothed, volume-restored surface that `tarsus
  // shape` exports reaches up to ~1.5 mm beyond the grid (its voxels do not).
  double envelope_tolerance_m = 0.0025;
  std::size_t max_faces = 20000;
  bool allow_self_intersection = false;
  bool check_length = true;    // off when the leg's voxels come with it (see above)
  VoxelizeOptions grid;        // envelope = grid dimensions × voxel size
};

struct LegMesh {
  TriangleMesh mesh;                  // metres, grid frame, closed oriented manifold
  std::vector<std::string> warnings;  // one line per repair
  std::size_t faces_read = 0;
};

// Reads an .stl (binary or ASCII) or .obj file and checks it as above.
LegMesh load_leg_mesh(const std::string& path, const LegMeshOptions& opt = {});

// The checks and repairs alone; `source` names the mesh in messages.
LegMesh check_leg_mesh(TriangleMesh mesh, const std::string& source, const LegMeshOptions& opt = {});

}  // namespace tarsus
