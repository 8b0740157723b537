#pragma once
// KLD-sampling's bookkeeping (Fox, "Adapting the Sample Size in Particle Filters Through
// KLD-Sampling", IJRR 2003): the pose space cut into bins, the bins the samples drawn so far
// occupy, and how many samples bound the Kullback-Leibler error of a histogram over that many
// bins. A set of fixed capacity (open addressing), emptied before each resampling.
#include <array>
#include <cstdint>

namespace socnav::planner {

// Fox's bound: samples enough that, with probability 1 - delta, the KL distance between the
// sample-based histogram over `bins` occupied bins and the true posterior stays below `epsilon`
// (`z` the upper 1 - delta quantile of the standard normal). The Wilson-Hilferty approximation
// of the chi-square quantile, as the paper gives it.
double kld_sample_bound(std::uint32_t bins, double epsilon, double z);

class KldBins {
 public:
  static constexpr std::uint32_t kSlots = 1u << 14;  // more than twice the largest particle set

  void clear();
  // Marks the bin of (x, y, yaw) with sides `xy_m` and `yaw_rad`; returns whether it was new.
  // A full set counts nothing more (never reached: it holds twice the particles).
  bool insert(double x_m, double y_m, double yaw_rad, double xy_m, double angle_rad);
  std::uint32_t occupied() const { return occupied_; }

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  std::array<std::uint64_t, kSlots> keys_{};
  std::uint32_t occupied_ = 0;
};

}  // namespace socnav::planner
