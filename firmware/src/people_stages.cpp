#include "socnav/firmware/people_stages.hpp"

namespace socnav::firmware {

void LegsStage::run(const CycleContext&) {
  if (snapshot_.scan_is_new) people_.detect(snapshot_.scan);
}

void TrackStage::run(const CycleContext&) {
  if (!snapshot_.scan_is_new) return;
  const hal::Odometry& o = snapshot_.odometry;
  const perception::Pose2 base{o.x_m, o.y_m, o.yaw_rad};
  people_.track(snapshot_.scan.stamp_ns, base * mount_);
}

}  // namespace socnav::firmware
