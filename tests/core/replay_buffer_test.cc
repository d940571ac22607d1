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

TEST(ReplayBufferTest, SegmentsSavedAsTheyCameRestoreTheRingSlotForSlot) {
  // Capacity 4, ten transitions in three segments: the ring wrapped twice, [6, 10) held.
  ReplayBuffer b(4, 2, 1);
  std::vector<std::string> segments;
  const std::pair<std::uint64_t, std::uint64_t> ranges[] = {{0, 3}, {3, 7}, {7, 10}};
  for (const auto& [first, last] : ranges) {
    for (std::uint64_t n = first; n < last; ++n) add(b, static_cast<float>(n));
    StateWriter out;
    b.save(out, std::max<std::uint64_t>(first, b.added() - b.size()), last);
    segments.push_back(out.bytes());
  }
  ReplayBuffer r(4, 2, 1);
  r.restore(b.added());
  EXPECT_EQ(r.size(), 4u);
  // Segment 1 was saved from 3 (its transitions 3…6, of which 6 is still held), segment 2 whole.
  StateReader first(segments[1]), second(segments[2]);
  r.load(first, 3, 7);
  r.load(second, 7, 10);
  Rng r1(5), r2(5);
  TransitionBatch x, y;
  b.sample(64, r1, x);
  r.sample(64, r2, y);
  EXPECT_EQ(x.reward, y.reward);
  EXPECT_EQ(x.obs, y.obs);
  EXPECT_EQ(std::set<float>(y.reward.data(), y.reward.data() + 64), (std::set<float>{6, 7, 8, 9}));
  // Adding goes on in the same slots.
  add(b, 10.0f);
  add(r, 10.0f);
  b.sample(64, r1, x);
  r.sample(64, r2, y);
  EXPECT_EQ(x.reward, y.reward);
  EXPECT_EQ(r.added(), 11u);
}

TEST(ReplayBufferTest, SavingTransitionsNoLongerHeldIsAnError) {
  ReplayBuffer b(2, 2, 1);
  for (int i = 0; i < 5; ++i) add(b, static_cast<float>(i));
  StateWriter out;
  EXPECT_THROW(b.save(out, 0, 5), std::logic_error);
  StateReader truncated(std::string_view("\x01\x02", 2));
  EXPECT_THROW(b.load(truncated, 3, 5), std::runtime_error);
}

}  // namespace
}  // namespace aerl
