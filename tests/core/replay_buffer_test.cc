#include "core/replay_buffer.h"

#include <gtest/gtest.h>

#include <set>
#include <vector>

namespace aerl {
namespace {

void add(ReplayBuffer& b, float id, bool terminated = false) {
  const std::vector<float> obs{id, -id}, action{10 * id}, next{id + 0.5f, 0};
  b.add(obs, action, id, next, terminated);
}

TEST(ReplayBufferTest, RingOverwritesTheOldest) {
  ReplayBuffer b(3, 2, 1);
  for (int i = 1; i <= 5; ++i) add(b, static_cast<float>(i));
  EXPECT_EQ(b.size(), 3u);
  Rng rng(0);
  TransitionBatch batch;
  b.sample(300, rng, batch);
  std::set<float> seen(batch.reward.data(), batch.reward.data() + 300);
  EXPECT_EQ(seen, (std::set<float>{3, 4, 5}));
  for (int c = 0; c < 300; ++c) {
    const float id = batch.reward[c];
    EXPECT_EQ(batch.obs(0, c), id);
    EXPECT_EQ(batch.obs(1, c), -id);
    EXPECT_EQ(batch.action(0, c), 10 * id);
    EXPECT_EQ(batch.next_obs(0, c), id + 0.5f);
  }
}

TEST(ReplayBufferTest, DoneFlagIsTerminationOnly) {
  ReplayBuffer b(4, 2, 1);
  add(b, 1, /*terminated=*/true);
  add(b, 2, /*terminated=*/false);  // e.g. cut by the time limit: still bootstrapped
  Rng rng(1);
  TransitionBatch batch;
  b.sample(100, rng, batch);
  for (int c = 0; c < 100; ++c) EXPECT_EQ(batch.not_done[c], batch.reward[c] == 1 ? 0.0f : 1.0f);
}

TEST(ReplayBufferTest, AppendsAStagedEpisodeInOrder) {
  ReplayBuffer staged(10, 2, 1), main(4, 2, 1);
  add(main, 100);
  for (int i = 1; i <= 4; ++i) add(staged, static_cast<float>(i));
  main.append(staged);
  EXPECT_EQ(main.size(), 4u);  // 100 was the oldest and is overwritten
  Rng rng(2);
  TransitionBatch batch;
  main.sample(400, rng, batch);
  std::set<float> seen(batch.reward.data(), batch.reward.data() + 400);
  EXPECT_EQ(seen, (std::set<float>{1, 2, 3, 4}));
  staged.clear();
  EXPECT_EQ(staged.size(), 0u);
}

TEST(ReplayBufferTest, SamplingIsUniformAndSeeded) {
  ReplayBuffer b(10, 2, 1);
  for (int i = 0; i < 10; ++i) add(b, static_cast<float>(i));
  Rng r1(3), r2(3);
  TransitionBatch a, c;
  b.sample(20000, r1, a);
  b.sample(20000, r2, c);
  EXPECT_EQ(a.reward, c.reward);
  std::vector<int> counts(10, 0);
  for (int k = 0; k < 20000; ++k) ++counts[static_cast<int>(a.reward[k])];
  for (int n : counts) EXPECT_NEAR(n, 2000, 200);
}

TEST(ReplayBufferTest, RefusesBadShapes) {
  EXPECT_THROW(ReplayBuffer(0, 2, 1), std::invalid_argument);
  ReplayBuffer a(2, 2, 1), b(2, 3, 1);
  EXPECT_THROW(a.append(b), std::invalid_argument);
}

}  // namespace
}  // namespace aerl
