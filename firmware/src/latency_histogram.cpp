#include "socnav/firmware/latency_histogram.hpp"

#include <bit>
#include <cmath>

namespace socnav::firmware {

std::uint32_t LatencyHistogram::bucket_of(std::uint64_t value_us) {
  if (value_us < kLinearLimitUs) return static_cast<std::uint32_t>(value_us);
  const auto exponent = static_cast<std::uint32_t>(std::bit_width(value_us) - 1);  // >= 6
  if (exponent >= kMaxExponent) return kBucketCount - 1;
  const auto sub =
      static_cast<std::uint32_t>(value_us >> (exponent - kSubBucketBits)) - kSubBuckets;
  return kLinearLimitUs + (exponent - kSubBucketBits - 1) * kSubBuckets + sub;
}

std::uint64_t LatencyHistogram::bucket_upper_us(std::uint32_t bucket) {
  if (bucket < kLinearLimitUs) return bucket;
  const std::uint32_t exponent = kSubBucketBits + 1 + (bucket - kLinearLimitUs) / kSubBuckets;
  const std::uint32_t sub = (bucket - kLinearLimitUs) % kSubBuckets;
  const std::uint32_t shift = exponent - kSubBucketBits;
  const std::uint64_t lower = std::uint64_t{kSubBuckets + sub} << shift;
  return lower + (std::uint64_t{1} << shift) - 1;
}

void LatencyHistogram::record(std::uint64_t value_us) {
  ++buckets_[bucket_of(value_us)];
  ++count_;
}

void LatencyHistogram::clear() {
  buckets_.fill(0);
  count_ = 0;
}

std::uint64_t LatencyHistogram::percentile_us(double fraction) const {
  if (count_ == 0) return 0;
  auto rank = static_cast<std::uint64_t>(std::ceil(fraction * static_cast<double>(count_)));
  if (rank < 1) rank = 1;
  std::uint64_t seen = 0;
  for (std::uint32_t b = 0; b < kBucketCount; ++b) {
    seen += buckets_[b];
    if (seen >= rank) return bucket_upper_us(b);
  }
  return bucket_upper_us(kBucketCount - 1);
}

}  // namespace socnav::firmware
