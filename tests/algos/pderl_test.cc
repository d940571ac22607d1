// PDERL's operators on hand-built networks, memories and populations (expectations by hand or by
// finite differences), and its generation loop.

#include "algos/pderl.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "algos/ddpg.h"
#include "core/compute.h"
#include "tests/algos/action_reward_env.h"

namespace aerl {
namespace {

using testing::ActionRewardEnv;

std::vector<float> params(const Mlp& net) {
  return {net.parameters().begin(), net.parameters().end()};
}

Matrix random_states(int rows, int cols, std::uint64_t seed) {
  Rng rng(seed);
  Matrix m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(rng.uniform(-1, 1));
  return m;
}

// A one-layer network y = w·s + b of one input.
Mlp affine(float w, float b, OutputActivation out = OutputActivation::linear) {
  Mlp net(MlpSpec{{1, 1}, Activation::relu, out});
  net.layer(0).weight(0, 0) = w;
  net.layer(0).bias(0) = b;
  return net;
}

// A critic Q(s, a) = a (input [s; a]).
Mlp action_value_critic() {
  Mlp critic(MlpSpec{{2, 1}, Activation::relu, OutputActivation::linear});
  critic.layer(0).weight(0, 0) = 0.0f;
  critic.layer(0).weight(0, 1) = 1.0f;
  critic.layer(0).bias(0) = 0.0f;
  return critic;
}

TEST(PderlTest, SensitivityOfALinearLayerIsTheSumOfItsInputs) {
  Mlp net(MlpSpec{{2, 3}, Activation::relu, OutputActivation::linear});
  Rng rng(1);
  net.init(rng);
  const Matrix states = random_states(2, 5, 2);
  std::vector<float> s = pderl::sensitivity(net, states);
  const Mlp::LayerView l = net.layer(0, s);
  for (int k = 0; k < 3; ++k) {
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(l.weight(k, j), std::abs(states.row(j).sum()), 1e-5);
    EXPECT_EQ(l.bias(k), 0.0f);  // biases are not mutated: no sensitivity
  }
}

TEST(PderlTest, SensitivityMatchesFiniteDifferencesOfTheSummedOutputs) {
  // √(Σ_k (∂F_k/∂w)²), F_k(θ) = Σ_b y_k(s_b), by central differences in double.
  Mlp net(MlpSpec{{3, 8, 8, 2}, Activation::tanh, OutputActivation::tanh, {true, true}});
  Rng rng(3);
  net.init(rng);
  const Matrix states = random_states(3, 16, 4);
  const std::vector<float> s = pderl::sensitivity(net, states);
  auto summed = [&](Mlp& n) {
    const Matrix y = n.forward(ConstMatrixMap(states.data(), states.rows(), states.cols()));
    return Eigen::VectorXd(y.cast<double>().rowwise().sum());
  };
  // Which parameters are weight-matrix entries.
  std::vector<char> is_weight(net.parameter_count(), 0);
  for (int l = 0; l < net.layer_count(); ++l) {
    const MatrixMap w = net.layer(l).weight;
    const auto first = static_cast<std::size_t>(w.data() - net.parameters().data());
    std::fill_n(is_weight.begin() + static_cast<long>(first), w.size(), 1);
  }
  Mlp probe = net;
  const std::span<float> p = probe.parameters();
  const float h = 1e-2f;
  int checked = 0;
  for (std::size_t i = 0; i < p.size(); i += 3) {
    const float w = p[i];
    p[i] = w + h;
    const Eigen::VectorXd up = summed(probe);
    p[i] = w - h;
    const Eigen::VectorXd down = summed(probe);
    p[i] = w;
    const double fd = ((up - down) / (2.0 * h)).norm();
    if (!is_weight[i]) {
      EXPECT_EQ(s[i], 0.0f) << "parameter " << i;
      continue;
    }
    EXPECT_NEAR(s[i], fd, 2e-3 + 2e-2 * fd) << "parameter " << i;
    ++checked;
  }
  EXPECT_GT(checked, 25);
}

TEST(PderlTest, ProximalMutationScalesEachWeightsNoiseByItsSensitivity) {
  Mlp net(MlpSpec{{3, 6, 2}, Activation::tanh, OutputActivation::tanh, {true}});
  Rng init(5);
  net.init(init);
  const Matrix states = random_states(3, 32, 6);
  const std::vector<float> s = pderl::sensitivity(net, states);
  const std::vector<float> before = params(net);
  Rng rng(7), replay(7);
  const double change = pderl::proximal_mutate(net, states, 0.05, rng);
  const std::vector<float> after = params(net);
  double total = 0.0;
  int weights = 0;
  for (int l = 0; l < net.layer_count(); ++l) {
    const MatrixMap w = net.layer(l).weight;
    const auto first = static_cast<std::size_t>(w.data() - net.parameters().data());
    for (std::size_t k = first; k < first + static_cast<std::size_t>(w.size()); ++k) {
      const float scale = s[k] == 0.0f ? 1.0f : std::max(s[k], 0.01f);
      const auto noise = static_cast<float>(0.05 * replay.normal());
      EXPECT_NEAR(after[k] - before[k], noise / scale, 1e-6f + 1e-5f * std::abs(noise / scale));
      total += std::abs(after[k] - before[k]);
      ++weights;
    }
  }
  EXPECT_NEAR(change, total / weights, 1e-6);
  // Biases and layer-norm parameters untouched.
  int untouched = 0;
  for (std::size_t k = 0; k < before.size(); ++k) untouched += before[k] == after[k] ? 1 : 0;
  EXPECT_EQ(untouched, static_cast<int>(before.size()) - weights);
}

TEST(PderlTest, DistillationTargetIsTheParentTheCriticValuesHigherStateByState) {
  Mlp first = affine(0.0f, 0.25f);     // acts 0.25 everywhere
  Mlp second = affine(1.0f, 0.0f);     // acts s
  Mlp critic = action_value_critic();  // prefers the larger action
  Matrix states(1, 5);
  states << -1.0f, 0.0f, 0.25f, 0.5f, 1.0f;
  Matrix targets;
  const long from_first = pderl::distillation_targets(first, second, critic, states, targets);
  const std::vector<float> expected{0.25f, 0.25f, 0.25f, 0.5f, 1.0f};  // a tie goes to the second
  for (int b = 0; b < 5; ++b) EXPECT_FLOAT_EQ(targets(0, b), expected[b]) << "state " << b;
  EXPECT_EQ(from_first, 2);
}

TEST(PderlTest, DistillationTeachesTheChildThePreferredActions) {
  Mlp first = affine(0.0f, 0.5f, OutputActivation::tanh);
  Mlp second = affine(1.0f, 0.0f, OutputActivation::tanh);
  Mlp critic = action_value_critic();
  GeneticMemory memory(200, 1);
  Rng fill(8);
  for (int k = 0; k < 200; ++k) {
    const float s[1] = {static_cast<float>(fill.uniform(-2, 2))};
    memory.add(s);
  }
  Mlp child(MlpSpec{{1, 16, 1}, Activation::tanh, OutputActivation::tanh});
  Rng init(9);
  child.init(init);
  // The target max(tanh 0.5, tanh s): the child's error there before and after.
  auto error = [&](Mlp& net) {
    double sum = 0;
    for (int k = 0; k <= 40; ++k) {
      const float s[1] = {-2.0f + 0.1f * static_cast<float>(k)};
      float y[1];
      net.forward(s, y);
      sum += std::pow(y[0] - std::max(std::tanh(0.5f), std::tanh(s[0])), 2);
    }
    return sum / 41;
  };
  const double before = error(child);
  PderlConfig config;
  config.distillation_epochs = 200;
  config.distillation_batch = 32;
  Rng rng(10);
  const double mse = pderl::distill(child, first, second, critic, memory, config, rng);
  EXPECT_LT(error(child), 0.1 * before);
  EXPECT_LT(mse, 0.01);
}

TEST(PderlTest, ChildMemoryIsHalfOfEachParentsLatestShuffled) {
  GeneticMemory a(8, 1), b(8, 1), child(8, 1);
  for (int k = 0; k < 8; ++k) {
    const float x[1] = {static_cast<float>(k)}, y[1] = {static_cast<float>(100 + k)};
    a.add(x);
    b.add(y);
  }
  Rng rng(11);
  pderl::child_memory(a, b, rng, child);
  std::multiset<float> got;
  for (std::size_t i = 0; i < child.size(); ++i) got.insert(child.at(i)[0]);
  EXPECT_EQ(got, (std::multiset<float>{4, 5, 6, 7, 104, 105, 106, 107}));
}

TEST(PderlTest, PairsAreOrderedByTheirFitnessSumFitterFirst) {
  std::vector<double> fitness(6, 0.0);
  fitness[0] = 1;
  fitness[3] = 5;
  fitness[5] = 2;
  const std::vector<int> genomes{3, 0, 5};
  const auto pairs = pderl::fitness_pairs(genomes, fitness);
  const std::vector<std::pair<int, int>> expected{{3, 5}, {3, 0}, {5, 0}};
  EXPECT_EQ(pairs, expected);
  // Equal sums keep their order; equal fitness keeps the earlier genome first.
  fitness.assign(6, 1.0);
  const auto tied = pderl::fitness_pairs(std::vector<int>{4, 2, 1}, fitness);
  EXPECT_EQ(tied, (std::vector<std::pair<int, int>>{{4, 2}, {4, 1}, {2, 1}}));
}

// A population of `n` one-layer actors acting i/10 for slot i, fitness as given, memories of
// their slot's index.
struct Hand {
  std::vector<Individual> population;
  std::vector<GeneticMemory> memories;
};

Hand hand_population(const std::vector<double>& fitness) {
  Hand h;
  for (std::size_t i = 0; i < fitness.size(); ++i) {
    Individual x{affine(0.0f, static_cast<float>(i) / 10.0f, OutputActivation::tanh)};
    x.fitness = fitness[i];
    x.evaluated = true;
    h.population.push_back(std::move(x));
    GeneticMemory m(10, 1);
    for (int k = 0; k < 10; ++k) {
      const float s[1] = {static_cast<float>(i)};
      m.add(s);
    }
    h.memories.push_back(std::move(m));
  }
  return h;
}

TEST(PderlTest, EpochCopiesElitesAndWritesEachUnselectedSlotAChildOfTheRankedPairs) {
  const std::vector<double> fitness{5, 9, 1, 7, 3, 8, 0, 6, 2, 4};
  PderlConfig c;
  c.population.elite_fraction = 0.2;
  c.mutation_prob = 0.0;
  c.distillation_epochs = 0;  // a child is then its second parent's copy
  Mlp critic = action_value_critic();
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    Hand h = hand_population(fitness);
    std::vector<float> bias_of;
    for (Individual& x : h.population) bias_of.push_back(x.actor.layer(0).bias(0));
    Rng rng(seed);
    const pderl::Generation g = pderl::epoch(h.population, h.memories, critic, c, rng);
    ASSERT_EQ(g.elites, (std::vector<int>{1, 5}));
    ASSERT_EQ(g.elite_copies.size(), 2u);
    for (std::size_t e = 0; e < 2; ++e) {
      const int slot = g.elite_copies[e];
      EXPECT_EQ(h.population[slot].actor.layer(0).bias(0), bias_of[g.elites[e]]);
      EXPECT_EQ(h.memories[slot].at(0)[0], static_cast<float>(g.elites[e]));
      EXPECT_FALSE(std::count(g.winners.begin(), g.winners.end(), slot));
    }
    std::vector<int> genomes = g.elite_copies;
    genomes.insert(genomes.end(), g.winners.begin(), g.winners.end());
    const auto pairs = pderl::fitness_pairs(genomes, fitness);
    std::set<int> written;
    for (std::size_t k = 0; k < g.children.size(); ++k) {
      const pderl::Child& child = g.children[k];
      EXPECT_EQ(std::make_pair(child.first, child.second), pairs[k % pairs.size()]);
      // The parents as the evolution left them (an elite copy holds its elite).
      EXPECT_EQ(h.population[child.slot].actor.layer(0).bias(0),
                h.population[child.second].actor.layer(0).bias(0));
      EXPECT_FALSE(h.population[child.slot].evaluated);
      // Its memory: the latest five of each parent's.
      std::multiset<float> got;
      for (std::size_t i = 0; i < h.memories[child.slot].size(); ++i)
        got.insert(h.memories[child.slot].at(i)[0]);
      const float f = h.memories[child.first].at(0)[0], s = h.memories[child.second].at(0)[0];
      EXPECT_EQ(got, (std::multiset<float>{f, f, f, f, f, s, s, s, s, s}));
      written.insert(child.slot);
    }
    // Every slot is an elite, an elite copy, a winner or a child; winners keep their slots.
    std::set<int> all(g.elites.begin(), g.elites.end());
    all.insert(g.elite_copies.begin(), g.elite_copies.end());
    all.insert(g.winners.begin(), g.winners.end());
    all.insert(written.begin(), written.end());
    EXPECT_EQ(all.size(), 10u);
    for (const int w : g.winners) {
      if (std::count(g.elite_copies.begin(), g.elite_copies.end(), w) == 0)
        EXPECT_EQ(h.population[w].actor.layer(0).bias(0), bias_of[w]);
    }
    EXPECT_TRUE(g.mutated.empty());
  }
}

TEST(PderlTest, EveryoneButTheEliteCopiesIsMutatedWithMutationProb) {
  const std::vector<double> fitness{5, 9, 1, 7, 3, 8, 0, 6, 2, 4};
  PderlConfig c;
  c.mutation_prob = 0.5;
  c.distillation_epochs = 0;
  Mlp critic = action_value_critic();
  long mutated = 0, eligible = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    Hand h = hand_population(fitness);
    Rng rng(seed);
    const pderl::Generation g = pderl::epoch(h.population, h.memories, critic, c, rng);
    for (const int i : g.mutated) {
      EXPECT_EQ(std::count(g.elite_copies.begin(), g.elite_copies.end(), i), 0);
    }
    mutated += static_cast<long>(g.mutated.size());
    eligible += 10 - static_cast<long>(g.elite_copies.size());
  }
  EXPECT_NEAR(static_cast<double>(mutated) / static_cast<double>(eligible), 0.5, 0.05);
}

