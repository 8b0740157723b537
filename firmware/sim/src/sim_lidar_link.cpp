#include "socnav/sim/sim_lidar_link.hpp"

#include <algorithm>

namespace socnav::firmware {

hal::Status SimLidarLink::init(bool through_scip) {
  through_scip_ = through_scip;
  return hal::Status::success();
}

hal::Status SimLidarLink::begin_run() {
  if (!through_scip_) return hal::Status::success();
  const hal::sim::LidarModel& model = world_.lidar().model();
  drivers::hokuyo::EmulatedSensor sensor;
  sensor.max_range_mm = static_cast<std::uint32_t>(model.range_max_m * 1000.0);
  sensor.min_range_mm = static_cast<std::uint32_t>(model.range_min_m * 1000.0);
  sensor.last_step = model.beam_count - 1;
  hal::Status started = emulator_.start(sensor, world_.clock().now_ns());
  if (!started) return started;
  drivers::hokuyo::HokuyoConfig config;
  config.address = "127.0.0.1";
  config.port = emulator_.port();
  config.request.end_step = static_cast<std::uint16_t>(sensor.last_step);
  hal::Status ready = driver_.init(config, world_.clock());
  if (!ready) return ready;
  // The handshake needs no simulated time, only both ends serviced in turn.
  for (int turn = 0; turn < 200 && !driver_.streaming(); ++turn) {
    emulator_.service(world_.clock().now_ns());
    driver_.service();
  }
  if (!driver_.streaming()) {
    return hal::Error::make(hal::ErrorCode::kUnavailable, "lidar through SCIP: %.*s",
                            static_cast<int>(driver_.last_error().size()),
                            driver_.last_error().data());
  }
  served_sequence_ = world_.lidar().latest().sequence;
  emulator_.publish(world_.lidar().latest());
  return hal::Status::success();
}

void SimLidarLink::publish_new_scan() {
  const hal::LidarScan& scan = world_.lidar().latest();
  if (scan.sequence == served_sequence_) return;
  served_sequence_ = scan.sequence;
  emulator_.publish(scan);
}

void SimLidarLink::step_world(hal::TimeNs dt_ns) {
  if (!through_scip_) {
    world_.step(dt_ns);
    return;
  }
  const hal::TimeNs period = world_.lidar().model().period_ns;
  for (hal::TimeNs done = 0; done < dt_ns;) {
    const hal::TimeNs chunk = std::min(period, dt_ns - done);
    world_.step(chunk);
    done += chunk;
    // An unplugged simulated sensor is a link that goes down, as the driver sees a real one.
    if (world_.lidar().health().state == hal::DeviceState::kDisconnected)
      emulator_.drop_connection();
    emulator_.service(world_.clock().now_ns());  // sends the scans finished by now
    publish_new_scan();
  }
}

hal::ReadResult SimLidarLink::read_latest(hal::LidarScan& out) {
  return through_scip_ ? driver_.read_latest(out) : world_.lidar().read_latest(out);
}

hal::DeviceHealth SimLidarLink::health() const {
  return through_scip_ ? driver_.health() : world_.lidar().health();
}

}  // namespace socnav::firmware
