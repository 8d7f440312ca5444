#pragma once
// Genome → VoxelGrid (DESIGN §2).
//
// 1. Length normalisation: the y extent [y_lo, y_hi] of all sampled curves is mapped
//    affinely onto [0, ny] (every leg spans the full grid length). x and z are unchanged.
//    If the extent is below kMinYExtent voxels the genome is flat in y and cannot be
//    stretched: it is translated so y_lo = 0 and not scaled (it then fails the
//    top-to-bottom check and is rejected downstream).
// 2. Each spline is sampled at n + 1 parameters, n = ceil(speed_bound / 0.45) on the
//    scaled curve, so consecutive samples are < 0.5 voxel apart; the samples form a
//    polyline.
// 3. Voxel (i, j, k) is full when its centre (i + ½, j + ½, k + ½) lies within radius
//    r(t) = √3/2 + (t − 1)/2 voxels of the polyline (t = thickness in voxels). √3/2 is the
//    voxel's half-diagonal: every voxel the polyline passes through is then full, and each
//    other full voxel is face-connected to one of those through full voxels, so a
//    thickness-1 spline is a 6-connected line (proof in docs/geometry.md). Each extra unit
//    of thickness adds one voxel to the tube diameter.
#include "tarsus/genome/genome.hpp"
#include "tarsus/shape/connectivity.hpp"
#include "tarsus/shape/voxel_grid.hpp"

namespace tarsus {

inline constexpr double kMinYExtent = 1e-6;  // voxels

struct VoxelizeOptions {
  int nx = 16, ny = 32, nz = 16;
  double voxel_size_m = 0.005;
  double max_sample_spacing = 0.45;  // voxels, < 0.5
};

// Tube radius in voxels for a thickness in voxels.
double tube_radius_voxels(int thickness);

// The y-scaled copy of the genome's curves (control points in voxel units), as used by
// voxelize. Exposed for tests.
std::vector<Bezier> scaled_curves(const Genome& g, const VoxelizeOptions& opt = {});

// The raw voxelisation (no connectivity filtering).
VoxelGrid voxelize_raw(const Genome& g, const VoxelizeOptions& opt = {});

struct VoxelizeResult {
  VoxelGrid grid;              // what hangs from the top layer
  Connectivity raw;            // connectivity of the raw voxelisation
  int raw_voxels = 0;          // occupied before dropping floating pieces
  int dropped_voxels = 0;      // floating voxels removed
  bool top_connected_to_bottom = false;  // of the kept grid: reject the leg if false
};

// voxelize_raw followed by keep_top_connected.
VoxelizeResult voxelize(const Genome& g, const VoxelizeOptions& opt = {});

}  // namespace tarsus
