#include "tarsus/fea/solver.hpp"

#include <Eigen/Dense>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <bit>
#include <cmath>
#include <optional>

#include "tarsus/core/error.hpp"

namespace tarsus::fea {

namespace {

using SpMat = Eigen::SparseMatrix<double>;

// Stencil slot of lattice offset (da, db, dc) ∈ {−1, 0, 1}³. Ordered y-major, then z, then
// x, like the lattice, so ascending slot means ascending node id.
int slot_of(int da, int db, int dc) { return (da + 1) + 3 * (dc + 1) + 9 * (db + 1); }

std::vector<int> number_free(const VoxelMesh& m, int& n_free) {
  std::vector<int> free_of_node(m.node_count(), -1);
  n_free = 0;
  for (int n = 0; n < m.node_count(); ++n)
    if (!m.fixed[n]) free_of_node[n] = n_free++;
  return free_of_node;
}

Eigen::VectorXd gather_free(const Eigen::VectorXd& full, const std::vector<int>& free_of_node,
                            int n_free) {
  Eigen::VectorXd v(3 * static_cast<Eigen::Index>(n_free));
  for (std::size_t n = 0; n < free_of_node.size(); ++n)
    if (free_of_node[n] >= 0) v.segment<3>(3 * free_of_node[n]) = full.segment<3>(3 * n);
  return v;
}

void scatter_free(const Eigen::VectorXd& v, const std::vector<int>& free_of_node,
                  Eigen::VectorXd& full) {
  full.setZero();
  for (std::size_t n = 0; n < free_of_node.size(); ++n)
    if (free_of_node[n] >= 0) full.segment<3>(3 * n) = v.segment<3>(3 * free_of_node[n]);
}

template <class Solver>
SolveStats run_iterative(Solver& cg, const SpMat& k, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                         const SolverOptions& o) {
  cg.setTolerance(o.relative_tolerance);
  cg.setMaxIterations(o.max_iterations);
  cg.compute(k);
  x = cg.solveWithGuess(b, x);
  SolveStats s;
  s.iterations = static_cast<int>(cg.iterations());
  s.relative_residual = cg.error();
  s.converged = cg.info() == Eigen::Success && x.allFinite();
  return s;
}

// y = K x over all nodes, element by element; fixed dofs of y are zeroed.
void matrix_free_product(const VoxelMesh& m, const Matrix24& ke, const Eigen::VectorXd& x,
                         Eigen::VectorXd& y) {
  y.setZero();
  Vector24 xe, ye;
  for (const auto& nodes : m.element_nodes) {
    for (int a = 0; a < 8; ++a) xe.segment<3>(3 * a) = x.segment<3>(3 * nodes[a]);
    ye.noalias() = ke * xe;
    for (int a = 0; a < 8; ++a) y.segment<3>(3 * nodes[a]) += ye.segment<3>(3 * a);
  }
  for (int n = 0; n < m.node_count(); ++n)
    if (m.fixed[n]) y.segment<3>(3 * n).setZero();
}

// Coarse space of the two-level preconditioner: the lattice is cut into blocks of
// kAggregate³ nodes and each block's free nodes get its six rigid-body modes, R_n = [I, −[d]×]
// (d = node − block centre, in voxel edges). A_c = Pᵀ K P is assembled element by element
// (A_c[a,b] += R_aᵀ K_e,ab R_b) and factorised densely. This is the coarse level of
// smoothed-aggregation / two-level Schwarz methods (Vaněk, Mandel, Brezina 1996) without the
// smoothing of P; it captures the slender leg's global bending, which Jacobi alone resolves
// only after thousands of iterations.
struct CoarseSpace {
  static constexpr int kAggregate = 4;
  std::vector<int> aggregate;               // (n_nodes) block id, −1 for fixed nodes
  std::vector<Eigen::Matrix<double, 3, 6>> r;  // (n_nodes) rigid-mode rows
  Eigen::LDLT<Eigen::MatrixXd> a_c;
  int blocks = 0;

