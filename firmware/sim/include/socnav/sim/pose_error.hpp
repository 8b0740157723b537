#pragma once
// How far a pose the robot believed lay from the truth, cycle after cycle: the mean, a high
// percentile and the largest, of the position and of the heading. Fixed-size histograms (5 mm and
// 0.05 degree bins, the last one open), so that many runs merge into one batch figure.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace socnav::firmware {

class ErrorHistogram {
 public:
  static constexpr std::size_t kBins = 1000;
  explicit constexpr ErrorHistogram(double bin = 1.0) : bin_(bin) {}

  void add(double error) {
    const double e = std::fabs(error);
    const auto k = static_cast<std::size_t>(std::min<double>(kBins - 1, std::floor(e / bin_)));
    ++counts_[k];
    ++n_;
    sum_ += e;
    max_ = std::max(max_, e);
  }
  void merge(const ErrorHistogram& o) {
    for (std::size_t k = 0; k < kBins; ++k) counts_[k] += o.counts_[k];
    n_ += o.n_;
    sum_ += o.sum_;
    max_ = std::max(max_, o.max_);
  }
  std::uint64_t count() const { return n_; }
  double mean() const { return n_ > 0 ? sum_ / static_cast<double>(n_) : kNone; }
  double max() const { return n_ > 0 ? max_ : kNone; }
  // The upper edge of the bin where the share `q` of the errors is reached (the open last bin:
  // the largest error).
  double percentile(double q) const {
    if (n_ == 0) return kNone;
    const double wanted = q * static_cast<double>(n_);
    std::uint64_t seen = 0;
    for (std::size_t k = 0; k < kBins; ++k) {
      seen += counts_[k];
      if (static_cast<double>(seen) >= wanted) {
        return k + 1 == kBins ? max_ : std::min(max_, (k + 1) * bin_);
      }
    }
    return max_;
  }

 private:
  static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  double bin_;
  std::array<std::uint32_t, kBins> counts_{};
  std::uint64_t n_ = 0;
  double sum_ = 0.0;
  double max_ = 0.0;
};

struct PoseError {
  ErrorHistogram position_m{0.005};
  ErrorHistogram heading_deg{0.05};

  void add(double dx_m, double dy_m, double dyaw_rad) {
    position_m.add(std::hypot(dx_m, dy_m));
    const double two_pi = 2.0 * 3.14159265358979323846;
    heading_deg.add(std::remainder(dyaw_rad, two_pi) * 360.0 / two_pi);
  }
  void merge(const PoseError& o) {
    position_m.merge(o.position_m);
    heading_deg.merge(o.heading_deg);
  }
};

}  // namespace socnav::firmware
