#pragma once
// Where the robot is on its map: the base's odometry carried from an anchor. The anchor is the
// configured initial pose at the first odometry reading, or a pose the operator sets over the
// command channel, and then the localiser's estimate at each of its updates. Odometry drifts,
// so the status says which it is.
#include <cstdint>

#include "socnav/hal/base.hpp"
#include "socnav/perception/pose2.hpp"

namespace socnav::firmware {

// A pose in the map frame.
using MapPose = perception::Pose2;

enum class PoseSource : std::uint8_t {
  kNone,           // no odometry yet
  kConfiguration,  // odometry from the configured initial pose
  kCommand,        // odometry from a set_pose command
  kLocaliser,      // odometry from the localiser's last estimate
};
const char* to_string(PoseSource source);

class MapFrame {
 public:
  // The robot stands at `pose` (map frame) while its odometry reads `odometry`.
  void anchor(const MapPose& pose, const hal::Odometry& odometry, PoseSource source);
  // The localiser's estimate `pose` at `odometry`: a new anchor that keeps the version (what
  // was kept in the map frame stays) unless it moves the robot's pose at `now` by more than
  // kJumpM or kJumpRad, as finding itself again after being lost does.
  static constexpr double kJumpM = 0.5;
  static constexpr double kJumpRad = 0.35;
  void correct(const MapPose& pose, const hal::Odometry& odometry, const hal::Odometry& now);
  void reset() { *this = MapFrame{}; }
  bool anchored() const { return source_ != PoseSource::kNone; }
  PoseSource source() const { return source_; }
  // Changes with every anchor: what was kept in the odometry frame (tracks) starts afresh.
  std::uint32_t version() const { return version_; }

  // The odometry's pose in the map frame; stamps and body-frame velocities are kept.
  hal::Odometry to_map(const hal::Odometry& odometry) const;

 private:
  // map = R(yaw) * odometry + (x, y)
  double cos_ = 1.0;
  double sin_ = 0.0;
  double yaw_rad_ = 0.0;
  double x_m_ = 0.0;
  double y_m_ = 0.0;
  PoseSource source_ = PoseSource::kNone;
  std::uint32_t version_ = 0;
};

}  // namespace socnav::firmware
