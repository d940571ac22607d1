// ERL's operators (published SSNE) on hand-built populations, and its generation loop.

#include "algos/erl.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>
#include <vector>

#include "algos/ddpg.h"
#include "tests/algos/action_reward_env.h"

namespace aerl {
namespace {

using testing::ActionRewardEnv;

// A learner whose actor always outputs 0.5 (zero output weights: no individual looks like it);
// updates are counted and change nothing.
class ConstantLearner final : public ActorCritic {
 public:
  explicit ConstantLearner(int learning_starts)
      : ActorCritic(1, 1, config(learning_starts), 1, Rng(0)), config_(config(learning_starts)) {
    auto out = actor().layer(actor().layer_count() - 1);
    out.weight.setZero();
    out.bias.setConstant(std::atanh(0.5f));
  }
  static ActorCriticConfig config(int learning_starts) {
    ActorCriticConfig c;
    c.actor_hidden = c.critic_hidden = {4};
    c.actor_activation = Activation::tanh;
    c.buffer_size = 100'000;
    c.batch_size = 1;
    c.learning_starts = learning_starts;
    return c;
  }
  void explore(std::span<const float> obs, std::span<float> action) override { act(obs, action); }
  [[nodiscard]] const ActorCriticConfig& base_config() const override { return config_; }

 private:
  void improve(const TransitionBatch&) override {}

