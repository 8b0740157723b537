#pragma once
// The simulated planar lidar (a UST-20LX by default): casts each beam against the map and the
// people's legs, adds range noise, and hands out the latest complete scan like a real driver.
#include <cstdint>
#include <span>

#include "socnav/hal/lidar.hpp"
#include "socnav/hal/random.hpp"
#include "socnav/hal/sim/sensor_link.hpp"
#include "socnav/hal/sim/sim_person.hpp"
#include "socnav/hal/sim/sim_robot.hpp"

namespace socnav::hal::sim {

class SimMap;

struct LidarModel {
  std::uint32_t beam_count = 1081;
  double angle_min_rad = -2.356194490192345;          // -135 deg
  double angle_increment_rad = 0.004363323129985824;  // 0.25 deg
  double range_min_m = 0.02;
  double range_max_m = 20.0;
  double range_noise_sigma_m = 0.01;
  TimeNs period_ns = 25 * kNsPerMs;  // 40 Hz
  double mount_x_m = 0.1675;         // HSR base_range_sensor_link, forward of the base centre
  double mount_y_m = 0.0;
  double mount_yaw_rad = 0.0;
};

class SimLidar final : public Lidar {
 public:
  void reset(const LidarModel& model, std::uint64_t seed);
  // Renders the scan taken at `stamp_ns` (called by the world as it steps).
  void render(const SimMap& map, std::span<const SimPerson> people, const RobotPose& robot,
              TimeNs stamp_ns);
  void set_fault(SensorFault fault) { link_.set_fault(fault); }

  ReadResult read_latest(LidarScan& out) override;
  DeviceHealth health() const override { return link_.health(); }

  const LidarModel& model() const { return model_; }
  const LidarScan& latest() const { return latest_; }

 private:
  LidarModel model_;
  Random rng_;
  LidarScan latest_;
  SensorLink link_;
};

}  // namespace socnav::hal::sim
