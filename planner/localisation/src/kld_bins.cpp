#include "socnav/planner/kld_bins.hpp"

#include <algorithm>
#include <cmath>

namespace socnav::planner {

double kld_sample_bound(std::uint32_t bins, double epsilon, double z) {
  if (bins < 2) return 1.0;
  const double k = bins - 1.0;
  const double a = 2.0 / (9.0 * k);
  const double c = 1.0 - a + std::sqrt(a) * z;
  return k / (2.0 * epsilon) * c * c * c;
}

void KldBins::clear() {
  std::fill(keys_.begin(), keys_.end(), kEmpty);
  occupied_ = 0;
}

bool KldBins::insert(double x_m, double y_m, double yaw_rad, double xy_m, double angle_rad) {
  // 21 bits a coordinate: a million bins of any side, enough for any map this firmware loads.
  const auto bin = [](double v, double side) {
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / side)) & 0x1FFFFF);
  };
  const std::uint64_t key =
      bin(x_m, xy_m) | bin(y_m, xy_m) << 21 | bin(yaw_rad + 4.0, angle_rad) << 42;
  // Fibonacci hashing spreads neighbouring bins over the slots.
  std::uint32_t slot = static_cast<std::uint32_t>((key * 0x9E3779B97F4A7C15ull) >> 50);
  for (std::uint32_t probe = 0; probe < kSlots; ++probe, slot = (slot + 1) & (kSlots - 1)) {
    if (keys_[slot] == key) return false;
    if (keys_[slot] == kEmpty) {
      if (2 * (occupied_ + 1) > kSlots) return false;  // keep the probes short
      keys_[slot] = key;
      ++occupied_;
      return true;
    }
  }
  return false;
}

}  // namespace socnav::planner
