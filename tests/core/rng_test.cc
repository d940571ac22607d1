#include "core/rng.h"

#include <gtest/gtest.h>

#include <cmath>

namespace aerl {
namespace {

TEST(RngTest, SameSeedAndStreamGiveTheSameNumbers) {
  Rng a(42, 7), b(42, 7);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.next_u64(), b.next_u64());
}

TEST(RngTest, StreamsAndSeedsDiffer) {
  Rng a(42, 0), b(42, 1), c(43, 0);
  const auto x = a.next_u64();
  EXPECT_NE(x, b.next_u64());
  EXPECT_NE(x, c.next_u64());
}

TEST(RngTest, PinnedValuesGuardCrossPlatformDeterminism) {
  // Pinned on the first build: any change to the generator or its seeding shows up here, and
  // the same values must come out with every compiler and standard library.
  Rng rng(0, 0);
  EXPECT_EQ(rng.next_u64(), 18110106563157542208ULL);
  Rng other(12345, 3);
  EXPECT_EQ(other.uniform(), 0.5781890931517728);
}

TEST(RngTest, UniformMomentsAndRange) {
  Rng rng(1);
  double sum = 0, sq = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform(-3.0, 5.0);
    ASSERT_GE(u, -3.0);
    ASSERT_LT(u, 5.0);
    sum += u;
    sq += u * u;
  }
  const double mean = sum / n, var = sq / n - mean * mean;
  EXPECT_NEAR(mean, 1.0, 0.03);
  EXPECT_NEAR(var, 64.0 / 12.0, 0.05);
}

TEST(RngTest, NormalMoments) {
  Rng rng(2);
  double sum = 0, sq = 0, fourth = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal();
    sum += x;
    sq += x * x;
    fourth += x * x * x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sq / n, 1.0, 0.01);
  EXPECT_NEAR(fourth / n, 3.0, 0.06);
}

}  // namespace
}  // namespace aerl
