#pragma once
// Morphology of the best legs (DESIGN §2, Collins et al. 2018 §5): occupied-voxel counts by
// environment, pairwise voxel similarity (voxel_similarity.hpp: agreement % and Jaccard) and
// Reeb-graph similarity (reeb_graph.hpp) on the smoothed, decimated meshes that the
// evaluation uses (shape/surface.hpp defaults), each summarised as an environment ×
// environment table of averages: within an environment over its unordered pairs of distinct
// legs, between two environments over all cross pairs.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tarsus/analysis/experiment_data.hpp"
#include "tarsus/analysis/mann_whitney.hpp"
#include "tarsus/analysis/reeb_graph.hpp"
#include "tarsus/analysis/summary_stats.hpp"
#include "tarsus/shape/mesh.hpp"
#include "tarsus/shape/surface.hpp"

namespace tarsus::analysis {

struct MorphologyOptions {
  ReebOptions reeb;
  SurfaceOptions surface;
};

using Matrix = std::vector<std::vector<double>>;

// [e][f]: within (e = f) or between-environment averages of a leg × leg matrix.
struct EnvAverages {
  std::vector<std::vector<MeanSe>> cell;
};

// Claim 4 ("legs from the same environment are more alike than legs from different ones")
// as a test: the mean similarity over the pairs of legs from one environment minus the mean
// over the pairs from two, against the same statistic with the environment labels shuffled
// among the legs (a permutation test of the similarity matrix, as ANOSIM or a Mantel test
// do: the pairs share legs and are not independent, so a rank test over pairs would not
// do). p = (1 + permutations at least as large) / (1 + permutations), one-sided (within
// more alike). Deterministic: the shuffles come from Rng(seed). NaN when there are no
// within or no between pairs.
struct WithinBetweenTest {
  double within = 0.0, between = 0.0;  // mean similarity of the within / between pairs
  double p = 1.0;
  int permutations = 0;
};
// Voxel counts of environment a's best legs against b's (claim 3, "soil legs are slimmer
// than gravel legs"): Mann–Whitney U, two-sided, x = a's repeats.
struct VoxelCountTest {
  std::string env_a, env_b;
  MannWhitneyResult result;
};

struct Morphology {
  std::vector<std::string> environments;
  std::vector<std::string> labels;   // (legs) "soil r0"
  std::vector<std::string> env_of;   // (legs)
  std::vector<int> voxel_counts;     // (legs)
  std::vector<MeanSe> voxel_count_by_env;  // (environments)
  std::vector<VoxelCountTest> voxel_count_tests;  // every pair with legs on both sides
  Matrix agreement_percent, jaccard, reeb;  // (legs × legs)
  EnvAverages agreement_avg, jaccard_avg, reeb_avg;
  WithinBetweenTest agreement_test, jaccard_test, reeb_test;
  std::vector<TriangleMesh> meshes;  // (legs) grid frame, metres
};

EnvAverages env_averages(const Matrix& m, const std::vector<std::string>& env_of,
                         const std::vector<std::string>& environments);

WithinBetweenTest within_between_test(const Matrix& m, const std::vector<std::string>& env_of,
                                      int permutations = 9999, std::uint64_t seed = 1);
// "within 95.02 vs between 93.1: permutation p = 0.0012 (one-sided, 9999 shuffles of the
// environment labels) *" (compare's text and the report).
std::string within_between_line(const WithinBetweenTest& t);

Morphology analyse_morphology(const ExperimentData& data, const MorphologyOptions& opt = {});

nlohmann::json to_json(const Morphology& m);
std::string to_text(const Morphology& m);

}  // namespace tarsus::analysis