PderlConfig loop_config(int population_size, int sync_period) {
  PderlConfig c;
  c.population.population_size = population_size;
  c.population.elite_fraction = 0.1;
  c.sync_period = sync_period;
  c.memory_size = 100;
  c.distillation_epochs = 1;
  return c;
}

std::unique_ptr<Ddpg> small_ddpg(int learning_starts, std::uint64_t seed) {
  DdpgConfig ddpg;
  ddpg.base.actor_hidden = ddpg.base.critic_hidden = {8};
  ddpg.base.batch_size = 8;
  ddpg.base.learning_starts = learning_starts;
  return std::make_unique<Ddpg>(1, 1, ddpg, Rng(seed));
}

TEST(PderlLoopTest, EveryEvaluationFillsItsOwnMemoryAndR) {
  ActionRewardEnv env;
  PderlAlgorithm pderl(small_ddpg(1'000'000, 1), env, loop_config(4, 1000), Rng(2));
  EXPECT_EQ(pderl.iterate(), 4 * 10 + 10);
  EXPECT_EQ(pderl.rl_memory().size(), 10u);
  // After the evolution, elites' copies and children hold their parents' states; every memory
  // holds states of this generation's ten-step episodes.
  for (int i = 0; i < 4; ++i) EXPECT_GE(pderl.memory(i).size(), 10u) << "slot " << i;
  EXPECT_EQ(pderl.replay().size(), 50u);
  pderl.iterate();
  EXPECT_EQ(pderl.rl_memory().size(), 20u);
  EXPECT_EQ(pderl.step_account().pop_steps, 80);
  EXPECT_EQ(pderl.step_account().rl_steps, 20);
}

