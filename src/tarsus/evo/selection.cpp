#include "tarsus/evo/selection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tarsus::evo {

bool is_valid(const EvaluationRecord& r) { return r.ok() && std::isfinite(r.fitness); }

bool ranks_before(const Individual& a, const Individual& b) {
  const bool va = is_valid(a.record), vb = is_valid(b.record);
  if (va != vb) return va;
  if (va && a.record.fitness != b.record.fitness) return a.record.fitness < b.record.fitness;
  return a.birth < b.birth;
}

void rank(std::vector<Individual>& v) { std::stable_sort(v.begin(), v.end(), ranks_before); }

std::size_t tournament(const std::vector<Individual>& pool, int size, Rng& rng) {
  const auto n = static_cast<std::int64_t>(pool.size());
  std::size_t best = static_cast<std::size_t>(rng.uniform_int(0, n - 1));
  for (int i = 1; i < size; ++i) {
    const auto c = static_cast<std::size_t>(rng.uniform_int(0, n - 1));
    if (ranks_before(pool[c], pool[best])) best = c;
  }
  return best;
}

std::vector<Individual> select_survivors(const std::vector<Individual>& parents,
                                         const std::vector<Individual>& children, int mu) {
  std::vector<Individual> all;
  all.reserve(parents.size() + children.size());
  all.insert(all.end(), parents.begin(), parents.end());
  all.insert(all.end(), children.begin(), children.end());
  rank(all);
  if (static_cast<int>(all.size()) > mu) all.resize(static_cast<std::size_t>(mu));
  return all;
}

GenerationStats compute_stats(const std::vector<Individual>& population, int generation) {
  GenerationStats s;
  s.generation = generation;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.best = s.mean = s.worst = s.stddev = nan;
  double sum = 0.0, voxels = 0.0;
  const Individual* best = nullptr;
  double worst = -std::numeric_limits<double>::infinity();
  for (const auto& ind : population) {
    if (!is_valid(ind.record)) {
      ++s.n_rejected;
      continue;
    }
    ++s.n_valid;
    sum += ind.record.fitness;
    voxels += ind.record.voxel_count;
    worst = std::max(worst, ind.record.fitness);
    if (best == nullptr || ranks_before(ind, *best)) best = &ind;
  }
  if (s.n_valid == 0) return s;
  s.mean = sum / s.n_valid;
  double ss = 0.0;
  for (const auto& ind : population)
    if (is_valid(ind.record)) ss += (ind.record.fitness - s.mean) * (ind.record.fitness - s.mean);
  s.stddev = std::sqrt(ss / s.n_valid);
  s.best = best->record.fitness;
  s.worst = worst;
  s.best_birth = best->birth;
  s.best_voxels = best->record.voxel_count;
  s.mean_voxels = voxels / s.n_valid;
  return s;
}

}  // namespace tarsus::evo
