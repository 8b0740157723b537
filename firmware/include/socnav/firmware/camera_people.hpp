#pragma once
// The people the camera's detector found in its newest frame, in the lidar's frame, for the
// fusion with the laser's. `valid` is false while no detector delivers or its frame is older than
// the camera's timeout: the laser then works alone.
#include "socnav/hal/people_detector.hpp"
#include "socnav/hal/static_vector.hpp"
#include "socnav/perception/measurement_fusion.hpp"
#include "socnav/perception/pose2.hpp"

namespace socnav::firmware {

struct CameraPeople {
  hal::StaticVector<perception::CameraPerson, hal::DetectedPeople::kMaxPeople> people;
  bool valid = false;
};

// Carries the detector's people (bearing and range from the camera) into the lidar's frame.
void to_lidar_frame(const hal::DetectedPeople& detected, const perception::Pose2& camera_mount,
                    const perception::Pose2& lidar_mount, CameraPeople& out);

}  // namespace socnav::firmware
