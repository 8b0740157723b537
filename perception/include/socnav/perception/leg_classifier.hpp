#pragma once
// Is this segment a leg? AdaBoost over decision stumps on the segment features, the classifier
// Arras, Martinez Mozos & Burgard (ICRA 2007) use for legs in 2-D range data, trained by
// `leg_train` on the labelled leg clusters and the people-free scans of Leigh et al.'s training
// data (../shared/data/leg_training/); the learnt stumps are in leg_classifier_model.cpp.
#include <array>
#include <cstdint>

#include "socnav/perception/segment_features.hpp"

namespace socnav::perception {

struct Stump {
  std::uint8_t feature = 0;
  float threshold = 0.0f;
  float polarity = 1.0f;  // +1: above the threshold says leg; -1: below
  float alpha = 0.0f;     // the stump's vote
};

struct LegClassifierModel {
  static constexpr std::size_t kMaxStumps = 128;
  std::array<Stump, kMaxStumps> stumps{};
  std::uint32_t count = 0;

  // The boosted score F (positive: leg) and its logistic reading P(leg) = 1 / (1 + e^(-2F)).
  float score(const SegmentFeatures& f) const;
  float probability(const SegmentFeatures& f) const;
};

// The model trained on the leg training data (see leg_classifier_model.cpp for how).
const LegClassifierModel& trained_leg_classifier();

}  // namespace socnav::perception