  CoarseSpace(const VoxelMesh& m, const Matrix24& ke) {
    const int bx = m.nx / kAggregate + 1, bz = m.nz / kAggregate + 1, by = m.ny / kAggregate + 1;
    std::vector<int> id(static_cast<std::size_t>(bx) * by * bz, -1);
    std::vector<Eigen::Vector3d> centre;
    std::vector<int> count;
    aggregate.assign(m.node_count(), -1);
    for (int n = 0; n < m.node_count(); ++n) {
      if (m.fixed[n]) continue;
      const auto& l = m.node_lattice[n];
      const std::size_t key = (static_cast<std::size_t>(l[1] / kAggregate) * bz + l[2] / kAggregate) * bx +
                              l[0] / kAggregate;
      if (id[key] < 0) {
        id[key] = blocks++;
        centre.push_back(Eigen::Vector3d::Zero());
        count.push_back(0);
      }
      aggregate[n] = id[key];
      centre[id[key]] += Eigen::Vector3d(l[0], l[1], l[2]);
      ++count[id[key]];
    }
    r.assign(m.node_count(), Eigen::Matrix<double, 3, 6>::Zero());
    for (int n = 0; n < m.node_count(); ++n) {
      if (aggregate[n] < 0) continue;
      const auto& l = m.node_lattice[n];
      const Eigen::Vector3d d = Eigen::Vector3d(l[0], l[1], l[2]) - centre[aggregate[n]] / count[aggregate[n]];
      r[n].leftCols<3>().setIdentity();
      r[n].rightCols<3>() << 0, d.z(), -d.y(), -d.z(), 0, d.x(), d.y(), -d.x(), 0;
    }
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(6 * blocks, 6 * blocks);
    for (const auto& nodes : m.element_nodes)
      for (int i = 0; i < 8; ++i) {
        const int gi = aggregate[nodes[i]];
        if (gi < 0) continue;
        for (int j = 0; j < 8; ++j) {
          const int gj = aggregate[nodes[j]];
          if (gj < 0) continue;
          a.block<6, 6>(6 * gi, 6 * gj).noalias() +=
              r[nodes[i]].transpose() * ke.block<3, 3>(3 * i, 3 * j) * r[nodes[j]];
        }
      }
    a_c.compute(a);
  }

