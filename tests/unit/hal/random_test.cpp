#include "socnav/hal/random.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace socnav::hal {
namespace {

TEST(Random, SameSeedSameStreamOtherSeedOtherStream) {
  Random a(7), b(7), c(8);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const std::uint64_t x = a.next_u64();
    EXPECT_EQ(x, b.next_u64());
    differs = differs || x != c.next_u64();
  }
  EXPECT_TRUE(differs);
}

TEST(Random, UniformAndNormalHaveTheRightMoments) {
  Random rng(12345);
  constexpr int kN = 200000;
  double sum_u = 0, sum_n = 0, sum_n2 = 0;
  for (int i = 0; i < kN; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum_u += u;
    const double n = rng.normal();
    sum_n += n;
    sum_n2 += n * n;
  }
  // Five standard errors of each estimate.
  EXPECT_NEAR(sum_u / kN, 0.5, 5 * std::sqrt(1.0 / 12 / kN));
  EXPECT_NEAR(sum_n / kN, 0.0, 5 * std::sqrt(1.0 / kN));
  EXPECT_NEAR(sum_n2 / kN, 1.0, 5 * std::sqrt(2.0 / kN));
}

TEST(Random, BelowStaysInRangeAndCoversIt) {
  Random rng(3);
  int seen[5] = {};
  for (int i = 0; i < 5000; ++i) {
    const std::uint32_t k = rng.below(5);
    ASSERT_LT(k, 5u);
    ++seen[k];
  }
  for (int count : seen) EXPECT_GT(count, 800);
}

}  // namespace
}  // namespace socnav::hal
