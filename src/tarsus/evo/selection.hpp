#pragma once
// Ranking, parent and survivor selection.
//
// Ranking order (minimisation), used everywhere an order is needed:
//   1. valid (status ok with a finite fitness) before rejected;
//   2. lower fitness first;
//   3. earlier birth index first (stable and reproducible: an older individual wins a tie,
//      so a duplicate child never displaces the parent it copies).
// Rejected individuals are ordered among themselves by birth index only.
#include <vector>

#include "tarsus/core/rng.hpp"
#include "tarsus/evo/individual.hpp"

namespace tarsus::evo {

bool is_valid(const EvaluationRecord& r);
// Strict weak order: true when a ranks before b.
bool ranks_before(const Individual& a, const Individual& b);

// Sorts in rank order.
void rank(std::vector<Individual>& v);

// Tournament of `size` entrants drawn uniformly with replacement; returns the index in
// `pool` of the best-ranked entrant.
std::size_t tournament(const std::vector<Individual>& pool, int size, Rng& rng);

// (μ+λ): parents and children ranked together, the best μ survive (in rank order).
std::vector<Individual> select_survivors(const std::vector<Individual>& parents,
                                         const std::vector<Individual>& children, int mu);

struct GenerationStats {
  int generation = 0;
  int n_valid = 0, n_rejected = 0;
  // Over the valid members (NaN when none is valid).
  double best = 0.0, mean = 0.0, worst = 0.0, stddev = 0.0;  // stddev: population (÷n)
  std::int64_t best_birth = -1;
  int best_voxels = 0;
  double mean_voxels = 0.0;
};
// Statistics of a (survivor) population.
GenerationStats compute_stats(const std::vector<Individual>& population, int generation);

}  // namespace tarsus::evo
