#pragma once
// The laser path from scan to tracked people: legs found in the scan's frame, carried into the
// tracking frame by where the sensor stood when it scanned (odometry times the mount), and
// tracked there, where people walk in straight lines whatever the robot does.
#include "socnav/hal/lidar_scan.hpp"
#include "socnav/perception/leg_detector.hpp"
#include "socnav/perception/person_tracker.hpp"

namespace socnav::perception {

struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;

  // This pose composed with a pose expressed in its frame.
  Pose2 operator*(const Pose2& local) const;
  void to_world(double lx, double ly, double& wx, double& wy) const;
  void to_local(double wx, double wy, double& lx, double& ly) const;
};

class LaserPeople {
 public:
  LaserPeople(const LegDetectorConfig& legs = {}, const TrackerConfig& tracks = {})
      : detector_(legs), tracker_(tracks) {}

  void reset() { tracker_.reset(); }
  // One scan, taken with the sensor at `sensor` in the tracking frame: detect(), then track().
  void step(const hal::LidarScan& scan, const Pose2& sensor) {
    detect(scan);
    track(scan.stamp_ns, sensor);
  }
  // The two halves, for a loop that runs them as separate stages.
  void detect(const hal::LidarScan& scan) { detector_.detect(scan, legs_); }
  void track(hal::TimeNs stamp_ns, const Pose2& sensor) { track(stamp_ns, sensor, legs_.people.span()); }
  // Tracks other candidates than the detector's own (the fused camera and laser people).
  void track(hal::TimeNs stamp_ns, const Pose2& sensor, std::span<const PersonCandidate> candidates);

  const LegDetection& legs() const { return legs_; }
  const PersonTracker& tracker() const { return tracker_; }

 private:
  LegDetector detector_;
  PersonTracker tracker_;
  LegDetection legs_;
  std::array<Detection, PersonTracker::kMaxDetections> detections_{};
};

}  // namespace socnav::perception
