#pragma once
// An interpolating cubic spline with clamped ends (the first derivative given at both ends), in
// fixed storage. Clamped rather than natural: the path leaves the robot along its first move and
// arrives along its last, where a natural spline's zero end curvature would bend the ends.
#include <array>
#include <cstddef>
#include <span>

#include "socnav/hal/result.hpp"

namespace socnav::planner {

template <std::size_t MaxKnots>
class ClampedCubicSpline {
 public:
  // Knots t must increase strictly; y the values; slope0 / slope1 the derivatives at the ends.
  hal::Status fit(std::span<const double> t, std::span<const double> y, double slope0,
                  double slope1) {
    const std::size_t n = t.size();
    if (n < 2 || n > MaxKnots || y.size() != n) {
      return hal::Error::make(hal::ErrorCode::kCapacity, "spline: %zu knots (2 to %zu allowed)", n,
                              MaxKnots);
    }
    for (std::size_t i = 0; i + 1 < n; ++i) {
      if (!(t[i + 1] > t[i])) {
        return hal::Error::make(hal::ErrorCode::kInvalidArgument, "spline: knots must increase");
      }
    }
    n_ = n;
    for (std::size_t i = 0; i < n; ++i) {
      t_[i] = t[i];
      y_[i] = y[i];
    }
    // The moments M_i = S''(t_i) solve a tridiagonal system (Thomas algorithm).
    const auto h = [&](std::size_t i) { return t_[i + 1] - t_[i]; };
    const auto slope = [&](std::size_t i) { return (y_[i + 1] - y_[i]) / h(i); };
    // Row 0: 2 h0 M0 + h0 M1 = 6 (slope_0 - slope0).
    double diag = 2.0 * h(0);
    upper_[0] = h(0) / diag;
    rhs_[0] = 6.0 * (slope(0) - slope0) / diag;
    for (std::size_t i = 1; i < n; ++i) {
      const double lower = h(i - 1);
      const double main = i + 1 < n ? 2.0 * (h(i - 1) + h(i)) : 2.0 * h(i - 1);
      const double r = i + 1 < n ? 6.0 * (slope(i) - slope(i - 1)) : 6.0 * (slope1 - slope(i - 1));
      diag = main - lower * upper_[i - 1];
      upper_[i] = i + 1 < n ? h(i) / diag : 0.0;
      rhs_[i] = (r - lower * rhs_[i - 1]) / diag;
    }
    moment_[n - 1] = rhs_[n - 1];
    for (std::size_t i = n - 1; i-- > 0;) moment_[i] = rhs_[i] - upper_[i] * moment_[i + 1];
    return hal::Status::success();
  }

  // S(t) and S'(t); `hint` is the interval to start looking from (kept for the next call).
  double evaluate(double t, std::size_t& hint, double& derivative) const {
    if (hint >= n_ - 1) hint = 0;
    while (hint + 2 < n_ && t > t_[hint + 1]) ++hint;
    while (hint > 0 && t < t_[hint]) --hint;
    const std::size_t i = hint;
    const double hi = t_[i + 1] - t_[i];
    const double a = t_[i + 1] - t;
    const double b = t - t_[i];
    const double mi = moment_[i];
    const double mj = moment_[i + 1];
    derivative =
        (-mi * a * a + mj * b * b) / (2.0 * hi) + (y_[i + 1] - y_[i]) / hi - (mj - mi) * hi / 6.0;
    return mi * a * a * a / (6.0 * hi) + mj * b * b * b / (6.0 * hi) +
           (y_[i] / hi - mi * hi / 6.0) * a + (y_[i + 1] / hi - mj * hi / 6.0) * b;
  }

  std::size_t knots() const { return n_; }

 private:
  std::size_t n_ = 0;
  std::array<double, MaxKnots> t_{};
  std::array<double, MaxKnots> y_{};
  std::array<double, MaxKnots> moment_{};
  std::array<double, MaxKnots> upper_{};
  std::array<double, MaxKnots> rhs_{};
};

}  // namespace socnav::planner
