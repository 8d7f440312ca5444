#include "tarsus/evo/ga.hpp"

#include <gtest/gtest.h>

#include "tarsus/core/error.hpp"
#include "tarsus/evo/selection.hpp"

namespace tarsus::evo {
namespace {

std::vector<Individual> evaluated_initial(const GaConfig& c, std::uint64_t seed) {
  auto pop = initial_population(c, seed);
  for (auto& p : pop) {
    p.record.status = EvalStatus::kOk;
    p.record.fitness = static_cast<double>(p.genome.splines.size()) + 0.01 * p.index;
  }
  rank(pop);
  return pop;
}

TEST(Ga, InitialPopulationIsUniformAndValid) {
  GaConfig c;
  auto pop = initial_population(c, 42);
  ASSERT_EQ(pop.size(), 20u);
  for (int i = 0; i < 20; ++i) {
    EXPECT_EQ(pop[i].birth, i);
    EXPECT_NO_THROW(tarsus::validate(pop[i].genome, c.limits));
  }
  EXPECT_EQ(initial_population(c, 42)[7].genome, pop[7].genome);
  EXPECT_FALSE(initial_population(c, 43)[7].genome == pop[7].genome);
}

TEST(Ga, ChildrenDeterministicValidAndLabelled) {
  GaConfig c;
  auto pop = evaluated_initial(c, 1);
  auto a = make_children(pop, c, 1, 1);
  auto b = make_children(pop, c, 1, 1);
  auto other = make_children(pop, c, 1, 2);
  ASSERT_EQ(a.size(), 20u);
  for (int i = 0; i < 20; ++i) {
    EXPECT_EQ(a[i].genome, b[i].genome);
    EXPECT_EQ(a[i].operators, b[i].operators);
    EXPECT_EQ(a[i].birth, 20 + i);
    EXPECT_EQ(a[i].generation, 1);
    EXPECT_GE(a[i].parent_a, 0);
    EXPECT_NO_THROW(tarsus::validate(a[i].genome, c.limits));
    EXPECT_FALSE(a[i].operators.empty());
  }
  EXPECT_FALSE(a[0].genome == other[0].genome);
  EXPECT_EQ(make_children(pop, c, 1, 3)[0].birth, 20 + 2 * 20);
}

TEST(Ga, OddChildCount) {
  GaConfig c;
  c.children = 5;
  auto kids = make_children(evaluated_initial(c, 1), c, 1, 1);
  ASSERT_EQ(kids.size(), 5u);
  EXPECT_EQ(kids[4].index, 4);
}

// Each structural mutation is tested with its own draw: frequencies 0.2, 0.2, 0.1,
// independent (joint frequency = product).
TEST(Ga, StructuralMutationFrequencies) {
  GaConfig c;
  Rng init(3);
  const int n = 40000;
  int t = 0, p = 0, s = 0, tp = 0;
  for (int i = 0; i < n; ++i) {
    Individual child;
    child.genome = random_genome(init, c.limits);
    Rng rng(17, static_cast<std::uint64_t>(i));
    mutate(child, c, rng);
    bool ht = false, hp = false;
    for (const auto& op : child.operators) {
      if (op.rfind("thickness", 0) == 0) ht = true;
      if (op.rfind("point", 0) == 0) hp = true;
      if (op.rfind("spline", 0) == 0) ++s;
    }
    t += ht;
    p += hp;
    tp += ht && hp;
  }
  EXPECT_NEAR(t / double(n), 0.2, 0.006);
  EXPECT_NEAR(p / double(n), 0.2, 0.006);
  EXPECT_NEAR(s / double(n), 0.1, 0.005);
  EXPECT_NEAR(tp / double(n), 0.04, 0.003);
}

TEST(Ga, ConfigValidationNamesField) {
  GaConfig c;
  c.tournament_size = 50;
  try {
    validate(c);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "ga.tournament_size");
  }
  c = GaConfig{};
  c.p_spline = 1.5;
  EXPECT_THROW(validate(c), InputError);
}

TEST(Ga, EvolutionImprovesASimpleObjective) {
  GaConfig c;
  auto fitness = [](const Genome& g) {
    double f = 0;  // sum of squared distances of control points to the grid centre
    for (const auto& s : g.splines)
      for (const auto& p : s.curve.control_points()) f += (p - Vec3(8, 16, 8)).squaredNorm();
    return f;
  };
  auto pop = initial_population(c, 9);
  for (auto& p : pop) p.record.fitness = fitness(p.genome);
  rank(pop);
  const double start = pop.front().record.fitness;
  for (int g = 1; g <= 30; ++g) {
    auto kids = make_children(pop, c, 9, g);
    for (auto& k : kids) k.record.fitness = fitness(k.genome);
    pop = select_survivors(pop, kids, c.population);
  }
  EXPECT_LT(pop.front().record.fitness, 0.5 * start);
}

}  // namespace
}  // namespace tarsus::evo
