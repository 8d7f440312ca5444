// Spacing convergence of the water model (issue 6): refining the particle spacing 1.5×
// (d0 = 5 mm → 3.33 mm, the `water-fine` preset) changes a leg's stride torque by less
// than 10 %.
//
// A full stride costs ~500 s of processor time at 5 mm and ~3.4× that at 3.33 mm, so the
// check runs a reduced but like-for-like version: the whole 3000-step stride with full
// servo and link dynamics (sim/stride), the water acting only over the middle window
// s = t/T ∈ [0.4, 0.6] (600 control steps; the foot is deepest there and moves fastest
// along the tank), in a tank 0.20 × 0.16 m (70 mm deep) that holds the window's foot path
// with ≥ 30 mm to the walls. Outside the window the water is not stepped and puts no load
// on the leg. Both spacings use the same leg, tank, window and gait; the torque compared is
// τ̄ over the window (Σ_j |τ_j| per step, servo torque) and, printed beside it, the
// environment's part alone (Σ_j |Jᵀ W|).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>

#include "tarsus/core/file_io.hpp"
#include "tarsus/env/fluid/fluid_environment.hpp"
#include "tarsus/genome/genome_json.hpp"
#include "tarsus/shape/mesh_io.hpp"
#include "tarsus/shape/mesh_voxelize.hpp"
#include "tarsus/sim/evaluate.hpp"

namespace tarsus {
namespace {

// The fluid, stepped only for control steps [first, last); zero load elsewhere.
class WindowedFluid final : public Environment {
 public:
  WindowedFluid(fluid::FluidEnvironment& inner, int first, int last)
      : inner_(inner), first_(first), last_(last) {}
  std::string name() const override { return "fluid"; }
  void set_body(const TriangleMesh& mesh) override { inner_.set_body(mesh); }
  void reset() override {
    inner_.reset();
    n_ = 0;
  }
  StepStatus step(const BodyState& state, double dt_s, Wrench& wrench) override {
    const int n = n_++;
    if (n < first_ || n >= last_) {
      wrench = Wrench{};
      return {};
    }
    return inner_.step(state, dt_s, wrench);
  }

 private:
  fluid::FluidEnvironment& inner_;
  int first_, last_, n_ = 0;
};

double cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct WindowTorque {
  double tau = 0.0, env = 0.0;  // means over the window, N·m
  std::size_t particles = 0;
  double cpu = 0.0;
};

WindowTorque stride_window(const Genome& g, const std::string& preset, int first, int last) {
  fluid::TankSpec tank;
  tank.size_x_m = 0.20;
  tank.size_y_m = 0.16;
  fluid::FluidEnvironment water(fluid::fluid_preset(preset), tank);
  WindowedFluid env(water, first, last);
  EvaluationConfig cfg;
  cfg.stride.keep_trace = true;
  const double c0 = cpu_s();
  const GenomeEvaluation e = evaluate_genome_detailed(g, cfg, env);
  WindowTorque w;
  w.cpu = cpu_s() - c0;
  w.particles = water.solver().fluid_count();
  EXPECT_EQ(e.record.status, EvalStatus::kOk) << e.record.reject_reason;
  EXPECT_EQ(water.stats().escaped, 0);
  if (e.stride.trace.size() < static_cast<std::size_t>(last)) return w;
  for (int n = first; n < last; ++n) {
    const StrideSample& s = e.stride.trace[static_cast<std::size_t>(n)];
    for (int j = 0; j < kLegJoints; ++j) {
      w.tau += std::abs(s.torque_nm[static_cast<std::size_t>(j)]);
      w.env += std::abs(s.env_torque_nm[static_cast<std::size_t>(j)]);
    }
  }
  w.tau /= last - first;
  w.env /= last - first;
  return w;
}

TEST(FluidConvergence, RefiningSpacing1p5xChangesStrideTorqueByLessThan10Percent) {
  const std::string path = std::string(TARSUS_TEST_DATA_DIR) + "/genomes/good_column.json";
  const Genome g = genome_from_json(read_text_file(path), path);
  const Gait gait;
  const int first = static_cast<int>(0.4 * gait.steps), last = static_cast<int>(0.6 * gait.steps);
  const WindowTorque coarse = stride_window(g, "water", first, last);
  const WindowTorque fine = stride_window(g, "water-fine", first, last);
  const double rel = std::abs(fine.tau - coarse.tau) / fine.tau;
  const double rel_env = std::abs(fine.env - coarse.env) / fine.env;
  std::printf("window s in [0.4, 0.6], good_column.json, tank 0.20 x 0.16 x 0.07 m\n");
  std::printf("d0 5 mm:    tau %.5f N·m  env %.5f N·m  %zu particles  %.1f s cpu\n", coarse.tau,
              coarse.env, coarse.particles, coarse.cpu);
  std::printf("d0 3.33 mm: tau %.5f N·m  env %.5f N·m  %zu particles  %.1f s cpu\n", fine.tau,
              fine.env, fine.particles, fine.cpu);
  std::printf("relative change: tau %.4f  env part %.4f\n", rel, rel_env);
  EXPECT_LT(rel, 0.10);
}

// The whole stride in the default tank, solved in the active window (FluidParams::
// active_margin_m, on by default), at both spacings: the stock forked foot.
TEST(FluidConvergence, WholeStrideInTheActiveWindowChangesByLessThan10Percent) {
  const std::string path = std::string(TARSUS_TEST_DATA_DIR) + "/../../baselines/forked_foot.stl";
  const TriangleMesh mesh = read_mesh_file(path);
  EvaluationConfig cfg;
  const VoxelGrid grid = voxelize_mesh(mesh, cfg.voxelize);
  double tau[2], env[2], cpu[2];
  std::size_t n[2];
  const char* presets[2] = {"water", "water-fine"};
  for (int k = 0; k < 2; ++k) {
    fluid::FluidEnvironment water(fluid::fluid_preset(presets[k]));
    const double c0 = cpu_s();
    const GenomeEvaluation e = evaluate_leg_detailed(grid, &mesh, cfg, water);
    cpu[k] = cpu_s() - c0;
    ASSERT_EQ(e.record.status, EvalStatus::kOk) << e.record.reject_reason;
    EXPECT_EQ(water.stats().escaped, 0);
    tau[k] = e.record.torque_mean_nm;
    env[k] = e.record.env_torque_mean_nm;
    n[k] = water.solver().fluid_count();
  }
  std::printf("whole stride, forked_foot.stl, default tank, active margin %.3f m\n",
              fluid::fluid_preset("water").active_margin_m);
  for (int k = 0; k < 2; ++k)
    std::printf("%-10s tau %.5f N·m  env %.5f N·m  %zu particles  %.1f s cpu (with the FEA screen)\n",
                presets[k], tau[k], env[k], n[k], cpu[k]);
  const double rel = std::abs(tau[1] - tau[0]) / tau[1];
  std::printf("relative change: tau %.4f  env part %.4f\n", rel,
              std::abs(env[1] - env[0]) / env[1]);
  EXPECT_LT(rel, 0.10);
}

}  // namespace
}  // namespace tarsus
