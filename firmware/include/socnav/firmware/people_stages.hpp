#pragma once
// The laser path in the loop: `legs` finds leg patterns in the new scan, `track` carries them
// into the odometry frame (odometry times the lidar's mount) and updates the Kalman tracks.
// Both run only on a new scan; the tracks are what the planner will read.
#include "socnav/firmware/sensor_snapshot.hpp"
#include "socnav/firmware/stage_hook.hpp"
#include "socnav/perception/laser_people.hpp"

namespace socnav::firmware {

class LegsStage final : public StageHook {
 public:
  LegsStage(const SensorSnapshot& snapshot, perception::LaserPeople& people)
      : snapshot_(snapshot), people_(people) {}
  void run(const CycleContext& ctx) override;

 private:
  const SensorSnapshot& snapshot_;
  perception::LaserPeople& people_;
};

class TrackStage final : public StageHook {
 public:
  TrackStage(const SensorSnapshot& snapshot, perception::LaserPeople& people)
      : snapshot_(snapshot), people_(people) {}
  void set_lidar_mount(const perception::Pose2& mount) { mount_ = mount; }
  void run(const CycleContext& ctx) override;

 private:
  const SensorSnapshot& snapshot_;
  perception::LaserPeople& people_;
  perception::Pose2 mount_;
};

}  // namespace socnav::firmware
