#include "socnav/firmware/people_stages.hpp"

namespace socnav::firmware {

void LegsStage::run(const CycleContext&) {
  if (snapshot_.scan_is_new) people_.detect(snapshot_.scan);
}

void TrackStage::run(const CycleContext&) {
  if (!snapshot_.scan_is_new) return;
  const hal::Odometry& o = snapshot_.odometry;
  const perception::Pose2 base{o.x_m, o.y_m, o.yaw_rad};
  fusion_.fuse(people_.legs().people.span(), camera_.people.span(), camera_.valid, fused_);
  people_.track(snapshot_.scan.stamp_ns, base * mount_, fused_.people.span());
}

}  // namespace socnav::firmware
