#pragma once
// The FEA screen of one leg (DESIGN §1, §2): keep what hangs from the top, reject a leg
// whose top does not reach its bottom layer, then solve, remove the elements whose von
// Mises stress exceeds the strength, and repeat until no element fails (the leg survives)
// or the failed material disconnects the top from the bottom layer (rejected, with how
// many elements failed and in which layers).
//
// The bottom layer is the lowest occupied layer j of the input grid (j = ny − 1 for every
// voxelised genome, since legs span the grid). Loads are re-applied to the current grid at
// every round, so faces exposed by failures are loaded too (conservative).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tarsus/fea/load_case.hpp"
#include "tarsus/fea/material.hpp"
#include "tarsus/fea/solver.hpp"
#include "tarsus/fea/voxel_mesh.hpp"
#include "tarsus/shape/voxel_grid.hpp"

namespace tarsus::fea {

// One linear solve of a grid as given (no connectivity pruning): mesh, loads, fields.
struct StaticResult {
  VoxelMesh mesh;
  Eigen::VectorXd force_n;           // (3·n_nodes) nodal loads
  Eigen::VectorXd displacement_m;    // (3·n_nodes)
  std::vector<double> von_mises_pa;  // (n_elements) at centroids
  SolveStats stats;
  double max_displacement_m = 0.0;   // largest nodal |u|
  double max_von_mises_pa = 0.0;
};

// guess: optional initial displacement on the lattice (size 3·lattice points), or empty.
StaticResult solve_grid(const VoxelGrid& grid, const Material& material, const LoadCase& loads,
                        const SolverOptions& solver = {}, const Eigen::VectorXd& guess = {});

struct ScreenOptions {
  SolverOptions solver;
  int max_rounds = 200;  // a safety net; each round removes at least one element
};

struct ScreenResult {
  bool survives = false;
  std::string reason;                // empty when the leg survives
  int input_voxels = 0;
  int floating_voxels_removed = 0;   // not connected to the top, removed before solving
  int elements = 0;                  // elements of the first solve
  int nodes = 0;
  int bottom_layer = -1;             // lowest occupied layer j of the input
  int rounds = 0;                    // linear solves done
  int solver_iterations = 0;         // PCG iterations over all rounds
  int failed_elements = 0;           // removed for von Mises > strength, all rounds
  int failed_layer_min = -1;         // layer j range of the failed elements (−1: none)
  int failed_layer_max = -1;
  int detached_voxels = 0;           // cut off from the top by failures, removed
  double max_displacement_m = 0.0;   // of the first solve (the intact leg)
  double max_von_mises_pa = 0.0;     // of the first solve
  VoxelGrid final_grid;              // what is left at the end
};

ScreenResult screen_leg(const VoxelGrid& grid, const Material& material, const LoadCase& loads,
                        const ScreenOptions& options = {});

}  // namespace tarsus::fea
