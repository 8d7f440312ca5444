#pragma once
// VoxelGrid → closed, oriented, 2-manifold triangle surface (DESIGN §1: isosurface,
// smooth, decimate). Pipeline, all in voxel units until the final scaling to metres:
//
// 1. Cuberille surface: one outward quad per face between a full voxel and an empty one
//    (or the grid boundary). Full voxels are 6-connected: where two full voxels meet only
//    along an edge (four quads on one grid edge) each voxel's two quads are glued to each
//    other, and grid corners are split into one vertex per closed fan of quads. The result
//    is a closed oriented 2-manifold by construction with exactly the voxels' volume.
// 2. Taubin λ|μ smoothing (Taubin 1995, "A signal processing approach to fair surface
//    design": x ← x + λ·L(x), then x ← x + μ·L(x), uniform umbrella Laplacian over quad
//    edges) which rounds the staircase without the shrinkage of plain Laplacian
//    smoothing. Vertices on the top face (y = 0) keep y = 0 so the mounting face stays
//    flat.
// 3. Quads split into triangles, then quadric-error decimation (decimate.hpp: the rules of
//    OpenMesh's DecimaterT + ModQuadricT + ModNormalFlippingT, about 50× faster) to
//    keep_fraction of the faces; the link condition keeps the surface a closed manifold,
//    and a collapse that would make a face cross another is refused.
// 4. Volume restoration: Taubin smoothing keeps the volume within ~2 %, but collapsing
//    edges of the rounded surface onto existing vertices cuts its convex parts (−5 to
//    −45 % on thin legs), so every vertex is moved along its normal by
//    δ = (V_voxels − V)/area (four passes); mesh and voxel mass properties then agree.
//    Where the offset would make the surface cross itself (thin gaps, parts meeting along
//    a voxel edge) those vertices and their neighbours keep their decimated position
//    and the rest carries the volume (surface.cpp, restore_volume). Without these two
//    guards 31 of 40 random legs self-intersected (24 already after decimation); with
//    them none do (tests/shape/surface_self_intersection_test.cpp).
// 5. Scaled to metres in the grid frame (see voxel_grid.hpp).
#include <cstddef>

#include "tarsus/shape/mesh.hpp"
#include "tarsus/shape/voxel_grid.hpp"

namespace tarsus {

struct SurfaceOptions {
  int smooth_iterations = 10;          // λ|μ pairs
  double taubin_lambda = 0.5;
  double taubin_mu = -0.53;            // |μ| slightly > λ: pass-band k_PB ≈ 0.1
  double keep_fraction = 0.10;         // decimation keeps 10 % of the faces (DESIGN §2)
  double max_normal_deviation_deg = 60.0;  // per collapse (ModNormalFlippingT)
  bool restore_volume = true;          // offset along normals back to the voxel volume
  bool decimate = true;
  bool use_openmesh = false;           // OpenMesh DecimaterT instead of decimate_quadric
  // Keep the surface free of self-intersections (decimate.hpp's collapse guard, and the
  // volume offset frozen where it would make faces cross; step 3 and 4 above).
  bool prevent_self_intersection = true;
};

struct SurfaceResult {
  TriangleMesh mesh;                      // metres, grid frame
  std::size_t faces_before_decimation = 0;
  std::size_t faces_after_decimation = 0;
};

// Step 1 only, in voxel units (no smoothing, no decimation): for tests and mass checks.
TriangleMesh cuberille_surface(const VoxelGrid& grid);

SurfaceResult build_surface(const VoxelGrid& grid, const SurfaceOptions& opt = {});

}  // namespace tarsus
