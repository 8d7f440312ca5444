#include "tarsus/fea/solver.hpp"

#include <gtest/gtest.h>

#include "tarsus/fea/screen.hpp"
#include "tarsus/fea/validation.hpp"

namespace tarsus::fea {
namespace {

TEST(Solver, AllMethodsAgree) {
  VoxelGrid g = cantilever_grid(3, 10, 0.005);
  g.set(0, 9, 0, false);
  g.set(2, 5, 1, false);
  LoadCase lc;
  lc.bottom_force_n = Vec3(3.0, 40.0, -2.0);
  lc.pressures.push_back(FacePressure{2e4, Vec3(1, 0, 0.5).normalized(), 0.02});
  SolverOptions o;
  o.method = SolverMethod::direct_ldlt;
  const StaticResult ref = solve_grid(g, pla(), lc, o);
  ASSERT_TRUE(ref.stats.converged);
  for (SolverMethod m : {SolverMethod::assembled_ic, SolverMethod::assembled_jacobi,
                         SolverMethod::matrix_free_jacobi, SolverMethod::matrix_free_two_level}) {
    o.method = m;
    o.relative_tolerance = 1e-11;
    const StaticResult r = solve_grid(g, pla(), lc, o);
    EXPECT_TRUE(r.stats.converged) << to_string(m);
    EXPECT_GT(r.stats.iterations, 0);
    EXPECT_LT((r.displacement_m - ref.displacement_m).norm(), 1e-8 * ref.displacement_m.norm())
        << to_string(m);
    EXPECT_NEAR(r.max_von_mises_pa, ref.max_von_mises_pa, 1e-6 * ref.max_von_mises_pa);
  }
}

TEST(Solver, AxialBarMatchesHookeWithinEndEffects) {
  // Pull a 3×3×30 bar along y: u = F L / (E A); the clamped end restrains Poisson
  // contraction, which stiffens it slightly.
  const double h = 0.005, force = 100.0;
  LoadCase lc;
  lc.bottom_force_n = Vec3(0, force, 0);
  const StaticResult r = solve_grid(cantilever_grid(3, 30, h), pla(), lc);
  // Strain between layers 10 and 20, away from both ends: F / (E A).
  const auto mean_uy = [&](int b) {
    double s = 0;
    for (int c = 0; c <= 3; ++c)
      for (int a = 0; a <= 3; ++a) s += r.displacement_m(3 * r.mesh.node_at(a, b, c) + 1) / 16.0;
    return s;
  };
  const double strain = (mean_uy(20) - mean_uy(10)) / (10 * h);
  const double expected = force / (pla().youngs_modulus_pa * 9 * h * h);
  EXPECT_NEAR(strain, expected, 0.005 * expected);
  // Away from the ends the stress is F/A.
  const double sigma = force / (9 * h * h);
  for (int e = 0; e < r.mesh.element_count(); ++e)
    if (r.mesh.element_voxel[e][1] == 15) {
      EXPECT_NEAR(r.von_mises_pa[e], sigma, 0.01 * sigma);
    }
}

TEST(Solver, StiffnessIsSymmetricAndFixedNodesStayPut) {
  const VoxelGrid g = cantilever_grid(2, 4, 0.01);
  const VoxelMesh m = build_voxel_mesh(g);
  std::vector<int> free_of_node(m.node_count(), -1);
  int n_free = 0;
  for (int n = 0; n < m.node_count(); ++n)
    if (!m.fixed[n]) free_of_node[n] = n_free++;
  const Matrix24 ke = hex8_stiffness(elasticity_matrix(1e9, 0.3), 0.01);
  const Eigen::SparseMatrix<double> k = assemble_stiffness(m, ke, free_of_node, n_free);
  EXPECT_EQ(n_free, m.node_count() - 9);
  const Eigen::MatrixXd dense(k);
  EXPECT_LT((dense - dense.transpose()).norm(), 1e-9 * dense.norm());
  LoadCase lc;
  lc.bottom_force_n = Vec3(1, 1, 1);
  const StaticResult r = solve_grid(g, pla(), lc);
  for (int n = 0; n < r.mesh.node_count(); ++n)
    if (r.mesh.fixed[n]) {
      EXPECT_EQ(r.displacement_m.segment<3>(3 * n).norm(), 0.0);
    }
}

TEST(Solver, UnknownMethodNameIsInputError) {
  EXPECT_EQ(solver_method_from_string("matrix_free_jacobi", "x"), SolverMethod::matrix_free_jacobi);
  EXPECT_ANY_THROW(solver_method_from_string("lu", "--solver"));
}

}  // namespace
}  // namespace tarsus::fea
