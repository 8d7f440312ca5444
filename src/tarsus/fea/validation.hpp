#pragma once
// The FEA module's validation cases (DESIGN §6), for `tarsus validate`:
//   fea/cantilever/euler-bernoulli/...  tip deflection of a voxel cantilever vs
//                                       δ = F L³ / (3 E I)
//   fea/cantilever/calculix/...         max displacement vs CalculiX ccx on the identical
//                                       mesh and loads (skipped with a note if no ccx)
#include <vector>

#include "tarsus/core/validation.hpp"
#include "tarsus/shape/voxel_grid.hpp"

namespace tarsus::fea {

std::vector<ValidationCase> fea_validation_cases();

// A straight cantilever along y: a (side × side) voxel square section, length voxels long,
// voxel edge h_m; the grid is exactly the beam (so its bottom layer is j = length − 1).
VoxelGrid cantilever_grid(int side, int length, double h_m);

struct CantileverRun {
  double tip_deflection_m = 0.0;    // mean u_x of the bottom-face nodes
  double max_displacement_m = 0.0;  // largest nodal |u|
  double euler_bernoulli_m = 0.0;   // F L³ / (3 E I)
  double timoshenko_m = 0.0;        // EB + F L / (κ G A), κ = 5/6
  int iterations = 0;
};

// Tip force force_n along x on the bottom face, PLA (material.hpp defaults).
CantileverRun run_cantilever(int side, int length, double h_m, double force_n);

}  // namespace tarsus::fea
