#pragma once
// How the simulated world's scans reach the firmware. `direct`: the world's SimLidar, in memory.
// `scip` (the default): every scan the world renders is served by the SCIP 2.0 emulator on a
// loopback TCP socket and read back by the real Hokuyo driver, so simulation runs the same bytes,
// framing, checksums, clock mapping and health logic as the robot.
#include <cstdint>

#include "socnav/drivers/hokuyo/hokuyo_lidar.hpp"
#include "socnav/drivers/hokuyo/scip_emulator.hpp"
#include "socnav/hal/lidar.hpp"
#include "socnav/hal/result.hpp"
#include "socnav/hal/sim/sim_world.hpp"

namespace socnav::firmware {

class SimLidarLink final : public hal::Lidar {
 public:
  explicit SimLidarLink(hal::sim::SimWorld& world) : world_(world) {}

  hal::Status init(bool through_scip);
  // For each run, once the world is loaded: a fresh sensor and driver on the world's clock, the
  // handshake done before the first cycle (the robot connects its lidar before it drives).
  hal::Status begin_run();
  // Steps the world by `dt_ns`; through SCIP in lidar periods, so that every scan is served.
  void step_world(hal::TimeNs dt_ns);

  hal::ReadResult read_latest(hal::LidarScan& out) override;
  hal::DeviceHealth health() const override;

  bool through_scip() const { return through_scip_; }
  const drivers::hokuyo::HokuyoLidar& driver() const { return driver_; }
  drivers::hokuyo::ScipEmulator& emulator() { return emulator_; }  // for fault injection

 private:
  void publish_new_scan();

  hal::sim::SimWorld& world_;
  bool through_scip_ = true;
  drivers::hokuyo::ScipEmulator emulator_;
  drivers::hokuyo::HokuyoLidar driver_;
  std::uint32_t served_sequence_ = 0;
};

}  // namespace socnav::firmware
