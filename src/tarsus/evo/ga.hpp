#pragma once
// The generational loop's pure steps. The GA owns no threads and no evaluator: a driver
// (run/) alternates   children = make_children(pop)  →  evaluate(children)  →
// pop = select_survivors(pop, children).
//
// Randomness: every draw comes from Rng(seed, generation, individual, purpose), so a child
// depends only on (seed, generation, its index, the ranked parent population) — never on
// thread count, scheduling or on whether the run was resumed.
#include <cstdint>
#include <vector>

#include "tarsus/evo/ga_config.hpp"
#include "tarsus/evo/individual.hpp"

namespace tarsus::evo {

// Rng purposes (the fourth key word).
enum class Purpose : std::uint64_t { kInit = 1, kParents = 2, kMutation = 3 };

Rng make_rng(std::uint64_t seed, int generation, int individual, Purpose purpose);

// Throws InputError("config", "ga.<field>", ...) for values out of range.
void validate(const GaConfig& c);

// Generation 0: μ uniform random genomes (DESIGN §2), unevaluated.
std::vector<Individual> initial_population(const GaConfig& c, std::uint64_t seed);

// λ children of `generation` (≥ 1) from the evaluated parent population. Pairs of children
// (2p, 2p+1) come from one crossover of two tournament winners, drawn from
// Rng(seed, generation, p, kParents); each child is then mutated with its own
// Rng(seed, generation, child, kMutation): Gaussian coordinates, then thickness, control
// point and spline structural mutations, each behind its own Bernoulli draw.
std::vector<Individual> make_children(const std::vector<Individual>& parents, const GaConfig& c,
                                      std::uint64_t seed, int generation);

// Mutation of one child (exposed for tests): appends the operators applied.
void mutate(Individual& child, const GaConfig& c, Rng& rng);

}  // namespace tarsus::evo