  ActorCriticConfig config_;
};

std::vector<float> params(const Mlp& net) {
  return {net.parameters().begin(), net.parameters().end()};
}

// --- Hand-built populations whose every parameter names its origin -------------------------

const MlpSpec kSpec{{2, 16, 16, 1}, Activation::tanh, OutputActivation::tanh, {true, true}};

// Parameter k of individual `id` is 1000·(id + 1) + k (exact in float for these sizes).
float signature(int id, std::size_t k) {
  return static_cast<float>(1000 * (id + 1) + static_cast<int>(k));
}

// The individual whose original parameter k is `v`, or −1 when none is.
int origin(float v, std::size_t k) {
  const float id = (v - static_cast<float>(k)) / 1000.0f - 1.0f;
  const int i = static_cast<int>(std::lround(id));
  return i >= 0 && signature(i, k) == v ? i : -1;
}

std::vector<Individual> signed_population(const std::vector<double>& fitness) {
  std::vector<Individual> population;
  for (std::size_t i = 0; i < fitness.size(); ++i) {
    Individual x{Mlp(kSpec)};
    auto p = x.actor.parameters();
    for (std::size_t k = 0; k < p.size(); ++k) p[k] = signature(static_cast<int>(i), k);
    x.fitness = fitness[i];
    x.evaluated = true;
    population.push_back(std::move(x));
  }
  return population;
}

// The origins of every parameter of `net` (−1 for a value no individual had there).
std::set<int> origins(const Mlp& net) {
  std::set<int> found;
  const auto p = net.parameters();
  for (std::size_t k = 0; k < p.size(); ++k) found.insert(origin(p[k], k));
  return found;
}

// Whether every parameter of `net` is individual `id`'s original one.
bool is_original(const Mlp& net, int id) { return origins(net) == std::set<int>{id}; }

// Slots' fitness: slot i has kFitness[i]; ranked best first that is 1, 5, 3, 7, 0, 9, 4, 8, 2, 6.
const std::vector<double> kFitness{5, 9, 1, 7, 3, 8, 0, 6, 2, 4};
const std::vector<int> kRanked{1, 5, 3, 7, 0, 9, 4, 8, 2, 6};

ErlConfig ssne_config(double elite_fraction, double crossover_prob, double mutation_prob) {
  ErlConfig c;
  c.population.population_size = 10;
  c.population.elite_fraction = elite_fraction;
  c.crossover_prob = crossover_prob;
  c.mutation_prob = mutation_prob;
  return c;
}

// The pair that last wrote each child slot (a repeated unselected slot is written twice).
std::map<int, ssne::Child> final_children(const ssne::Generation& g) {
  std::map<int, ssne::Child> last;
  for (const ssne::Child& c : g.children) last[c.elite_slot] = last[c.winner_slot] = c;
  return last;
}

bool contains(const std::vector<int>& v, int x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

// --- Ranking, elites, tournaments ----------------------------------------------------------

TEST(SsneTest, RankIsBestFirstAndTiesPutTheHigherSlotFirst) {
  EXPECT_EQ(ssne::rank(std::vector<double>{1, 3, 3, 0, 3}), (std::vector<int>{4, 2, 1, 0, 3}));
  EXPECT_EQ(ssne::rank(kFitness), kRanked);
}

TEST(SsneTest, EliteCountTruncatesAndIsAtLeastOne) {
  auto count = [](int n, double fraction) {
    return ssne::elite_count(PopulationConfig{n, fraction});
  };
  EXPECT_EQ(count(10, 0.1), 1);
  EXPECT_EQ(count(10, 0.2), 2);
  EXPECT_EQ(count(10, 0.3), 3);
  EXPECT_EQ(count(10, 0.25), 2);  // int(2.5), where rounding would give 3
  EXPECT_EQ(count(10, 0.05), 1);
}

TEST(SsneTest, TournamentWinnersAreDistinctAscendingAndEven) {
  Rng rng(1);
  int repeated = 0;
  for (int t = 0; t < 2000; ++t) {
    const std::vector<int> w = ssne::tournament_winners(kRanked, 9, 3, rng);
    ASSERT_EQ(w.size() % 2, 0u);
    // Distinct and ascending, but for one repeat of an earlier winner appended at the end.
    std::vector<int> head = w;
    if (std::set<int>(w.begin(), w.end()).size() != w.size()) {
      ++repeated;
      head.pop_back();
      EXPECT_TRUE(contains(head, w.back()));
    }
    EXPECT_TRUE(std::is_sorted(head.begin(), head.end()));
    EXPECT_EQ(std::set<int>(head.begin(), head.end()).size(), head.size());
  }
  EXPECT_GT(repeated, 500);  // odd distinct counts are common
  EXPECT_LT(repeated, 1500);
}

TEST(SsneTest, TournamentWinsWithTheBestOfItsDraws) {
  // One tournament of three draws from ten: rank r wins with ((10 − r)³ − (9 − r)³)/1000; the
  // single winner is then repeated to make the count even.
  Rng rng(2);
  std::vector<int> wins(10, 0);
  const int trials = 40'000;
  for (int t = 0; t < trials; ++t) {
    const std::vector<int> w = ssne::tournament_winners(kRanked, 1, 3, rng);
    ASSERT_EQ(w.size(), 2u);
    ASSERT_EQ(w[0], w[1]);
    ++wins[std::find(kRanked.begin(), kRanked.end(), w[0]) - kRanked.begin()];
  }
  for (int r = 0; r < 10; ++r) {
    const double p = (std::pow(10 - r, 3) - std::pow(9 - r, 3)) / 1000.0;
    EXPECT_NEAR(wins[r] / static_cast<double>(trials), p, 0.01) << "rank " << r;
  }
}

// --- Crossover --------------------------------------------------------------------------------

TEST(SsneTest, CrossoverCopiesWholeRowsAndSingleEntriesOneWay) {
  Rng rng(3);
  for (int t = 0; t < 200; ++t) {
    std::vector<Individual> pair = signed_population({0, 0});
    ssne::crossover(pair[0].actor, pair[1].actor, rng);
    for (int l = 0; l < 3; ++l) {
      Mlp::LayerView a = pair[0].actor.layer(l), b = pair[1].actor.layer(l);
      std::vector<Individual> old = signed_population({0, 0});
      Mlp::LayerView oa = old[0].actor.layer(l), ob = old[1].actor.layer(l);
      for (Eigen::Index r = 0; r < a.weight.rows(); ++r) {
        // A row moves whole, and is copied, never exchanged: (a, b), (a, a) or (b, b).
        const bool a_own = a.weight.row(r) == oa.weight.row(r),
                   a_other = a.weight.row(r) == ob.weight.row(r);
        const bool b_own = b.weight.row(r) == ob.weight.row(r),
                   b_other = b.weight.row(r) == oa.weight.row(r);
        EXPECT_TRUE((a_own && b_own) || (a_own && b_other) || (a_other && b_own))
            << "layer " << l << " row " << r;
      }
      auto check_vector = [&](const auto& x, const auto& y, const auto& ox, const auto& oy,
                              const char* what) {
        for (Eigen::Index i = 0; i < x.size(); ++i) {
          const bool ok = (x[i] == ox[i] && y[i] == oy[i]) || (x[i] == ox[i] && y[i] == ox[i]) ||
                          (x[i] == oy[i] && y[i] == oy[i]);
          EXPECT_TRUE(ok) << what << " of layer " << l << " entry " << i;
        }
      };
      check_vector(a.bias, b.bias, oa.bias, ob.bias, "bias");
      check_vector(a.gain, b.gain, oa.gain, ob.gain, "gain");
      check_vector(a.shift, b.shift, oa.shift, ob.shift, "shift");
    }
  }
}

// P(a given entry was hit) when the number of copies is uniform in [0, max) over `size` entries.
double hit_probability(int size, int max) {
  double sum = 0.0;
  for (int k = 0; k < max; ++k) sum += 1.0 - std::pow(1.0 - 1.0 / size, k);
  return sum / max;
}

TEST(SsneTest, CrossoverCountsRowsUpToTwiceTheRowsAndVectorEntriesUpToTheirSize) {
  // A's entry ends as B's when its first copy went into A: half of P(hit). The matrix of layer 1
  // (16 rows) gets up to 31 row copies, its bias, gain and shift up to 15 entry copies each, all
  // independent of one another (with row and bias together the fractions would be equal).
  Rng rng(4);
  const int trials = 4000;
  double rows_from_b = 0, bias_from_b = 0, gain_from_b = 0, row_without_bias = 0;
  for (int t = 0; t < trials; ++t) {
    std::vector<Individual> pair = signed_population({0, 0});
    std::vector<Individual> old = signed_population({0, 0});
    ssne::crossover(pair[0].actor, pair[1].actor, rng);
    Mlp::LayerView a = pair[0].actor.layer(1), ob = old[1].actor.layer(1);
    for (Eigen::Index r = 0; r < 16; ++r) {
      const bool row = a.weight.row(r) == ob.weight.row(r);
      rows_from_b += row;
      bias_from_b += a.bias[r] == ob.bias[r];
      gain_from_b += a.gain[r] == ob.gain[r];
      row_without_bias += row && a.bias[r] != ob.bias[r];
    }
  }
  const double n = trials * 16.0;
  EXPECT_NEAR(rows_from_b / n, 0.5 * hit_probability(16, 32), 0.01);
  EXPECT_NEAR(bias_from_b / n, 0.5 * hit_probability(16, 16), 0.01);
  EXPECT_NEAR(gain_from_b / n, 0.5 * hit_probability(16, 16), 0.01);
  EXPECT_GT(row_without_bias / n, 0.1);
}

// --- Mutation ---------------------------------------------------------------------------------

TEST(SsneTest, MutationChangesOnlyWeightMatrices) {
  Rng rng(5);
  const ErlConfig c;
  long changed = 0;
  for (int t = 0; t < 300; ++t) {
    std::vector<Individual> one = signed_population({0});
    ssne::mutate(one[0].actor, c, rng);
    for (int l = 0; l < 3; ++l) {
      Mlp::LayerView v = one[0].actor.layer(l);
      std::vector<Individual> old = signed_population({0});
      Mlp::LayerView o = old[0].actor.layer(l);
      EXPECT_EQ(v.bias, o.bias);
      EXPECT_EQ(v.gain, o.gain);
      EXPECT_EQ(v.shift, o.shift);
      changed += (v.weight.array() != o.weight.array()).count();
    }
  }
  EXPECT_GT(changed, 0);
}

TEST(SsneTest, MutatedFractionFollowsThePublishedCounts) {
  // Per matrix of n entries: mutated with P(U' < 2U) = 3/4, then K ~ uniform [0, ceil(0.1·n))
  // draws with replacement, so E[changed] = 3/4 · E_K[n(1 − (1 − 1/n)^K)].
  const MlpSpec spec{{40, 50, 1}, Activation::tanh, OutputActivation::tanh};
  const ErlConfig c;
  Rng rng(6);
  const int trials = 3000;
  std::vector<double> changed(2, 0.0), untouched(2, 0.0);
  for (int t = 0; t < trials; ++t) {
    Mlp net(spec);
    Rng init(7, t);
    net.init(init);
    const std::vector<float> before = params(net);
    ssne::mutate(net, c, rng);
    Mlp old(spec);
    std::copy(before.begin(), before.end(), old.parameters().begin());
    for (int l = 0; l < 2; ++l) {
      const auto d = (net.layer(l).weight.array() != old.layer(l).weight.array()).count();
      changed[l] += static_cast<double>(d);
      untouched[l] += d == 0;
    }
  }
  for (int l = 0; l < 2; ++l) {
    const int n = l == 0 ? 2000 : 50;
    const int bound = static_cast<int>(std::ceil(0.1 * n));
    double expected = 0.0;
    for (int k = 0; k < bound; ++k) expected += n * (1.0 - std::pow(1.0 - 1.0 / n, k));
    expected *= 0.75 / bound;
    EXPECT_NEAR(changed[l] / trials, expected, 0.05 * expected) << "layer " << l;
    EXPECT_NEAR(untouched[l] / trials, 0.25 + 0.75 / bound, 0.03) << "layer " << l;
  }
}

TEST(SsneTest, MutationIsFivePercentSuperFivePercentResetElseNormal) {
  // All weights of layer 0 at w = 1e-3: a normal step (0.1·|w|·z) stays within |w|, a super step
  // (10·|w|·z) leaves it (when |z| > 0.1), a reset lands beyond 0.05 (when |N(0, 1)| > 0.05).
  const MlpSpec spec{{40, 50, 1}, Activation::tanh, OutputActivation::tanh};
  const ErlConfig c;
  Rng rng(8);
  double normal = 0, super = 0, reset = 0;
  for (int t = 0; t < 2000; ++t) {
    Mlp net(spec);
    net.layer(0).weight.setConstant(1e-3f);
    ssne::mutate(net, c, rng);
    for (const float x : net.layer(0).weight.reshaped()) {
      if (x == 1e-3f) continue;
      if (std::abs(x) > 0.05f) {
        ++reset;
      } else if (std::abs(x - 1e-3f) > 1e-3f) {
        ++super;
      } else {
        ++normal;
      }
    }
  }
  const double total = normal + super + reset;
  ASSERT_GT(total, 10'000);
  EXPECT_NEAR(reset / total, 0.05 * 0.96, 0.01);
  EXPECT_NEAR(super / total, 0.05 * 0.92 + 0.05 * 0.04, 0.01);
  EXPECT_NEAR(normal / total, 0.9, 0.015);
}

TEST(SsneTest, MutationClampsWeights) {
  const MlpSpec spec{{40, 50, 1}, Activation::tanh, OutputActivation::tanh};
  ErlConfig c;
  c.super_mutation_prob = 1.0;
  c.reset_prob = 0.0;
  Rng rng(9);
  int at_bound = 0;
  for (int t = 0; t < 50; ++t) {
    Mlp net(spec);
    net.layer(0).weight.setConstant(9e5f);
    ssne::mutate(net, c, rng);
    for (const float x : net.layer(0).weight.reshaped()) {
      EXPECT_LE(std::abs(x), 1e6f);
      at_bound += std::abs(x) == 1e6f;
    }
  }
  EXPECT_GT(at_bound, 100);
}

// --- One SSNE generation ----------------------------------------------------------------------

// Checks a generation without mutation or winner crossover against the published epoch: the
// elites and winners keep their own slots unchanged, each elite is copied whole into an
// unselected slot, and every other unselected slot is a child of an elite copy and a winner.
// Returns the number of child slots made by a crossover (not paired with themselves).
int check_generation(const std::vector<Individual>& population, const ssne::Generation& g,
                     int n_elites) {
  EXPECT_EQ(g.ranked, kRanked);
  EXPECT_EQ(g.elites, std::vector<int>(kRanked.begin(), kRanked.begin() + n_elites));
  std::set<int> kept(g.elites.begin(), g.elites.end());
  kept.insert(g.winners.begin(), g.winners.end());
  const std::map<int, ssne::Child> children = final_children(g);
  EXPECT_EQ(static_cast<int>(g.elite_copies.size()), n_elites);
  int crossed = 0;
  for (int s = 0; s < 10; ++s) {
    const std::set<int> from = origins(population[s].actor);
    EXPECT_FALSE(from.contains(-1)) << "slot " << s << " has a value no parent had";
    const auto copy = std::find(g.elite_copies.begin(), g.elite_copies.end(), s);
    if (copy != g.elite_copies.end()) {
      // An elite's copy, whole (the first elite's own; later ones any elite's, see epoch()).
      const int k = static_cast<int>(copy - g.elite_copies.begin());
      EXPECT_EQ(from.size(), 1u) << "slot " << s;
      EXPECT_TRUE(contains(g.elites, *from.begin())) << "slot " << s;
      if (k == 0) {
        EXPECT_TRUE(is_original(population[s].actor, g.elites[0])) << "slot " << s;
      }
      EXPECT_TRUE(population[s].evaluated);
      EXPECT_EQ(population[s].fitness, kFitness[*from.begin()]);
    } else if (children.contains(s)) {
      const ssne::Child& c = children.at(s);
      EXPECT_FALSE(kept.contains(s)) << "a child in a kept slot " << s;
      // Its elite parent is an elite copy, whole: the child's rows come from that elite and the
      // winner.
      const int elite = *origins(population[c.elite_parent].actor).begin();
      EXPECT_TRUE(contains(g.elite_copies, c.elite_parent));
      EXPECT_TRUE(contains(g.winners, c.winner_parent));
      if (c.elite_slot == c.winner_slot) {
        EXPECT_TRUE(is_original(population[s].actor, c.winner_parent)) << "self-paired slot " << s;
      } else {
        for (const int o : from)
          EXPECT_TRUE(o == elite || o == c.winner_parent) << "slot " << s << " from " << o;
        // Two different parents, both slots still this pair's: the crossing shows in one of them.
        const int other = s == c.elite_slot ? c.winner_slot : c.elite_slot;
        const ssne::Child& partner = children.at(other);
        const bool pair_is_final =
            partner.elite_slot == c.elite_slot && partner.winner_slot == c.winner_slot;
        if (elite != c.winner_parent && pair_is_final) {
          EXPECT_TRUE(from.size() == 2 || origins(population[other].actor).size() == 2)
              << "slots " << s << ", " << other << " not crossed";
        }
      }
      EXPECT_FALSE(population[s].evaluated);
      crossed += c.elite_slot != c.winner_slot;
    } else {
      // Neither a copy nor a child: an elite or a winner, in its own slot, unchanged.
      EXPECT_TRUE(kept.contains(s)) << "slot " << s << " is neither kept, copied nor crossed";
      EXPECT_TRUE(is_original(population[s].actor, s)) << "slot " << s;
      EXPECT_TRUE(population[s].evaluated);
    }
  }
  // Every unselected slot but those given an elite's copy is a child.
  int unselected = 10 - static_cast<int>(kept.size());
  if (unselected >= n_elites) {
    EXPECT_EQ(static_cast<int>(children.size()), unselected - n_elites);
    for (const int s : g.elite_copies) EXPECT_FALSE(kept.contains(s));
  }
  return crossed;
}

TEST(SsneTest, EpochKeepsWinnersInTheirSlotsCopiesElitesAndCrossesTheRest) {
  for (const double fraction : {0.1, 0.3}) {
    const int n_elites = fraction < 0.2 ? 1 : 3;
    Rng rng(10);
    for (int t = 0; t < 300; ++t) {
      std::vector<Individual> population = signed_population(kFitness);
      const ssne::Generation g = ssne::epoch(population, ssne_config(fraction, 0.0, 0.0), rng);
      check_generation(population, g, n_elites);
      EXPECT_TRUE(g.mutated.empty());
      ASSERT_FALSE(::testing::Test::HasFailure())
          << "elite fraction " << fraction << ", trial " << t;
    }
  }
}

TEST(SsneTest, AboutFourInTenSlotsAreCrossoverChildrenAtCrossoverProbZero) {
  // Ten slots, one elite: ≈ 4.87 distinct winners, the elite's copy in one of the ≈ 5.1
  // unselected slots, the other ≈ 4.1 (made even) crossed in pairs: 3.94 children on average
  // (3.94 by simulating the published epoch). With 3 elites, 1.84. (Fewer mix two genomes: the
  // winner drawn is often the elite itself, which is nearly always a winner too.)
  for (const auto& [fraction, n_elites, expected] :
       {std::tuple{0.1, 1, 3.94}, std::tuple{0.3, 3, 1.84}}) {
    Rng rng(11);
    const int trials = 3000;
    double crossed = 0, pairs = 0, first_winner = 0, first_copy = 0;
    for (int t = 0; t < trials; ++t) {
      std::vector<Individual> population = signed_population(kFitness);
      const ssne::Generation g = ssne::epoch(population, ssne_config(fraction, 0.0, 0.0), rng);
      crossed += check_generation(population, g, n_elites);
      for (const ssne::Child& c : g.children) {
        ++pairs;
        first_winner += c.winner_parent == g.winners.front();
        first_copy += c.elite_parent == g.elite_copies.front();
      }
    }
    EXPECT_NEAR(crossed / trials, expected, 0.1) << "elite fraction " << fraction;
    // Each pair's parents are drawn uniformly from the winners and from the elite copies.
    EXPECT_LT(first_winner / pairs, 0.35) << "elite fraction " << fraction;
    EXPECT_NEAR(first_copy / pairs, 1.0 / n_elites, 0.05) << "elite fraction " << fraction;
  }
}

TEST(SsneTest, WinnerPairsAreCrossedWithCrossoverProb) {
  // At probability 0 winners stay untouched (check_generation above); at 1 each pair of winners
  // mixes within itself (a repeated winner is crossed twice, so its pairs are left out).
  Rng rng(12);
  int pairs = 0, mixed = 0;
  for (int t = 0; t < 300; ++t) {
    std::vector<Individual> population = signed_population(kFitness);
    const ssne::Generation g = ssne::epoch(population, ssne_config(0.1, 1.0, 0.0), rng);
    const bool has_repeat =
        std::set<int>(g.winners.begin(), g.winners.end()).size() != g.winners.size();
    const int repeated = has_repeat ? g.winners.back() : -1;
    for (std::size_t k = 0; k + 1 < g.winners.size(); k += 2) {
      const int i = g.winners[k], j = g.winners[k + 1];
      if (i == repeated || j == repeated) continue;
      ++pairs;
      for (const int s : {i, j}) {
        for (const int o : origins(population[s].actor))
          EXPECT_TRUE(o == i || o == j) << "winner " << s;
      }
      mixed += origins(population[i].actor).size() == 2 || origins(population[j].actor).size() == 2;
    }
  }
  ASSERT_GT(pairs, 300);
  EXPECT_GT(mixed, 0.95 * pairs);
}

TEST(SsneTest, EveryoneButTheEliteCopiesIsMutatedWithMutationProb) {
  // Mutation changes no bias, gain or shift, and no elite copy; the elite's own slot is mutated.
  const std::vector<int> matrix_sizes{32, 256, 16};
  double p_unchanged =
      1.0;  // a mutated net is unchanged when each matrix is skipped or draws K = 0
  for (const int n : matrix_sizes) p_unchanged *= 0.25 + 0.75 / std::ceil(0.1 * n);
  for (const double p : {1.0, 0.5}) {
    Rng rng(14);
    const int trials = 1000;
    double mutated = 0, eligible = 0, elite_changed = 0;
    for (int t = 0; t < trials; ++t) {
      std::vector<Individual> population = signed_population(kFitness);
      const ssne::Generation g = ssne::epoch(population, ssne_config(0.1, 0.0, p), rng);
      for (int s = 0; s < 10; ++s) {
        const bool copy = contains(g.elite_copies, s);
        if (copy) {
          EXPECT_FALSE(contains(g.mutated, s));
          EXPECT_TRUE(is_original(population[s].actor, 1));
        } else {
          ++eligible;
          mutated += contains(g.mutated, s);
        }
        // Any value no parent had is a mutation, and only in weight matrices.
        Mlp& net = population[s].actor;
        if (origins(net).contains(-1)) {
          EXPECT_TRUE(contains(g.mutated, s)) << "slot " << s;
        }
        for (int l = 0; l < 3; ++l) {
          const Mlp::LayerView v = net.layer(l);
          for (const auto* vec : {&v.bias, &v.gain, &v.shift}) {
            const auto offset = vec->data() - net.parameters().data();
            for (Eigen::Index i = 0; i < vec->size(); ++i) {
              EXPECT_NE(origin((*vec)[i], static_cast<std::size_t>(offset + i)), -1)
                  << "slot " << s;
            }
          }
        }
      }
      elite_changed += !is_original(population[1].actor, 1);
    }
    EXPECT_NEAR(mutated / eligible, p, 0.02);
    EXPECT_NEAR(elite_changed / trials, p * (1.0 - p_unchanged), 0.04) << "p " << p;
  }
}

// --- The generation loop -----------------------------------------------------------------------

// The action of `net` at the env's only observation (fitness = 10 · this).
float action_of(const Mlp& net) {
  Mlp copy = net;
  float obs = 0.0f, action = 0.0f;
  copy.forward(std::span<const float>(&obs, 1), std::span<float>(&action, 1));
  return action;
}

// The lowest slot of least fitness.
int worst_slot(const std::vector<Individual>& population) {
  int worst = 0;
  for (int i = 1; i < static_cast<int>(population.size()); ++i) {
    if (action_of(population[i].actor) < action_of(population[worst].actor)) worst = i;
  }
  return worst;
}

ErlConfig loop_config(int population_size, int sync_period) {
  ErlConfig c;
  c.population.population_size = population_size;
  c.population.elite_fraction = 0.1;
  c.sync_period = sync_period;
  return c;
}

TEST(ErlTest, PopulationIsInitialisedWithoutTheLearnersOutputScale) {
  ActionRewardEnv env;
  DdpgConfig ddpg;
  ddpg.base.actor_hidden = ddpg.base.critic_hidden = {16};
  ddpg.base.final_layer_scale = 0.1f;
  ErlAlgorithm erl(std::make_unique<Ddpg>(1, 1, ddpg, Rng(1)), env, loop_config(10, 10), Rng(2));
  const float scaled_bound = 0.1f / 4.0f;  // 0.1 / √16
  float largest = 0.0f;
  for (const Individual& x : erl.population()) {
    Mlp actor = x.actor;
    largest = std::max(largest, actor.layer(1).weight.cwiseAbs().maxCoeff());
  }
  EXPECT_GT(largest, 4 * scaled_bound);
  EXPECT_LE(largest, 0.25f);
  EXPECT_LE(erl.learner().actor().layer(1).weight.cwiseAbs().maxCoeff(), scaled_bound);
}

TEST(ErlTest, EliteCopySurvivesAndEveryExperienceIsStored) {
  ActionRewardEnv env;
  DdpgConfig ddpg;
  ddpg.base.actor_hidden = ddpg.base.critic_hidden = {16};
  ddpg.base.learning_starts = 1'000'000;
  ErlAlgorithm erl(std::make_unique<Ddpg>(1, 1, ddpg, Rng(9)), env, loop_config(5, 1000), Rng(10));
  for (int generation = 0; generation < 5; ++generation) {
    std::vector<float> action;
    std::vector<std::vector<float>> before;
    for (const Individual& x : erl.population()) {
      action.push_back(action_of(x.actor));
      before.push_back(params(x.actor));
    }
    // The best, ties to the higher slot.
    int elite = 0;
    for (int i = 1; i < 5; ++i) {
      if (action[i] >= action[elite]) elite = i;
    }
    erl.iterate();
    const ssne::Generation& g = erl.last_generation();
    ASSERT_EQ(g.elites, std::vector<int>{elite});
    ASSERT_EQ(g.elite_copies.size(), 1u);
    const Individual& copy = erl.population()[g.elite_copies[0]];
    EXPECT_EQ(params(copy.actor), before[elite]);
    EXPECT_NEAR(copy.fitness, 10.0 * action[elite], 1e-4);
    EXPECT_TRUE(copy.evaluated);
    EXPECT_EQ(params(erl.evaluation_actor()), before[elite]);
  }
  EXPECT_EQ(erl.step_account().evals_stopped, 0);
  EXPECT_EQ(erl.replay().size(),
            static_cast<std::size_t>(erl.step_account().rl_steps + erl.step_account().pop_steps));
  EXPECT_EQ(erl.learner().updates(), 0);
}

TEST(ErlTest, OneUpdatePerFrameAndFitnessAveragesItsEpisodes) {
  ActionRewardEnv env;
  ErlConfig c = loop_config(3, 1000);
  c.episodes_per_individual = 2;
  ErlAlgorithm erl(std::make_unique<ConstantLearner>(1), env, c, Rng(3));
  std::vector<float> action;
  for (const Individual& x : erl.population()) action.push_back(action_of(x.actor));
  EXPECT_EQ(erl.iterate(), 3 * 2 * 10 + 10);
  EXPECT_EQ(erl.learner().updates(), 70);
  EXPECT_EQ(erl.episodes(), 7);
  const int elite = erl.last_generation().elites[0];
  EXPECT_NEAR(erl.population()[erl.last_generation().elite_copies[0]].fitness, 10.0 * action[elite],
              1e-4);
  EXPECT_EQ(erl.iterate(), 70);
  EXPECT_EQ(erl.learner().updates(), 140);
}

// Whether some slot holds the RL actor, and which.
std::vector<int> rl_slots(ErlAlgorithm& erl) {
  std::vector<int> slots;
  const std::vector<float> rl = params(erl.learner().actor());
  for (int i = 0; i < static_cast<int>(erl.population().size()); ++i) {
    if (params(erl.population()[i].actor) == rl) slots.push_back(i);
  }
  return slots;
}

TEST(ErlTest, RlActorReplacesThePreEpochWorstEverySyncPeriodGenerations) {
  // Ten individuals, one episode each: 11 games a generation, a multiple of 10 every 10th.
  ActionRewardEnv env;
  ErlAlgorithm erl(std::make_unique<ConstantLearner>(1), env, loop_config(10, 10), Rng(4));
  for (int generation = 1; generation <= 10; ++generation) {
    const int worst = worst_slot(erl.population());
    erl.iterate();
    if (generation < 10) {
      EXPECT_TRUE(rl_slots(erl).empty()) << "generation " << generation;
    } else {
      EXPECT_EQ(rl_slots(erl), std::vector<int>{worst});
      EXPECT_FALSE(erl.population()[worst].evaluated);
    }
  }
  // Period 1: every generation, into the slot that ranked worst before the epoch.
  ErlAlgorithm every(std::make_unique<ConstantLearner>(1), env, loop_config(10, 1), Rng(5));
  for (int generation = 1; generation <= 3; ++generation) {
    const int worst = worst_slot(every.population());
    every.iterate();
    EXPECT_TRUE(contains(rl_slots(every), worst)) << "generation " << generation;
  }
}

TEST(ErlTest, SyncFollowsThePublishedGameCount) {
  // Four individuals: 5 games a generation, so a period of 10 syncs every 2nd generation.
  ActionRewardEnv env;
  ErlAlgorithm erl(std::make_unique<ConstantLearner>(1), env, loop_config(4, 10), Rng(6));
  erl.iterate();
  EXPECT_TRUE(rl_slots(erl).empty());
  const int worst = worst_slot(erl.population());
  erl.iterate();
  EXPECT_EQ(rl_slots(erl), std::vector<int>{worst});
}

TEST(ErlTest, NoSyncBeforeLearningStarts) {
  ActionRewardEnv env;
  ErlAlgorithm erl(std::make_unique<ConstantLearner>(1'000'000), env, loop_config(10, 1), Rng(7));
  for (int generation = 0; generation < 3; ++generation) erl.iterate();
  EXPECT_TRUE(rl_slots(erl).empty());
  EXPECT_EQ(erl.learner().updates(), 0);
}

}  // namespace
}  // namespace aerl
