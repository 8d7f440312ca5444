#include "tarsus/evo/ga.hpp"

#include <string>

#include "tarsus/core/error.hpp"
#include "tarsus/evo/operators.hpp"
#include "tarsus/evo/selection.hpp"

namespace tarsus::evo {

Rng make_rng(std::uint64_t seed, int generation, int individual, Purpose purpose) {
  return Rng(seed, static_cast<std::uint64_t>(generation), static_cast<std::uint64_t>(individual),
             static_cast<std::uint64_t>(purpose));
}

namespace {
void check_int(const char* field, int v, int lo, int hi) {
  if (v < lo || v > hi)
    throw InputError("config", std::string("ga.") + field,
                     "value " + std::to_string(v) + " out of range [" + std::to_string(lo) + ", " +
                         std::to_string(hi) + "]");
}
void check_prob(const char* field, double v, double lo = 0.0, double hi = 1.0) {
  if (!(v >= lo && v <= hi))
    throw InputError("config", std::string("ga.") + field,
                     "value " + format_number(v) + " out of range [" + format_number(lo) + ", " +
                         format_number(hi) + "]");
}
}  // namespace

void validate(const GaConfig& c) {
  check_int("population", c.population, 2, 100000);
  check_int("children", c.children, 1, 100000);
  check_int("generations", c.generations, 0, 1000000);
  check_int("tournament_size", c.tournament_size, 1, c.population);
  check_prob("crossover_probability", c.crossover_probability);
  check_prob("coordinate_mutation_probability", c.coordinate_mutation_probability);
  check_prob("mutation_sigma_fraction", c.mutation_sigma_fraction, 0.0, 10.0);
  check_prob("p_thickness", c.p_thickness);
  check_prob("p_control_point", c.p_control_point);
  check_prob("p_spline", c.p_spline);
}

std::vector<Individual> initial_population(const GaConfig& c, std::uint64_t seed) {
  std::vector<Individual> pop(static_cast<std::size_t>(c.population));
  for (int i = 0; i < c.population; ++i) {
    Rng rng = make_rng(seed, 0, i, Purpose::kInit);
    Individual& ind = pop[static_cast<std::size_t>(i)];
    ind.genome = random_genome(rng, c.limits);
    ind.birth = birth_index(c.population, c.children, 0, i);
    ind.generation = 0;
    ind.index = i;
    ind.operators = {"random"};
  }
  return pop;
}

void mutate(Individual& child, const GaConfig& c, Rng& rng) {
  const int n = mutate_coordinates(child.genome, c.mutation_sigma_fraction,
                                   c.coordinate_mutation_probability, c.limits, rng);
  if (n > 0) child.operators.push_back("gauss:" + std::to_string(n));
  // Each structural mutation has its own uniform draw, always consumed.
  const bool t = rng.bernoulli(c.p_thickness);
  const bool p = rng.bernoulli(c.p_control_point);
  const bool s = rng.bernoulli(c.p_spline);
  if (t) child.operators.push_back(mutate_thickness(child.genome, c.limits, rng));
  if (p) child.operators.push_back(mutate_control_point(child.genome, c.limits, rng));
  if (s) child.operators.push_back(mutate_spline_count(child.genome, c.limits, rng));
}

std::vector<Individual> make_children(const std::vector<Individual>& parents, const GaConfig& c,
                                      std::uint64_t seed, int generation) {
  std::vector<Individual> kids;
  kids.reserve(static_cast<std::size_t>(c.children));
  for (int pair = 0; 2 * pair < c.children; ++pair) {
    Rng rng = make_rng(seed, generation, pair, Purpose::kParents);
    const Individual& pa = parents[tournament(parents, c.tournament_size, rng)];
    const Individual& pb = parents[tournament(parents, c.tournament_size, rng)];
    const bool cross = rng.bernoulli(c.crossover_probability);
    Genome g1 = pa.genome, g2 = pb.genome;
    std::string op = "copy";
    if (cross) {
      CrossoverResult r = two_point_crossover(pa.genome, pb.genome, rng);
      g1 = std::move(r.first);
      g2 = std::move(r.second);
      op = "crossover[" + std::to_string(r.point_a) + "," + std::to_string(r.point_b) + ")";
    }
    Genome* genomes[2] = {&g1, &g2};
    for (int k = 0; k < 2 && 2 * pair + k < c.children; ++k) {
      const int idx = 2 * pair + k;
      Individual child;
      child.genome = std::move(*genomes[k]);
      child.generation = generation;
      child.index = idx;
      child.birth = birth_index(c.population, c.children, generation, idx);
      child.parent_a = k == 0 ? pa.birth : pb.birth;
      child.parent_b = k == 0 ? pb.birth : pa.birth;
      child.operators.push_back(op);
      Rng mrng = make_rng(seed, generation, idx, Purpose::kMutation);
      if (enforce_spline_count(child.genome, c.limits, mrng)) child.operators.push_back("repair");
      mutate(child, c, mrng);
      kids.push_back(std::move(child));
    }
  }
  return kids;
}

}  // namespace tarsus::evo
