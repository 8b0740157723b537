#pragma once
// The shape of one scan segment, as the features of Arras, Martinez Mozos & Burgard (ICRA 2007)
// describe people's legs in 2-D range data: size, spread, how straight, how round and how big a
// circle it lies on, how long and regular its outline. The leg classifier reads these.
#include <array>
#include <cstdint>

namespace socnav::perception {

struct SegmentFeatures {
  // The range is not among them: how far a leg is says nothing of whether it is one (and in the
  // training data every labelled leg is near), the number of points carries the scale.
  static constexpr std::size_t kCount = 9;
  enum Index : std::uint8_t {
    kLogPoints,        // log of the number of points
    kWidth,            // first to last point
    kSpread,           // RMS distance from the centroid
    kLinearity,        // RMS distance from the best line
    kCircularity,      // RMS distance from the best circle
    kRadius,           // of that circle, capped at 1 m
    kBoundaryLength,   // sum of the chords between neighbours
    kBoundaryRegularity,  // standard deviation of those chords
    kMeanCurvature,    // mean turn between successive chords (radians)
  };
  std::array<float, kCount> values{};
};

// Features of the points (x[i], y[i]), i < n (n >= 2).
SegmentFeatures segment_features(const float* x, const float* y, std::uint32_t n);

}  // namespace socnav::perception
