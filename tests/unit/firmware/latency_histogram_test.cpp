#include "socnav/firmware/latency_histogram.hpp"

#include <gtest/gtest.h>

#include <cstdint>

#include "socnav/hal/random.hpp"

namespace socnav::firmware {
namespace {

TEST(LatencyHistogram, BucketsCoverEveryValueInOrder) {
  std::uint32_t previous = 0;
  for (std::uint64_t v = 0; v < 200'000; v += 7) {
    const std::uint32_t b = LatencyHistogram::bucket_of(v);
    ASSERT_GE(b, previous);
    ASSERT_LT(b, LatencyHistogram::kBucketCount);
    ASSERT_GE(LatencyHistogram::bucket_upper_us(b), v);
    if (b > 0) {
      ASSERT_LT(LatencyHistogram::bucket_upper_us(b - 1), v);
    }
    previous = b;
  }
  EXPECT_EQ(LatencyHistogram::bucket_of(~std::uint64_t{0}), LatencyHistogram::kBucketCount - 1);
}

TEST(LatencyHistogram, PercentilesAreWithinThreePercent) {
  LatencyHistogram h;
  for (std::uint64_t v = 1; v <= 10'000; ++v) h.record(v);
  EXPECT_EQ(h.count(), 10'000u);
  const double p50 = static_cast<double>(h.percentile_us(0.50));
  const double p99 = static_cast<double>(h.percentile_us(0.99));
  EXPECT_GE(p50, 5000.0);
  EXPECT_LE(p50, 5000.0 * (1 + 1.0 / 32));
  EXPECT_GE(p99, 9900.0);
  EXPECT_LE(p99, 9900.0 * (1 + 1.0 / 32));
}

TEST(LatencyHistogram, SmallValuesAreExact) {
  LatencyHistogram h;
  h.record(3);
  h.record(3);
  h.record(40);
  EXPECT_EQ(h.percentile_us(0.5), 3u);
  EXPECT_EQ(h.percentile_us(1.0), 40u);
  LatencyHistogram empty;
  EXPECT_EQ(empty.percentile_us(0.99), 0u);
}

}  // namespace
}  // namespace socnav::firmware
