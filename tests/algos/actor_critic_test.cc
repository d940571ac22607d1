// DDPG and TD3 learners: updates, targets, noise.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "algos/ddpg.h"
#include "algos/td3.h"

namespace aerl {
namespace {

// A buffer of 64 transitions with rewards r = s0 − a0 and random states.
ReplayBuffer toy_buffer(int obs_dim, int act_dim) {
  ReplayBuffer buffer(64, obs_dim, act_dim);
  Rng rng(11);
  std::vector<float> s(obs_dim), a(act_dim), s2(obs_dim);
  for (int i = 0; i < 64; ++i) {
    for (float& v : s) v = static_cast<float>(rng.uniform(-1, 1));
    for (float& v : a) v = static_cast<float>(rng.uniform(-1, 1));
    for (float& v : s2) v = static_cast<float>(rng.uniform(-1, 1));
    buffer.add(s, a, s[0] - a[0], s2, i % 7 == 0);
  }
  return buffer;
}

// Mean squared TD error of critic `i` of `learner` on `batch` against its current targets
// r + γ·not_done·min_j Q'_j(s', π'(s')), computed on copies of its networks.
double td_error(const ActorCritic& learner, const TransitionBatch& batch, int i) {
  const int n = static_cast<int>(batch.obs.cols());
  const int obs_dim = static_cast<int>(batch.obs.rows()),
            act_dim = static_cast<int>(batch.action.rows());
  Mlp target_actor = learner.target_actor();
  Matrix input(obs_dim + act_dim, n);
  input.topRows(obs_dim) = batch.next_obs;
  input.bottomRows(act_dim) =
      target_actor.forward(ConstMatrixMap(batch.next_obs.data(), obs_dim, n));
  Eigen::RowVectorXf next_q =
      Eigen::RowVectorXf::Constant(n, std::numeric_limits<float>::infinity());
  for (int j = 0; j < learner.critic_count(); ++j) {
    Mlp target = learner.target_critic(j);
    next_q = next_q.cwiseMin(target.forward(ConstMatrixMap(input.data(), input.rows(), n)));
  }
  const Eigen::RowVectorXf y =
      batch.reward + learner.base_config().gamma * batch.not_done.cwiseProduct(next_q);
  input.topRows(obs_dim) = batch.obs;
  input.bottomRows(act_dim) = batch.action;
  Mlp critic = learner.critic(i);
  const Eigen::RowVectorXf q = critic.forward(ConstMatrixMap(input.data(), input.rows(), n));
  return (q - y).squaredNorm() / n;
}

Td3Config small_td3() {
  Td3Config c;
  c.base.actor_hidden = c.base.critic_hidden = {32, 32};
  c.base.batch_size = 64;
  c.base.buffer_size = 64;
  return c;
}

TEST(Td3Test, UpdatesLowerTheTdErrorOnAFixedBatch) {
  Td3 td3(3, 2, small_td3(), Rng(1));
  const ReplayBuffer buffer = toy_buffer(3, 2);
  TransitionBatch fixed;
  Rng rng(5);
  buffer.sample(64, rng, fixed);
  const double before = td_error(td3, fixed, 0);
  for (int i = 0; i < 200; ++i) td3.update(buffer);
  EXPECT_LT(td_error(td3, fixed, 0), 0.5 * before);
  EXPECT_LT(td_error(td3, fixed, 1), 0.5 * before);
  EXPECT_EQ(td3.updates(), 200);
}

TEST(Td3Test, TargetsMoveByTauOnlyOnDelayedSteps) {
  Td3Config config = small_td3();
  config.base.tau = 0.25f;
  Td3 td3(3, 2, config, Rng(2));
  const ReplayBuffer buffer = toy_buffer(3, 2);
  const Mlp target_before = td3.target_critic(0);
  td3.update(buffer);  // update 1: critics only, targets untouched (delay 2)
  EXPECT_TRUE(std::equal(target_before.parameters().begin(), target_before.parameters().end(),
                         td3.target_critic(0).parameters().begin()));
  const Mlp target_actor_before = td3.target_actor();
  td3.update(buffer);  // update 2: actor and targets
  const auto t = td3.target_critic(0).parameters(), c = td3.critic(0).parameters(),
             b = target_before.parameters();
  for (std::size_t i = 0; i < t.size(); ++i) ASSERT_NEAR(t[i], 0.25f * c[i] + 0.75f * b[i], 1e-6);
  const std::span<const float> ta = td3.target_actor().parameters(), a = td3.actor().parameters(),
                               ab = target_actor_before.parameters();
  for (std::size_t i = 0; i < ta.size(); ++i)
    ASSERT_NEAR(ta[i], 0.25f * a[i] + 0.75f * ab[i], 1e-6);
}

TEST(Td3Test, ExplorationNoiseIsGaussianWithItsStd) {
  Td3Config config = small_td3();
  config.exploration_noise = 0.1f;
  Td3 td3(3, 1, config, Rng(3));
  // Make π(s) = 0 exactly: zero output layer.
  Mlp::LayerView out = td3.actor().layer(td3.actor().layer_count() - 1);
  out.weight.setZero();
  out.bias.setZero();
  std::vector<float> obs{0.1f, 0.2f, 0.3f}, a(1);
  double sum = 0, sq = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    td3.explore(obs, a);
    sum += a[0];
    sq += a[0] * a[0];
  }
  EXPECT_NEAR(sum / n, 0.0, 0.005);
  EXPECT_NEAR(std::sqrt(sq / n), 0.1, 0.005);
}

TEST(DdpgTest, OrnsteinUhlenbeckNoiseIsCorrelatedAndResetsWhenConfigured) {
  DdpgConfig config;
  config.base.actor_hidden = config.base.critic_hidden = {16};
  config.ou_reset = true;
  Ddpg ddpg(2, 1, config, Rng(4));
  Mlp::LayerView out = ddpg.actor().layer(ddpg.actor().layer_count() - 1);
  out.weight.setZero();
  out.bias.setZero();
  std::vector<float> obs{0, 0}, a(1);
  // Stationary OU: var(x) = σ²/(1 − (1 − θ)²); lag-1 correlation 1 − θ.
  std::vector<double> xs;
  for (int i = 0; i < 50000; ++i) {
    ddpg.explore(obs, a);
    xs.push_back(a[0] / 0.3);
  }
  double mean = 0, var = 0, cov = 0;
  for (double x : xs) mean += x;
  mean /= xs.size();
  for (std::size_t i = 0; i < xs.size(); ++i) {
    var += (xs[i] - mean) * (xs[i] - mean);
    if (i > 0) cov += (xs[i] - mean) * (xs[i - 1] - mean);
  }
  const double theta = 0.15, sigma = 0.2;
  EXPECT_NEAR(var / xs.size(), sigma * sigma / (1 - (1 - theta) * (1 - theta)), 0.015);
  EXPECT_NEAR(cov / var, 1 - theta, 0.02);
  ddpg.start_episode();
  ddpg.explore(obs, a);
  EXPECT_LT(std::abs(a[0]), 0.3 * 0.2 * 5);  // one step from zero: |scale·σ·N(0,1)| < 5σ
}

TEST(DdpgTest, ByDefaultTheNoiseRunsOnAcrossEpisodesUnclipped) {
  DdpgConfig config;
  config.base.actor_hidden = config.base.critic_hidden = {16};
  config.ou_sigma = 2.0f;  // large enough that π(s) + noise leaves [-1, 1]
  Ddpg ddpg(2, 1, config, Rng(4)), reset(
                                       2, 1,
                                       [&] {
                                         DdpgConfig c = config;
                                         c.ou_reset = true;
                                         return c;
                                       }(),
                                       Rng(4));
  std::vector<float> obs{0, 0}, a(1), b(1);
  bool outside = false;
  for (int i = 0; i < 200; ++i) {
    ddpg.explore(obs, a);
    outside = outside || std::abs(a[0]) > 1.0f;
  }
  EXPECT_TRUE(outside) << "published ERL stores and sends the noisy action unclipped";
  for (int i = 0; i < 200; ++i) reset.explore(obs, b);
  EXPECT_EQ(a[0], b[0]) << "same draws, same state";
  ddpg.start_episode();
  reset.start_episode();
  ddpg.explore(obs, a);
  reset.explore(obs, b);
  EXPECT_NE(a[0], b[0]) << "only the configured learner restarts its noise at 0";
}

// ERL's networks (core/ddpg.py): layer norm on both actor layers, on the critic's second only.
TEST(DdpgTest, ByDefaultTheCriticNormsItsSecondHiddenLayerOnly) {
  const Ddpg ddpg(3, 2, DdpgConfig{}, Rng(1));
  EXPECT_EQ(ddpg.actor().spec().layer_norm, (std::vector<bool>{true, true}));
  EXPECT_EQ(ddpg.critic(0).spec().layer_norm, (std::vector<bool>{false, true}));
  EXPECT_EQ(ddpg.critic(0).parameter_count(),
            (5u * 400 + 400) + (400u * 300 + 300 + 2 * 300) + (300u + 1));
}

TEST(DdpgTest, UpdatesLowerTheTdErrorAndMoveTargetsByTau) {
  DdpgConfig config;
  config.base.actor_hidden = config.base.critic_hidden = {32, 32};
  config.base.batch_size = 64;
  config.base.buffer_size = 64;
  config.base.tau = 0.1f;
  // γ = 0: the targets are the rewards, so the TD error must fall whatever the actor does
  // (with bootstrapping, DDPG's actor raises the targets it chases on so small a batch).
  config.base.gamma = 0.0f;
  Ddpg ddpg(3, 2, config, Rng(6));
  const ReplayBuffer buffer = toy_buffer(3, 2);
  TransitionBatch fixed;
  Rng rng(5);
  buffer.sample(64, rng, fixed);
  const double before = td_error(ddpg, fixed, 0);
  const Mlp target_before = ddpg.target_critic(0);
  ddpg.update(buffer);
  const auto t = ddpg.target_critic(0).parameters(), c = ddpg.critic(0).parameters(),
             b = target_before.parameters();
  for (std::size_t i = 0; i < t.size(); ++i) ASSERT_NEAR(t[i], 0.1f * c[i] + 0.9f * b[i], 1e-6);
  for (int i = 0; i < 300; ++i) ddpg.update(buffer);
  EXPECT_LT(td_error(ddpg, fixed, 0), 0.5 * before);
}

TEST(ActorCriticConfigTest, ValidateNamesTheField) {
  Td3Config config;
  config.base.tau = 0.0f;
  try {
    config.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tau"), std::string::npos) << e.what();
  }
  config = {};
  config.policy_delay = 0;
  EXPECT_THROW(config.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace aerl
