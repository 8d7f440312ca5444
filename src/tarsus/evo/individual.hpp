#pragma once
// One member of a population: its genome, its evaluation and its lineage.
#include <cstdint>
#include <string>
#include <vector>

#include "tarsus/genome/genome.hpp"
#include "tarsus/sim/evaluation_record.hpp"

namespace tarsus::evo {

struct Individual {
  Genome genome;
  EvaluationRecord record;   // filled by the evaluator (run/)
  std::int64_t birth = -1;   // unique, increasing birth index within a run (the tie-break)
  int generation = 0;        // 0 = initial population
  int index = 0;             // position among the generation's children (or initial members)
  std::int64_t parent_a = -1, parent_b = -1;  // birth indices; −1 for the initial population
  std::vector<std::string> operators;  // applied, in order ("random", "crossover[1,3)", ...)
};

// Birth index of child `index` of `generation` (≥ 1): the initial population takes
// 0..μ−1, generation g's children μ + (g−1)·λ .. μ + g·λ − 1.
inline std::int64_t birth_index(int population, int children, int generation, int index) {
  if (generation == 0) return index;
  return population + static_cast<std::int64_t>(generation - 1) * children + index;
}

}  // namespace tarsus::evo
