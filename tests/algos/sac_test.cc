// The SAC learner: its deterministic policy, exploration, temperature, resume and config checks.

#include "algos/sac.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace aerl {
namespace {

ReplayBuffer random_buffer(int obs_dim, int act_dim, std::uint64_t seed) {
  ReplayBuffer buffer(256, obs_dim, act_dim);
  Rng rng(seed);
  std::vector<float> s(obs_dim), a(act_dim), s2(obs_dim);
  for (int i = 0; i < 256; ++i) {
    for (auto* v : {&s, &a, &s2})
      for (float& x : *v) x = static_cast<float>(rng.uniform(-1, 1));
    buffer.add(s, a, s[0] - a[0], s2, i % 9 == 0);
  }
  return buffer;
}

SacConfig small_config() {
  SacConfig c;
  c.base.actor_hidden = c.base.critic_hidden = {32, 32};
  c.base.batch_size = 64;
  return c;
}

TEST(SacTest, PolicyIsTheTanhOfTheMeanAndExplorationStaysInTheBox) {
  Sac sac(3, 2, small_config(), Rng(1));
  const ReplayBuffer buffer = random_buffer(3, 2, 2);
  for (int k = 0; k < 3; ++k) sac.update(buffer);
  const std::vector<float> obs{0.2f, -0.4f, 0.9f};
  std::vector<float> out(4), mean(2), from_policy(2), explored(2);
  sac.actor().forward(obs, out);
  sac.act(obs, mean);
  Mlp policy = sac.policy();
  policy.forward(obs, from_policy);
  for (int i = 0; i < 2; ++i) {
    EXPECT_FLOAT_EQ(mean[i], std::tanh(out[i]));
    EXPECT_NEAR(from_policy[i], mean[i], 1e-6);
  }
  double spread = 0;
  for (int k = 0; k < 100; ++k) {
    sac.explore(obs, explored);
    for (int i = 0; i < 2; ++i) {
      EXPECT_GE(explored[i], -1.0f);
      EXPECT_LE(explored[i], 1.0f);
      spread += std::abs(explored[i] - mean[i]);
    }
  }
  EXPECT_GT(spread, 1.0);  // σ(s) is far from 0 at the start
}

TEST(SacTest, TemperatureFallsWhileTheEntropyIsAboveTheTarget) {
  // At the start σ ≈ 1 per dimension: the entropy is far above the target −dim(A), so the
  // gradient of −log α·(log π + H̄) is positive and log α falls by about the learning rate.
  SacConfig c = small_config();
  Sac sac(3, 2, c, Rng(3));
  sac.update(random_buffer(3, 2, 4));
  EXPECT_NEAR(sac.log_alpha(), -c.alpha_lr, 1e-6);
  EXPECT_EQ(sac.log_columns(), std::vector<std::string>{"alpha"});
  EXPECT_FLOAT_EQ(static_cast<float>(sac.log_values()[0]), std::exp(sac.log_alpha()));
}

TEST(SacTest, SavedLearnerGoesOnAsTheOriginal) {
  const ReplayBuffer buffer = random_buffer(3, 2, 5);
  Sac a(3, 2, small_config(), Rng(6)), b(3, 2, small_config(), Rng(7));
  for (int k = 0; k < 2; ++k) a.update(buffer);
  StateWriter out;
  a.save(out);
  StateReader in(out.bytes());
  b.load(in);
  for (int k = 0; k < 2; ++k) {
    a.update(buffer);
    b.update(buffer);
  }
  const auto same = [](const Mlp& x, const Mlp& y) {
    return std::equal(x.parameters().begin(), x.parameters().end(), y.parameters().begin());
  };
  EXPECT_TRUE(same(a.actor(), b.actor()));
  EXPECT_TRUE(same(a.critic(1), b.critic(1)));
  EXPECT_TRUE(same(a.target_critic(0), b.target_critic(0)));
  EXPECT_TRUE(same(a.policy(), b.policy()));
  EXPECT_EQ(a.log_alpha(), b.log_alpha());
  EXPECT_FALSE(a.has_target_actor());
}

TEST(SacTest, RefusesBadSettings) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (auto [field, value] : {std::pair{"initial_alpha", 0.0},
                              {"alpha_lr", -1.0},
                              {"target_entropy_per_action", nan},
                              {"initial_alpha", nan}}) {
    SacConfig c;
    ConfigFields fields = c.fields();
    apply_override(fields,
                   std::string(field) + "=" + (std::isnan(value) ? ".nan" : std::to_string(value)));
    try {
      c.validate();
      ADD_FAILURE() << field << " = " << value << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace aerl
