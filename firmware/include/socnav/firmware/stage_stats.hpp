#pragma once
// Running timing statistics of one stage (PX4's perf counter): count, min, max, Welford mean and
// variance, a latency histogram for percentiles, overruns, skips, CPU time and heap allocations.
#include <cstdint>
#include <limits>

#include "socnav/firmware/latency_histogram.hpp"

namespace socnav::firmware {

class StageStats {
 public:
  void record(std::uint64_t elapsed_us, std::uint64_t cpu_us, bool overrun,
              std::uint64_t allocations);
  void record_skip() { ++skips_; }
  void clear() { *this = StageStats{}; }

  std::uint64_t count() const { return count_; }
  std::uint64_t min_us() const { return count_ ? min_us_ : 0; }
  std::uint64_t max_us() const { return max_us_; }
  double mean_us() const { return mean_us_; }
  double stddev_us() const;
  double cpu_mean_us() const { return count_ ? static_cast<double>(cpu_total_us_) / count_ : 0.0; }
  std::uint64_t total_us() const { return total_us_; }
  // Percentiles read from the histogram, never above the largest sample seen.
  std::uint64_t percentile_us(double fraction) const {
    const std::uint64_t p = histogram_.percentile_us(fraction);
    return p < max_us_ ? p : max_us_;
  }
  std::uint64_t p50_us() const { return percentile_us(0.50); }
  std::uint64_t p99_us() const { return percentile_us(0.99); }
  std::uint64_t overruns() const { return overruns_; }
  std::uint64_t skips() const { return skips_; }
  std::uint64_t allocations() const { return allocations_; }
  const LatencyHistogram& histogram() const { return histogram_; }

 private:
  LatencyHistogram histogram_;
  std::uint64_t count_ = 0;
  std::uint64_t min_us_ = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t max_us_ = 0;
  std::uint64_t total_us_ = 0;
  std::uint64_t cpu_total_us_ = 0;
  double mean_us_ = 0.0;
  double m2_us2_ = 0.0;  // Welford's sum of squared differences from the mean
  std::uint64_t overruns_ = 0;
  std::uint64_t skips_ = 0;
  std::uint64_t allocations_ = 0;
};

}  // namespace socnav::firmware
