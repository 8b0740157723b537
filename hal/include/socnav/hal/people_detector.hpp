#pragma once
// The people a camera's detector found in its newest frame: where each one is, seen from the
// camera, and how likely both their eyes rest in the camera's centre rectangle (p_gaze, the
// paper's section III-C.6). On the robot the camera path (person detector, face and eye centres)
// implements it; in simulation the simulated camera does. The loop reads it like any sensor.
#include <cstdint>

#include "socnav/hal/device_health.hpp"
#include "socnav/hal/static_vector.hpp"
#include "socnav/hal/time.hpp"

namespace socnav::hal {

struct DetectedPerson {
  double bearing_rad = 0.0;  // counter-clockwise from the camera's optical axis
  double range_m = 0.0;      // from the camera's optical centre, along the floor
  double p_gaze = 0.0;       // 0..1
};

struct DetectedPeople {
  static constexpr std::size_t kMaxPeople = 16;
  TimeNs stamp_ns = -1;  // the frame they were found in; -1: none yet
  StaticVector<DetectedPerson, kMaxPeople> people;
};

class PeopleDetector {
 public:
  virtual ~PeopleDetector() = default;
  // Non-blocking: copies the people of the newest processed frame into `out` if that frame is
  // newer than the one returned by the previous call.
  virtual ReadResult read_latest(DetectedPeople& out) = 0;
  virtual DeviceHealth health() const = 0;
};

}  // namespace socnav::hal
