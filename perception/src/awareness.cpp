#include "socnav/perception/awareness.hpp"

#include <algorithm>
#include <cmath>

namespace socnav::perception {

int AwarenessIntegrator::index_of(std::uint32_t track_id) const {
  for (std::size_t i = 0; i < people_.size(); ++i) {
    if (people_[i].track_id == track_id) return static_cast<int>(i);
  }
  return -1;
}

void AwarenessIntegrator::update(std::span<const GazeSample> samples, double dt_s) {
  // Forget the people whose tracks ended.
  for (std::size_t i = 0; i < people_.size();) {
    const bool present = std::any_of(samples.begin(), samples.end(), [&](const GazeSample& s) {
      return s.track_id == people_[i].track_id;
    });
    if (present) {
      ++i;
    } else {
      people_.swap_remove(i);
    }
  }
  doubt_close_pairs(samples);
  for (const GazeSample& s : samples) {
    int index = index_of(s.track_id);
    if (index < 0) {
      if (!people_.try_push_back(Person{s.track_id, 0.0, false})) {
        ++overflows_;  // reported; that person reads as not aware, the safe side
        continue;
      }
      index = static_cast<int>(people_.size()) - 1;
    }
    Person* person = &people_[static_cast<std::size_t>(index)];
    if (s.p_gaze < 0.0) continue;  // out of the camera's view this cycle
    const double p = std::clamp(s.p_gaze, 0.0, 1.0);
    double next = person->integral_s + p * dt_s;
    if (config_.mode == AwarenessMode::kDecaying) next -= config_.decay_per_s * (1.0 - p) * dt_s;
    person->integral_s = std::max(0.0, next);
    if (person->integral_s > config_.epsilon_s) person->latched = true;
  }
}

void AwarenessIntegrator::doubt_close_pairs(std::span<const GazeSample> samples) {
  const double reach = config_.identity_doubt_m;
  if (!(reach > 0.0)) return;
  for (std::size_t a = 0; a < samples.size(); ++a) {
    for (std::size_t b = a + 1; b < samples.size(); ++b) {
      const GazeSample& sa = samples[a];
      const GazeSample& sb = samples[b];
      // NaN (not placed) fails the comparison: never doubted.
      if (!(std::hypot(sa.x_m - sb.x_m, sa.y_m - sb.y_m) < reach)) continue;
      const int ia = index_of(sa.track_id), ib = index_of(sb.track_id);
      if (ia < 0 || ib < 0) continue;  // a new track has no awareness to pass on
      Person& pa = people_[static_cast<std::size_t>(ia)];
      Person& pb = people_[static_cast<std::size_t>(ib)];
      const double least = std::min(pa.integral_s, pb.integral_s);
      const bool both = pa.latched && pb.latched;
      if (pa.integral_s != pb.integral_s || pa.latched != pb.latched) ++doubts_;
      pa.integral_s = pb.integral_s = least;
      pa.latched = pb.latched = both;
    }
  }
}

int AwarenessIntegrator::awareness(std::uint32_t track_id) const {
  const int i = index_of(track_id);
  if (i < 0) return -1;
  const Person* p = &people_[static_cast<std::size_t>(i)];
  if (config_.mode == AwarenessMode::kLatched) return p->latched ? 1 : -1;
  return p->integral_s > config_.epsilon_s ? 1 : -1;
}

double AwarenessIntegrator::integral_s(std::uint32_t track_id) const {
  const int i = index_of(track_id);
  return i < 0 ? 0.0 : people_[static_cast<std::size_t>(i)].integral_s;
}

}  // namespace socnav::perception
