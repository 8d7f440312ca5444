// Grid convergence of the soil model (issue 4): halving the SCM terrain grid spacing
// δ = 2.5 mm → 1.25 mm changes a leg's stride τ̄ by less than 5 %, for a few random valid
// legs and the good fixtures, in dry sand. The 5 mm result is printed for context only.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "tarsus/core/file_io.hpp"
#include "tarsus/core/rng.hpp"
#include "tarsus/env/registry.hpp"
#include "tarsus/genome/genome.hpp"
#include "tarsus/genome/genome_json.hpp"
#include "tarsus/sim/evaluate.hpp"

namespace tarsus {
namespace {

Genome fixture(const std::string& name) {
  const std::string path = std::string(TARSUS_TEST_DATA_DIR) + "/genomes/" + name;
  return genome_from_json(read_text_file(path), path);
}

struct TimedRun {
  EvaluationRecord record;
  double wall_s = 0.0;
};

TimedRun evaluate_in_sand(const Genome& g, double spacing_m) {
  EnvironmentOptions opts;
  opts.material = "dry-sand";
  opts.grid_spacing_m = spacing_m;
  auto env = make_environment("soil", opts);
  const auto t0 = std::chrono::steady_clock::now();
  TimedRun run;
  run.record = evaluate_genome(g, EvaluationConfig{}, *env);
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return run;
}

TEST(SoilConvergence, HalvingGridSpacingChangesStrideTorqueByLessThan5Percent) {
  constexpr int kRandomLegs = 4;
  constexpr double kTolerance = 0.05;

  std::printf("%-14s %9s %9s %9s %9s %9s %9s %8s %8s %6s %6s %7s\n", "leg", "tau5mm", "tau2.5mm",
              "tau1.25mm", "env5mm", "env2.5mm", "env1.25", "rel5/2.5", "rel2.5/1",
              "t5_s", "t2.5_s", "t1.25_s");
  // Returns false when the leg is rejected at 2.5 mm (then nothing is compared).
  auto check = [&](const std::string& name, const Genome& genome) {
    const TimedRun mid = evaluate_in_sand(genome, 0.0025);
    if (!mid.record.ok()) {
      std::printf("%-14s rejected at 2.5 mm: %s (%s)\n", name.c_str(),
                  mid.record.reject_kind.c_str(), mid.record.reject_reason.c_str());
      return false;
    }
    const TimedRun fine = evaluate_in_sand(genome, 0.00125);
    const TimedRun coarse = evaluate_in_sand(genome, 0.005);
    EXPECT_TRUE(fine.record.ok()) << name << " at 1.25 mm: " << fine.record.reject_kind << ": "
                                  << fine.record.reject_reason;
    const double t_fine = fine.record.torque_mean_nm;
    const double t_mid = mid.record.torque_mean_nm;
    const double t_coarse = coarse.record.ok() ? coarse.record.torque_mean_nm : NAN;
    const double e_coarse = coarse.record.ok() ? coarse.record.env_torque_mean_nm : NAN;
    const double rel = std::abs(t_fine - t_mid) / t_fine;
    const double rel_coarse = std::abs(t_mid - t_coarse) / t_mid;
    std::printf("%-14s %9.5f %9.5f %9.5f %9.5f %9.5f %9.5f %7.2f%% %7.2f%% %6.2f %6.2f %7.2f\n",
                name.c_str(), t_coarse, t_mid, t_fine, e_coarse, mid.record.env_torque_mean_nm,
                fine.record.env_torque_mean_nm, 100.0 * rel_coarse, 100.0 * rel, coarse.wall_s,
                mid.wall_s, fine.wall_s);
    std::fflush(stdout);
    EXPECT_LT(rel, kTolerance) << name << ": tau " << t_mid << " N m at 2.5 mm, " << t_fine
                               << " N m at 1.25 mm";
    return true;
  };

  EXPECT_TRUE(check("good_column", fixture("good_column.json")));
  EXPECT_TRUE(check("good_curvy", fixture("good_curvy.json")));
  int random_found = 0;
  for (std::uint64_t seed = 1; seed <= 200 && random_found < kRandomLegs; ++seed) {
    Rng rng(seed);
    if (check("seed " + std::to_string(seed), random_genome(rng))) ++random_found;
  }
  EXPECT_EQ(random_found, kRandomLegs) << "too few valid random legs in 200 seeds";
}

}  // namespace
}  // namespace tarsus