TEST(PderlLoopTest, RlActorAndItsMemoryReplaceThePreEvolutionWorstEverySyncPeriod) {
  ActionRewardEnv env;
  PderlAlgorithm pderl(small_ddpg(1'000'000, 3), env, loop_config(5, 2), Rng(4));
  auto rl_slots = [&] {
    std::vector<int> slots;
    for (int i = 0; i < 5; ++i) {
      if (params(pderl.population()[i].actor) == params(pderl.learner().actor()))
        slots.push_back(i);
    }
    return slots;
  };
  pderl.iterate();
  EXPECT_TRUE(rl_slots().empty());
  // The worst before the evolution: the lowest constant action (fitness 10·a), first on ties.
  std::vector<double> action;
  for (const Individual& x : pderl.population()) {
    Mlp actor = x.actor;
    const float s[1] = {0.0f};
    float a[1];
    actor.forward(s, a);
    action.push_back(a[0]);
  }
  int worst = static_cast<int>(std::min_element(action.begin(), action.end()) - action.begin());
  pderl.iterate();
  if (worst == pderl.last_generation().elite_copies.front()) worst = (worst + 1) % 5;
  EXPECT_EQ(rl_slots(), std::vector<int>{worst});
  EXPECT_EQ(pderl.memory(worst).size(), pderl.rl_memory().size());
}

TEST(PderlLoopTest, ResultsDoNotDependOnTheThreadCount) {
  auto run = [](int threads) {
    set_threads(threads);
    ActionRewardEnv env;
    PderlConfig c = loop_config(6, 2);
    PderlAlgorithm pderl(small_ddpg(20, 5), env, c, Rng(6),
                         [] { return std::make_unique<ActionRewardEnv>(); });
    for (int g = 0; g < 4; ++g) pderl.iterate();
    std::vector<float> all;
    for (const Individual& x : pderl.population()) {
      const std::vector<float> p = params(x.actor);
      all.insert(all.end(), p.begin(), p.end());
    }
    set_threads(1);
    return all;
  };
  EXPECT_EQ(run(1), run(2));
}

}  // namespace
}  // namespace aerl