  // z += P A_c⁻¹ Pᵀ res
  void add_correction(const Eigen::VectorXd& res, Eigen::VectorXd& z, Eigen::VectorXd& rc) const {
    rc.setZero(6 * blocks);
    for (std::size_t n = 0; n < aggregate.size(); ++n)
      if (aggregate[n] >= 0) rc.segment<6>(6 * aggregate[n]).noalias() += r[n].transpose() * res.segment<3>(3 * n);
    rc = a_c.solve(rc);
    for (std::size_t n = 0; n < aggregate.size(); ++n)
      if (aggregate[n] >= 0) z.segment<3>(3 * n).noalias() += r[n] * rc.segment<6>(6 * aggregate[n]);
  }
};

// Preconditioned conjugate gradients (Hestenes–Stiefel 1952; Saad, Iterative Methods for
// Sparse Linear Systems, Alg. 9.1) with the diagonal of K as preconditioner, plus the
// additive coarse correction when two_level.
SolveStats matrix_free_pcg(const VoxelMesh& m, const Matrix24& ke, const Eigen::VectorXd& f,
                           Eigen::VectorXd& u, const SolverOptions& o, bool two_level) {
  const Eigen::Index n = f.size();
  Eigen::VectorXd inv_diag = Eigen::VectorXd::Zero(n);
  for (const auto& nodes : m.element_nodes)
    for (int a = 0; a < 8; ++a) inv_diag.segment<3>(3 * nodes[a]) += ke.diagonal().segment<3>(3 * a);
  Eigen::VectorXd b = f;
  for (int node = 0; node < m.node_count(); ++node) {
    if (m.fixed[node]) {
      inv_diag.segment<3>(3 * node).setZero();
      b.segment<3>(3 * node).setZero();
      u.segment<3>(3 * node).setZero();
    } else {
      inv_diag.segment<3>(3 * node) = inv_diag.segment<3>(3 * node).cwiseInverse();
    }
  }
  SolveStats s;
  const double b_norm = b.norm();
  if (b_norm == 0.0) {
    u.setZero();
    s.converged = true;
    return s;
  }
  std::optional<CoarseSpace> coarse;
  if (two_level) coarse.emplace(m, ke);
  Eigen::VectorXd r(n), z(n), p(n), q(n), rc;
  const auto precondition = [&] {
    z = inv_diag.cwiseProduct(r);
    if (coarse) coarse->add_correction(r, z, rc);
  };
  matrix_free_product(m, ke, u, q);
  r = b - q;
  precondition();
  p = z;
  double rz = r.dot(z);
  const double target = o.relative_tolerance * b_norm;
  double r_norm = r.norm();
  int it = 0;
  while (r_norm > target && it < o.max_iterations) {
    matrix_free_product(m, ke, p, q);
    const double alpha = rz / p.dot(q);
    u += alpha * p;
    r -= alpha * q;
    r_norm = r.norm();
    ++it;
    if (r_norm <= target) break;
    precondition();
    const double rz_new = r.dot(z);
    p = z + (rz_new / rz) * p;
    rz = rz_new;
  }
  s.iterations = it;
  s.relative_residual = r_norm / b_norm;
  s.converged = r_norm <= target && u.allFinite();
  return s;
}

}  // namespace

std::string to_string(SolverMethod m) {
  switch (m) {
    case SolverMethod::assembled_ic: return "assembled_ic";
    case SolverMethod::assembled_jacobi: return "assembled_jacobi";
    case SolverMethod::matrix_free_jacobi: return "matrix_free_jacobi";
    case SolverMethod::matrix_free_two_level: return "matrix_free_two_level";
    case SolverMethod::direct_ldlt: return "direct_ldlt";
  }
  return "?";
}

SolverMethod solver_method_from_string(const std::string& name, const std::string& source) {
  for (SolverMethod m : {SolverMethod::assembled_ic, SolverMethod::assembled_jacobi,
                         SolverMethod::matrix_free_jacobi, SolverMethod::matrix_free_two_level,
                         SolverMethod::direct_ldlt})
    if (to_string(m) == name) return m;
  throw InputError(source, "solver",
                   "unknown '" + name +
                       "' (allowed: assembled_ic, assembled_jacobi, matrix_free_jacobi, "
                       "matrix_free_two_level, direct_ldlt)");
}

SpMat assemble_stiffness(const VoxelMesh& m, const Matrix24& ke,
                         const std::vector<int>& free_of_node, int n_free) {
  // Pass 1: which stencil slots of each free node couple to a free node.
  std::vector<std::uint32_t> mask(n_free, 0);
  for (const auto& nodes : m.element_nodes)
    for (int a = 0; a < 8; ++a) {
      const int fa = free_of_node[nodes[a]];
      if (fa < 0) continue;
      const auto& la = m.node_lattice[nodes[a]];
      for (int b = 0; b < 8; ++b) {
        if (free_of_node[nodes[b]] < 0) continue;
        const auto& lb = m.node_lattice[nodes[b]];
        mask[fa] |= 1u << slot_of(lb[0] - la[0], lb[1] - la[1], lb[2] - la[2]);
      }
    }
  // Row layout: free node n owns rows 3n..3n+2, each with 3·c_n entries (c_n = coupled nodes).
  std::vector<std::int64_t> base(n_free + 1, 0);
  std::vector<std::int8_t> pos(static_cast<std::size_t>(n_free) * 27, -1);
  for (int n = 0; n < n_free; ++n) {
    const int c = std::popcount(mask[n]);
    base[n + 1] = base[n] + 9 * c;
    int p = 0;
    for (int s = 0; s < 27; ++s)
      if (mask[n] & (1u << s)) pos[static_cast<std::size_t>(n) * 27 + s] = static_cast<std::int8_t>(p++);
  }
  const Eigen::Index dofs = 3 * static_cast<Eigen::Index>(n_free);
  SpMat k(dofs, dofs);
  k.resizeNonZeros(static_cast<Eigen::Index>(base[n_free]));
  int* outer = k.outerIndexPtr();
  int* inner = k.innerIndexPtr();
  double* val = k.valuePtr();
  std::vector<int> free_to_node(n_free);
  for (int node = 0; node < m.node_count(); ++node)
    if (free_of_node[node] >= 0) free_to_node[free_of_node[node]] = node;
  for (int n = 0; n < n_free; ++n) {
    const int c = std::popcount(mask[n]);
    const auto& l = m.node_lattice[free_to_node[n]];
    for (int r = 0; r < 3; ++r) {
      const std::int64_t start = base[n] + 3 * c * r;
      outer[3 * n + r] = static_cast<int>(start);
      int p = 0;
      for (int s = 0; s < 27; ++s) {
        if (!(mask[n] & (1u << s))) continue;
        const int da = s % 3 - 1, dc = (s / 3) % 3 - 1, db = s / 9 - 1;
        const int col_node = free_of_node[m.node_at(l[0] + da, l[1] + db, l[2] + dc)];
        for (int q = 0; q < 3; ++q) {
          inner[start + 3 * p + q] = 3 * col_node + q;
          val[start + 3 * p + q] = 0.0;
        }
        ++p;
      }
    }
  }
  outer[dofs] = static_cast<int>(base[n_free]);
  // Pass 2: add K_e blocks.
  for (const auto& nodes : m.element_nodes)
    for (int a = 0; a < 8; ++a) {
      const int fa = free_of_node[nodes[a]];
      if (fa < 0) continue;
      const auto& la = m.node_lattice[nodes[a]];
      const int c = std::popcount(mask[fa]);
      for (int b = 0; b < 8; ++b) {
        if (free_of_node[nodes[b]] < 0) continue;
        const auto& lb = m.node_lattice[nodes[b]];
        const int p = pos[static_cast<std::size_t>(fa) * 27 +
                          slot_of(lb[0] - la[0], lb[1] - la[1], lb[2] - la[2])];
        for (int r = 0; r < 3; ++r) {
          double* row = val + base[fa] + 3 * c * r + 3 * p;
          for (int q = 0; q < 3; ++q) row[q] += ke(3 * a + r, 3 * b + q);
        }
      }
    }
  return k;  // symmetric, so the row layout is also the column layout
}

SolveStats solve_static(const VoxelMesh& m, const Matrix24& ke, const Eigen::VectorXd& f,
                        Eigen::VectorXd& u, const SolverOptions& o) {
  const Eigen::Index n_dofs = 3 * static_cast<Eigen::Index>(m.node_count());
  if (u.size() != n_dofs) u = Eigen::VectorXd::Zero(n_dofs);
  if (o.method == SolverMethod::matrix_free_jacobi) return matrix_free_pcg(m, ke, f, u, o, false);
  if (o.method == SolverMethod::matrix_free_two_level) return matrix_free_pcg(m, ke, f, u, o, true);

  int n_free = 0;
  const std::vector<int> free_of_node = number_free(m, n_free);
  const SpMat k = assemble_stiffness(m, ke, free_of_node, n_free);
  const Eigen::VectorXd b = gather_free(f, free_of_node, n_free);
  Eigen::VectorXd x = gather_free(u, free_of_node, n_free);
  SolveStats s;
  if (n_free == 0) {
    u.setZero();
    s.converged = true;
    return s;
  }
  switch (o.method) {
    case SolverMethod::assembled_ic: {
      Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper,
                               Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::AMDOrdering<int>>>
          cg;
      s = run_iterative(cg, k, b, x, o);
      break;
    }
    case SolverMethod::assembled_jacobi: {
      Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper> cg;
      s = run_iterative(cg, k, b, x, o);
      break;
    }
    case SolverMethod::direct_ldlt:
    default: {
      Eigen::SimplicialLDLT<SpMat, Eigen::Lower> ldlt(k);
      x = ldlt.solve(b);
      const double bn = b.norm();
      s.relative_residual = bn > 0 ? (b - k * x).norm() / bn : 0.0;
      s.converged = ldlt.info() == Eigen::Success && x.allFinite();
      break;
    }
  }
  scatter_free(x, free_of_node, u);
  return s;
}

std::vector<double> element_von_mises(const VoxelMesh& m, const Matrix6& d, const Eigen::VectorXd& u) {
  const Matrix6x24 db = d * hex8_b_matrix(m.h_m, 0.0, 0.0, 0.0);
  std::vector<double> vm(m.element_nodes.size());
  Vector24 ue;
  for (std::size_t e = 0; e < m.element_nodes.size(); ++e) {
    for (int a = 0; a < 8; ++a) ue.segment<3>(3 * a) = u.segment<3>(3 * m.element_nodes[e][a]);
    vm[e] = von_mises(db * ue);
  }
  return vm;
}

}  // namespace tarsus::fea
