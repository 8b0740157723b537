#pragma once
// An RGB-D camera (Asus Xtion through OpenNI2 on the robot).
#include "socnav/hal/device_health.hpp"
#include "socnav/hal/rgbd_frame.hpp"

namespace socnav::hal {

class RgbdCamera {
 public:
  virtual ~RgbdCamera() = default;
  // Non-blocking: copies the latest complete registered frame into the caller's preallocated
  // frame if it is newer than the one returned by the previous call.
  virtual ReadResult read_latest(RgbdFrame& out) = 0;
  virtual CameraIntrinsics intrinsics() const = 0;
  virtual DeviceHealth health() const = 0;
};

}  // namespace socnav::hal
