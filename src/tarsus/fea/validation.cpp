#include "tarsus/fea/validation.hpp"

#include <cmath>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "tarsus/fea/calculix.hpp"
#include "tarsus/fea/material.hpp"
#include "tarsus/fea/screen.hpp"

namespace tarsus::fea {

VoxelGrid cantilever_grid(int side, int length, double h_m) {
  VoxelGrid g(side, length, side, h_m);
  for (int j = 0; j < length; ++j)
    for (int k = 0; k < side; ++k)
      for (int i = 0; i < side; ++i) g.set(i, j, k, true);
  return g;
}

namespace {

LoadCase tip_load(double force_n) {
  LoadCase lc;
  lc.name = "cantilever tip";
  lc.bottom_force_n = Vec3(force_n, 0.0, 0.0);
  return lc;
}

StaticResult solve_cantilever(int side, int length, double h_m, double force_n) {
  SolverOptions so;
  so.relative_tolerance = 1e-10;
  return solve_grid(cantilever_grid(side, length, h_m), pla(), tip_load(force_n), so);
}

}  // namespace

CantileverRun run_cantilever(int side, int length, double h_m, double force_n) {
  const Material mat = pla();
  const VoxelGrid g = cantilever_grid(side, length, h_m);
  const StaticResult r = solve_cantilever(side, length, h_m, force_n);
  const std::vector<int> tip = bottom_face_nodes(r.mesh, g);
  CantileverRun out;
  for (int n : tip) out.tip_deflection_m += r.displacement_m(3 * n) / static_cast<double>(tip.size());
  out.max_displacement_m = r.max_displacement_m;
  out.iterations = r.stats.iterations;
  const double b = side * h_m, len = length * h_m;
  const double inertia = b * b * b * b / 12.0;
  out.euler_bernoulli_m = force_n * len * len * len / (3.0 * mat.youngs_modulus_pa * inertia);
  const double shear_modulus = mat.youngs_modulus_pa / (2.0 * (1.0 + mat.poisson_ratio));
  out.timoshenko_m = out.euler_bernoulli_m + force_n * len / (5.0 / 6.0 * shear_modulus * b * b);
  return out;
}

std::vector<ValidationCase> fea_validation_cases() {
  std::vector<ValidationCase> cases;
  // Beam theory. Trilinear hexes with full integration lock in bending (parasitic shear),
  // so a 4-element-thick mesh is a few % stiff; the tolerance reflects that (docs/fea.md
  // has the convergence over refinement).
  cases.push_back(ValidationCase{
      "fea/cantilever/euler-bernoulli/4x4x40", "fea", true, [] {
        const CantileverRun r = run_cantilever(4, 40, 0.005, 10.0);
        return std::vector<ValidationResult>{make_relative_result(
            "fea/cantilever/euler-bernoulli/4x4x40", "tip_deflection_m", r.tip_deflection_m,
            r.euler_bernoulli_m, 0.05, "Euler–Bernoulli δ = F L³/(3 E I) (REFERENCES.md, Structures)",
            "C3D8 full integration, 4 elements through the thickness: stiff by bending locking")};
      }});
  cases.push_back(ValidationCase{
      "fea/cantilever/calculix/3x3x12", "fea", true, [] {
        const std::string name = "fea/cantilever/calculix/3x3x12";
        const StaticResult r = solve_cantilever(3, 12, 0.005, 10.0);
        if (!calculix_available()) {
          ValidationResult v;
          v.name = name;
          v.quantity = "max_displacement_m";
          v.measured = r.max_displacement_m;
          v.note = "skipped: ccx (Debian calculix-ccx) not on PATH";
          return std::vector<ValidationResult>{v};
        }
        const std::string dir = (std::filesystem::temp_directory_path() /
                                 ("tarsus-fea-validate-" + std::to_string(::getpid())))
                                    .string();
        const auto u = run_calculix(calculix_deck(r.mesh, r.force_n, pla(), name), dir);
        std::filesystem::remove_all(dir);
        double ref = 0.0;
        for (const auto& [id, d] : u) ref = std::max(ref, d.norm());
        return std::vector<ValidationResult>{make_relative_result(
            name, "max_displacement_m", r.max_displacement_m, ref, 0.01,
            "CalculiX ccx, identical C3D8 mesh and nodal loads")};
      }});
  return cases;
}

}  // namespace tarsus::fea
