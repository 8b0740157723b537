#include "socnav/perception/leg_classifier.hpp"

#include <cmath>

namespace socnav::perception {

float LegClassifierModel::score(const SegmentFeatures& f) const {
  float total = 0.0f;
  for (std::uint32_t i = 0; i < count && i < kMaxStumps; ++i) {
    const Stump& s = stumps[i];
    const float side = f.values[s.feature % SegmentFeatures::kCount] > s.threshold ? 1.0f : -1.0f;
    total += s.alpha * side * s.polarity;
  }
  return total;
}

float LegClassifierModel::probability(const SegmentFeatures& f) const {
  if (count == 0) return 1.0f;  // no model: the geometry alone decides
  return 1.0f / (1.0f + std::exp(-2.0f * score(f)));
}

}  // namespace socnav::perception
