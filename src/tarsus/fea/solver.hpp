#pragma once
// Linear static solve K u = f on a voxel mesh, fixed nodes held at zero.
//
// All elements share one K_e, so the global matrix is built straight into compressed
// storage from a 27-point node stencil (no triplets), or never built (matrix-free:
// y = Σ_e K_e u_e). The methods are all kept so the choice is measured, not assumed
// (bench/bench_fea.cpp; docs/fea.md gives the figures):
//   assembled_ic        — assembled CSR, PCG with incomplete Cholesky (Eigen)
//   assembled_jacobi    — assembled CSR, PCG with the diagonal (Eigen)
//   matrix_free_jacobi  — element-by-element products, PCG with the diagonal
//   matrix_free_two_level — the same plus an additive coarse correction on rigid-body
//                         modes of 4×4×4-node blocks (solver.cpp)  [default]
//   direct_ldlt         — sparse LDLᵀ (Eigen SimplicialLDLT), a reference
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "tarsus/fea/hex8.hpp"
#include "tarsus/fea/voxel_mesh.hpp"

namespace tarsus::fea {

enum class SolverMethod {
  assembled_ic,
  assembled_jacobi,
  matrix_free_jacobi,
  matrix_free_two_level,
  direct_ldlt
};

std::string to_string(SolverMethod m);
// Throws InputError(source, "solver", ...) for an unknown name.
SolverMethod solver_method_from_string(const std::string& name, const std::string& source);

struct SolverOptions {
  SolverMethod method = SolverMethod::matrix_free_two_level;
  double relative_tolerance = 1e-6;  // ‖f − K u‖ / ‖f‖ at convergence (PCG)
  int max_iterations = 20000;
};

struct SolveStats {
  bool converged = false;
  int iterations = 0;             // PCG iterations (0 for direct)
  double relative_residual = 0.0;
};

// Global stiffness over the free nodes (3 dofs each, in free order), symmetric, both
// triangles stored. free_of_node: (n_nodes) free index or −1 for fixed nodes.
Eigen::SparseMatrix<double> assemble_stiffness(const VoxelMesh& mesh, const Matrix24& ke,
                                               const std::vector<int>& free_of_node, int n_free);

// Solves for u (3·n_nodes; fixed-node entries set to 0). On entry u is the initial guess
// if it has the right size, otherwise zero is used.
SolveStats solve_static(const VoxelMesh& mesh, const Matrix24& ke, const Eigen::VectorXd& f,
                        Eigen::VectorXd& u, const SolverOptions& options = {});

// Von Mises stress at each element's centroid (n_elements, Pa): σ = D B(0,0,0) u_e.
std::vector<double> element_von_mises(const VoxelMesh& mesh, const Matrix6& d,
                                      const Eigen::VectorXd& u);

}  // namespace tarsus::fea
