#pragma once
// A fixed-size log-linear histogram of durations in microseconds (the layout of HdrHistogram at
// five significant bits): exact below 64 us, then 32 buckets per power of two, so a percentile
// read from it is within 1/32 (about 3 %) of the true value. No samples are stored.
#include <array>
#include <cstdint>

namespace socnav::firmware {

class LatencyHistogram {
 public:
  static constexpr std::uint32_t kSubBucketBits = 5;
  static constexpr std::uint32_t kSubBuckets = 1u << kSubBucketBits;  // per power of two
  static constexpr std::uint32_t kLinearLimitUs = 2 * kSubBuckets;    // exact below this
  static constexpr std::uint32_t kMaxExponent = 32;
  static constexpr std::uint32_t kBucketCount =
      kLinearLimitUs + (kMaxExponent - kSubBucketBits - 1) * kSubBuckets;

  void record(std::uint64_t value_us);
  void clear();
  std::uint64_t count() const { return count_; }
  // The smallest bucket upper bound below which `fraction` (0..1) of the samples lie; 0 if empty.
  std::uint64_t percentile_us(double fraction) const;

  static std::uint32_t bucket_of(std::uint64_t value_us);
  // Largest value that falls in `bucket`.
  static std::uint64_t bucket_upper_us(std::uint32_t bucket);

 private:
  std::array<std::uint32_t, kBucketCount> buckets_{};
  std::uint64_t count_ = 0;
};

}  // namespace socnav::firmware
