#include "tarsus/sim/evaluate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tarsus/core/file_io.hpp"
#include "tarsus/genome/genome_json.hpp"
#include "test_environments.hpp"

namespace tarsus {
namespace {

Genome fixture(const std::string& name) {
  const std::string path = std::string(TARSUS_TEST_DATA_DIR) + "/genomes/" + name;
  return genome_from_json(read_text_file(path), path);
}

TEST(EvaluateGenome, ColumnWithoutContactCostsLinkDynamicsOnly) {
  testenv::NoContact env;
  const EvaluationConfig config;
  const GenomeEvaluation ev = evaluate_genome_detailed(fixture("good_column.json"), config, env);
  const EvaluationRecord& r = ev.record;
  ASSERT_TRUE(r.ok()) << r.reject_kind << ": " << r.reject_reason;
  EXPECT_EQ(r.env_torque_mean_nm, 0.0);
  EXPECT_GT(r.torque_mean_nm, 0.0);
  EXPECT_GT(r.voxel_count, 0);
  EXPECT_NEAR(r.occupancy_percent, 100.0 * r.voxel_count / (16.0 * 32 * 16), 1e-12);
  EXPECT_DOUBLE_EQ(r.fitness, study_fitness(r.torque_mean_nm, r.occupancy_percent));
  // Tibia mass = voxels × (5 mm)³ × PLA density.
  EXPECT_NEAR(ev.tibia.mass_kg, r.voxel_count * 1.25e-7 * 1240.0, 1e-9);
  EXPECT_FALSE(ev.fea_screened);  // no environment loads published in this config
  EXPECT_EQ(env.steps, 3000);
}

TEST(EvaluateGenome, ContactAddsEnvironmentTorque) {
  testenv::SpringFloor floor(0.0, 2.0e4, 50.0);
  const EvaluationRecord r = evaluate_genome(fixture("good_column.json"), EvaluationConfig{}, floor);
  ASSERT_TRUE(r.ok());
  EXPECT_GT(r.env_torque_mean_nm, 0.0);
}

TEST(EvaluateGenome, DisconnectedLegIsRejectedBeforeTheStride) {
  // One spline hangs from the top and stops at mid-length; the other floats below.
  Genome g;
  g.splines.push_back({Bezier({Vec3(2, 0, 8), Vec3(2, 5, 8), Vec3(2, 10, 8)}), 1});
  g.splines.push_back({Bezier({Vec3(14, 20, 8), Vec3(14, 26, 8), Vec3(14, 32, 8)}), 1});
  testenv::NoContact env;
  const EvaluationRecord r = evaluate_genome(g, EvaluationConfig{}, env);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.reject_kind, "disconnected");
  EXPECT_TRUE(std::isinf(r.fitness));
  EXPECT_EQ(env.steps, 0);
}

TEST(EvaluateGenome, UnstableEnvironmentIsRejectedWithItsReason) {
  testenv::Failing env(10, false);
  const EvaluationRecord r = evaluate_genome(fixture("good_column.json"), EvaluationConfig{}, env);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.reject_kind, "unstable");
  EXPECT_NE(r.reject_reason.find("particle blow-up"), std::string::npos);
}

}  // namespace
}  // namespace tarsus
