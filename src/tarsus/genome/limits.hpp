#pragma once
// The encoding's limits (DESIGN §2). One struct shared by random initialisation, JSON
// validation and the GA's operators, so nothing can produce a genome the reader refuses.
namespace tarsus {

struct GenomeLimits {
  int min_splines = 5;
  int max_splines = 10;
  int min_control_points = 3;  // degree 2 ...
  int max_control_points = 8;  // ... to degree 7
  int min_thickness = 1;       // voxels
  int max_thickness = 3;       // voxels
  // Control-point coordinates, in voxel units: x, z in [0, x_max/z_max], y in [0, y_max].
  // y runs along the leg (0 = top, where the bracket mounts).
  double x_max = 16.0;
  double y_max = 32.0;
  double z_max = 16.0;

  double coordinate_max(int axis) const { return axis == 0 ? x_max : axis == 1 ? y_max : z_max; }
};

}  // namespace tarsus
