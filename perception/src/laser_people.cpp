#include "socnav/perception/laser_people.hpp"

namespace socnav::perception {

void LaserPeople::track(hal::TimeNs stamp_ns, const Pose2& sensor,
                        std::span<const PersonCandidate> candidates) {
  std::size_t n = 0;
  for (const PersonCandidate& p : candidates) {
    if (n == detections_.size()) break;
    Detection& d = detections_[n++];
    sensor.to_world(p.x_m, p.y_m, d.x_m, d.y_m);
    d.confidence = p.confidence;
    if (tracker_.config().birth_min_free_beams > 0)
      d.free_beams = free_space_.free_count(d.x_m, d.y_m);
  }
  tracker_.step(stamp_ns, detections_.data(), n);
}

}  // namespace socnav::perception
