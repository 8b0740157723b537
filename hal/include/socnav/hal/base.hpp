#pragma once
// The mobile base: velocity commands in, odometry and health out.
#include <cstdint>

#include "socnav/hal/device_health.hpp"
#include "socnav/hal/time.hpp"

namespace socnav::hal {

// Body-frame velocity. The HSR base is holonomic (vy != 0 is allowed); a differential base
// ignores vy and reports it in health as a rejected component.
struct VelocityCommand {
  float vx_mps = 0.0f;
  float vy_mps = 0.0f;
  float wz_radps = 0.0f;
  TimeNs stamp_ns = 0;

  static VelocityCommand stop(TimeNs now_ns) { return {0.0f, 0.0f, 0.0f, now_ns}; }
  bool is_stop() const { return vx_mps == 0.0f && vy_mps == 0.0f && wz_radps == 0.0f; }
};

// Pose of the base in the odometry frame, and its body-frame velocity.
struct Odometry {
  TimeNs stamp_ns = 0;
  std::uint32_t sequence = 0;
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
  float vx_mps = 0.0f;
  float vy_mps = 0.0f;
  float wz_radps = 0.0f;
};

enum class CommandResult : std::uint8_t {
  kSent,      // handed to the device
  kBusy,      // transmit queue full; the previous command stays in force until the base watchdog
  kRejected,  // the base is not in a state to move (fault, not enabled, disconnected)
};

class Base {
 public:
  virtual ~Base() = default;
  // Non-blocking. The base stops by itself when commands stop arriving (its own watchdog).
  virtual CommandResult command(const VelocityCommand& cmd) = 0;
  // Stops as fast as the base allows (quick stop where the drive has one).
  virtual CommandResult stop(TimeNs now_ns) = 0;
  virtual ReadResult read_odometry(Odometry& out) = 0;
  virtual DeviceHealth health() const = 0;
};

}  // namespace socnav::hal
