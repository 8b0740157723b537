#include "socnav/perception/segment_features.hpp"

#include <algorithm>
#include <cmath>

namespace socnav::perception {

SegmentFeatures segment_features(const float* x, const float* y, std::uint32_t n,
                                 float jump_before_m, float jump_after_m) {
  SegmentFeatures f;
  auto& v = f.values;
  if (n < 2) return f;
  double cx = 0.0, cy = 0.0;
  for (std::uint32_t i = 0; i < n; ++i) {
    cx += x[i];
    cy += y[i];
  }
  cx /= n;
  cy /= n;
  double sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (std::uint32_t i = 0; i < n; ++i) {
    const double dx = x[i] - cx, dy = y[i] - cy;
    sxx += dx * dx;
    syy += dy * dy;
    sxy += dx * dy;
  }
  v[SegmentFeatures::kLogPoints] = static_cast<float>(std::log(static_cast<double>(n)));
  v[SegmentFeatures::kWidth] = static_cast<float>(std::hypot(x[n - 1] - x[0], y[n - 1] - y[0]));
  v[SegmentFeatures::kSpread] = static_cast<float>(std::sqrt((sxx + syy) / n));
  // The best line's residual is the smaller eigenvalue of the scatter matrix.
  const double half_trace = 0.5 * (sxx + syy);
  const double det = sxx * syy - sxy * sxy;
  const double smaller = half_trace - std::sqrt(std::max(0.0, half_trace * half_trace - det));
  v[SegmentFeatures::kLinearity] = static_cast<float>(std::sqrt(std::max(0.0, smaller) / n));
  // Circle by least squares on x^2 + y^2 + D x + E y + F = 0 (Kasa), in centred coordinates.
  double suu = 0, svv = 0, suv = 0, suuu = 0, svvv = 0, suvv = 0, svuu = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    const double u = x[i] - cx, w = y[i] - cy;
    suu += u * u;
    svv += w * w;
    suv += u * w;
    suuu += u * u * u;
    svvv += w * w * w;
    suvv += u * w * w;
    svuu += w * u * u;
  }
  const double b1 = 0.5 * (suuu + suvv), b2 = 0.5 * (svvv + svuu);
  const double denominator = suu * svv - suv * suv;
  double radius = 1.0, residual = v[SegmentFeatures::kLinearity];
  if (std::fabs(denominator) > 1e-12) {
    const double uc = (b1 * svv - b2 * suv) / denominator;
    const double vc = (b2 * suu - b1 * suv) / denominator;
    radius = std::sqrt(uc * uc + vc * vc + (suu + svv) / n);
    double sum = 0.0;
    for (std::uint32_t i = 0; i < n; ++i) {
      const double d = std::hypot(x[i] - cx - uc, y[i] - cy - vc) - radius;
      sum += d * d;
    }
    residual = std::sqrt(sum / n);
  }
  v[SegmentFeatures::kCircularity] = static_cast<float>(residual);
  v[SegmentFeatures::kRadius] = static_cast<float>(std::min(radius, 1.0));
  double length = 0.0, length_sq = 0.0, turn = 0.0;
  for (std::uint32_t i = 0; i + 1 < n; ++i) {
    const double d = std::hypot(x[i + 1] - x[i], y[i + 1] - y[i]);
    length += d;
    length_sq += d * d;
    if (i + 2 < n) {
      const double a1 = std::atan2(y[i + 1] - y[i], x[i + 1] - x[i]);
      const double a2 = std::atan2(y[i + 2] - y[i + 1], x[i + 2] - x[i + 1]);
      turn += std::fabs(std::remainder(a2 - a1, 2.0 * 3.141592653589793));
    }
  }
  const double chords = n - 1;
  v[SegmentFeatures::kBoundaryLength] = static_cast<float>(length);
  v[SegmentFeatures::kBoundaryRegularity] = static_cast<float>(
      std::sqrt(std::max(0.0, length_sq / chords - (length / chords) * (length / chords))));
  v[SegmentFeatures::kMeanCurvature] = n > 2 ? static_cast<float>(turn / (n - 2)) : 0.0f;
  constexpr float kJumpCap = 3.0f;
  v[SegmentFeatures::kJumpBefore] = std::clamp(jump_before_m, -kJumpCap, kJumpCap);
  v[SegmentFeatures::kJumpAfter] = std::clamp(jump_after_m, -kJumpCap, kJumpCap);
  return f;
}

}  // namespace socnav::perception
