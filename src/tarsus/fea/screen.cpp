#include "tarsus/fea/screen.hpp"

#include <algorithm>
#include <sstream>

#include "tarsus/fea/hex8.hpp"
#include "tarsus/shape/connectivity.hpp"

namespace tarsus::fea {

namespace {

bool layer_occupied(const VoxelGrid& g, int j) {
  if (j < 0 || j >= g.ny()) return false;
  for (int k = 0; k < g.nz(); ++k)
    for (int i = 0; i < g.nx(); ++i)
      if (g.at(i, j, k)) return true;
  return false;
}

std::string layer_range(int lo, int hi) {
  return lo == hi ? "j = " + std::to_string(lo)
                  : "j = " + std::to_string(lo) + ".." + std::to_string(hi);
}

}  // namespace

StaticResult solve_grid(const VoxelGrid& grid, const Material& mat, const LoadCase& loads,
                        const SolverOptions& solver, const Eigen::VectorXd& guess) {
  StaticResult r;
  r.mesh = build_voxel_mesh(grid);
  const Matrix6 d = elasticity_matrix(mat.youngs_modulus_pa, mat.poisson_ratio);
  const Matrix24 ke = hex8_stiffness(d, grid.voxel_size_m());
  r.force_n = assemble_loads(loads, r.mesh, grid);
  r.displacement_m = Eigen::VectorXd::Zero(3 * static_cast<Eigen::Index>(r.mesh.node_count()));
  if (guess.size() == 3 * static_cast<Eigen::Index>(r.mesh.lattice_to_node.size())) {
    for (int n = 0; n < r.mesh.node_count(); ++n) {
      const auto& l = r.mesh.node_lattice[n];
      r.displacement_m.segment<3>(3 * n) =
          guess.segment<3>(3 * static_cast<Eigen::Index>(r.mesh.lattice_index(l[0], l[1], l[2])));
    }
  }
  r.stats = solve_static(r.mesh, ke, r.force_n, r.displacement_m, solver);
  r.von_mises_pa = element_von_mises(r.mesh, d, r.displacement_m);
  for (int n = 0; n < r.mesh.node_count(); ++n)
    r.max_displacement_m = std::max(r.max_displacement_m, r.displacement_m.segment<3>(3 * n).norm());
  for (double v : r.von_mises_pa) r.max_von_mises_pa = std::max(r.max_von_mises_pa, v);
  return r;
}

ScreenResult screen_leg(const VoxelGrid& input, const Material& mat, const LoadCase& loads,
                        const ScreenOptions& opt) {
  ScreenResult out;
  out.input_voxels = input.count();
  out.bottom_layer = bottom_layer(input);
  VoxelGrid g = keep_top_connected(input);
  out.floating_voxels_removed = out.input_voxels - g.count();
  out.final_grid = g;
  if (out.input_voxels == 0) {
    out.reason = "empty voxel grid";
    return out;
  }
  if (!layer_occupied(g, out.bottom_layer)) {
    std::ostringstream s;
    s << "not connected: no voxel path from the top layer j = 0 to the bottom layer j = "
      << out.bottom_layer << " (" << out.floating_voxels_removed
      << " voxels not connected to the top); rejected before solving";
    out.reason = s.str();
    return out;
  }

  Eigen::VectorXd guess;  // previous displacement on the lattice (warm start)
  while (out.rounds < opt.max_rounds) {
    StaticResult r = solve_grid(g, mat, loads, opt.solver, guess);
    ++out.rounds;
    out.solver_iterations += r.stats.iterations;
    if (out.rounds == 1) {
      out.elements = r.mesh.element_count();
      out.nodes = r.mesh.node_count();
      out.max_displacement_m = r.max_displacement_m;
      out.max_von_mises_pa = r.max_von_mises_pa;
    }
    if (!r.stats.converged) {
      out.reason = "solver did not converge (relative residual " +
                   std::to_string(r.stats.relative_residual) + ")";
      out.final_grid = g;
      return out;
    }
    int failed_now = 0;
    for (int e = 0; e < r.mesh.element_count(); ++e) {
      if (!(r.von_mises_pa[e] <= mat.tensile_strength_pa)) {  // NaN counts as failed
        const auto& v = r.mesh.element_voxel[e];
        g.set(v[0], v[1], v[2], false);
        ++failed_now;
        out.failed_layer_min = out.failed_layer_min < 0 ? v[1] : std::min(out.failed_layer_min, v[1]);
        out.failed_layer_max = std::max(out.failed_layer_max, v[1]);
      }
    }
    out.failed_elements += failed_now;
    if (failed_now == 0) {
      out.survives = true;
      out.final_grid = g;
      return out;
    }
    const int before = g.count();
    g = keep_top_connected(g);
    out.detached_voxels += before - g.count();
    if (!layer_occupied(g, out.bottom_layer)) {
      std::ostringstream s;
      s << "failed: " << out.failed_elements << " elements above the tensile strength ("
        << mat.tensile_strength_pa << " Pa) in layers "
        << layer_range(out.failed_layer_min, out.failed_layer_max)
        << " disconnect the top from the bottom layer j = " << out.bottom_layer << " after "
        << out.rounds << " solves";
      out.reason = s.str();
      out.final_grid = g;
      return out;
    }
    guess = Eigen::VectorXd::Zero(3 * static_cast<Eigen::Index>(r.mesh.lattice_to_node.size()));
    for (int n = 0; n < r.mesh.node_count(); ++n) {
      const auto& l = r.mesh.node_lattice[n];
      guess.segment<3>(3 * static_cast<Eigen::Index>(r.mesh.lattice_index(l[0], l[1], l[2]))) =
          r.displacement_m.segment<3>(3 * n);
    }
  }
  out.reason = "failures still spreading after " + std::to_string(opt.max_rounds) + " solves";
  out.final_grid = g;
  return out;
}

}  // namespace tarsus::fea
