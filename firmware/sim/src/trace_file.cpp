#include "socnav/sim/trace_file.hpp"

#include <cerrno>
#include <cstring>

namespace socnav::firmware {

void write_trace_cycle(const TraceCycle& c, const StageTable& stages, JsonWriter& json) {
  json.begin_object();
  json.value("planner", c.planner);
  json.value("run", c.run);
  json.value("seed", c.seed);
  json.value("cycle", c.cycle);
  json.value("t_s", c.t_s);
  json.begin_object("robot");
  json.value("x", c.robot_x_m);
  json.value("y", c.robot_y_m);
  json.value("yaw", c.robot_yaw_rad);
  json.value("v", c.robot_speed_mps);
  json.end_object();
  // The pose at the cycle's start, as the world had it, as the loop used it, and as raw odometry
  // from the start would have put it (null before the base's first odometry).
  const auto pose = [&json](const char* key, double x, double y, double yaw) {
    json.begin_object(key);
    json.value("x", x);
    json.value("y", y);
    json.value("yaw", yaw);
    json.end_object();
  };
  pose("cycle_truth", c.cycle_truth_x_m, c.cycle_truth_y_m, c.cycle_truth_yaw_rad);
  if (c.pose_known) {
    pose("estimate", c.estimate_x_m, c.estimate_y_m, c.estimate_yaw_rad);
    pose("raw_odometry", c.odometry_x_m, c.odometry_y_m, c.odometry_yaw_rad);
  } else {
    json.null("estimate");
    json.null("raw_odometry");
  }
  json.value("localisation_lost", c.localisation_lost);
  json.value("localised", c.localised);
  json.value("action", to_string(c.action));
  json.value("motion_allowed", c.motion_allowed);
  json.value("held_by_field", c.held_by_field);
  json.value("fault_active", c.fault_active);
  json.value("contacts_robot", c.contacts_robot);
  json.value("contacts_walker", c.contacts_walker);
  json.value("wall_contacts", c.wall_contacts);
  json.value("reached_goal", c.reached_goal);
  json.begin_array("people");
  for (const TracePerson& p : c.people) {
    json.begin_object();
    json.value("id", std::uint32_t{p.id});
    json.value("x", p.x_m);
    json.value("y", p.y_m);
    json.value("aware_true", p.aware_true);
    json.value("aware_est", p.aware_est);
    json.value("tracked", p.tracked);
    json.end_object();
  }
  json.end_array();
  json.begin_array("tracks");
  for (const TraceTrack& t : c.tracks) {
    json.begin_object();
    json.value("id", t.id);
    json.value("x", t.x_m);
    json.value("y", t.y_m);
    json.value("aware", t.aware);
    json.end_object();
  }
  json.end_array();
  json.begin_object("stage_us");
  for (std::size_t k = 0; k < kStageCount; ++k) json.value(stages[k].name, c.stage_us[k]);
  json.end_object();
  json.end_object();
}

hal::Status TraceFile::open(const char* path, const StageTable& stages) {
  (void)close();
  std::snprintf(path_, sizeof path_, "%s", path);
  file_ = std::fopen(path, "w");
  if (file_ == nullptr) {
    return hal::Error::make(hal::ErrorCode::kIo, "%s: cannot write the trace: %s", path,
                            std::strerror(errno));
  }
  stages_ = stages;
  failed_ = false;
  return hal::Status::success();
}

void TraceFile::write(const TraceCycle& cycle) {
  if (file_ == nullptr || failed_) return;
  JsonWriter json{std::span<char>(line_, sizeof line_)};
  write_trace_cycle(cycle, stages_, json);
  // A line cut short would be a broken record: the file says so by failing at its close.
  if (json.overflowed()) {
    failed_ = true;
    return;
  }
  const std::string_view text = json.text();
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size() ||
      std::fputc('\n', file_) == EOF) {
    failed_ = true;
  }
}

hal::Status TraceFile::close() {
  if (file_ == nullptr) return hal::Status::success();
  const bool flushed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (failed_ || !flushed) {
    return hal::Error::make(hal::ErrorCode::kIo, "%s: the trace could not be written in full",
                            path_);
  }
  return hal::Status::success();
}

}  // namespace socnav::firmware
