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
  static constexpr std::size_t kCount = 11;
  enum Index : std::uint8_t {
    kLogPoints,           // log of the number of points
    kWidth,               // first to last point
    kSpread,              // RMS distance from the centroid
    kLinearity,           // RMS distance from the best line
    kCircularity,         // RMS distance from the best circle
    kRadius,              // of that circle, capped at 1 m
    kBoundaryLength,      // sum of the chords between neighbours
    kBoundaryRegularity,  // standard deviation of those chords
    kMeanCurvature,       // mean turn between successive chords (radians)
    kJumpBefore,          // how far behind it the scan continues on its first side (capped at 3 m)
    kJumpAfter,           // and on its last side: a leg stands in front of open space
  };
  std::array<float, kCount> values{};
};

// Features of the points (x[i], y[i]), i < n (n >= 2), with the range steps on either side
// (the neighbour's range minus the segment's end; no neighbour: the cap).
SegmentFeatures segment_features(const float* x, const float* y, std::uint32_t n,
                                 float jump_before_m, float jump_after_m);

}  // namespace socnav::perception
