#include "socnav/firmware/stage_stats.hpp"

#include <algorithm>
#include <cmath>

namespace socnav::firmware {

void StageStats::record(std::uint64_t elapsed_us, std::uint64_t cpu_us, bool overrun,
                        std::uint64_t allocations) {
  ++count_;
  min_us_ = std::min(min_us_, elapsed_us);
  max_us_ = std::max(max_us_, elapsed_us);
  total_us_ += elapsed_us;
  cpu_total_us_ += cpu_us;
  const double x = static_cast<double>(elapsed_us);
  const double delta = x - mean_us_;
  mean_us_ += delta / static_cast<double>(count_);
  m2_us2_ += delta * (x - mean_us_);
  histogram_.record(elapsed_us);
  if (overrun) ++overruns_;
  allocations_ += allocations;
}

double StageStats::stddev_us() const {
  return count_ > 1 ? std::sqrt(m2_us2_ / static_cast<double>(count_ - 1)) : 0.0;
}

}  // namespace socnav::firmware
