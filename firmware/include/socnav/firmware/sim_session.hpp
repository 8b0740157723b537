#pragma once
// The firmware on the simulated HAL: one SimWorld, one Firmware, run for as many episodes as
// asked. The world steps between cycles on its virtual clock; the executive times the cycles on
// the real monotonic clock. Large: give it static storage.
#include <cstdint>

#include "socnav/firmware/config.hpp"
#include "socnav/firmware/firmware.hpp"
#include "socnav/firmware/robot_io.hpp"
#include "socnav/hal/clock.hpp"
#include "socnav/hal/ring_buffer.hpp"
#include "socnav/hal/sim/sim_world.hpp"

namespace socnav::firmware {

struct SimRunResult {
  std::uint64_t seed = 0;
  bool reached_goal = false;
  double goal_time_s = 0.0;
  std::uint64_t cycles = 0;
  std::uint64_t cycles_to_goal = 0;
  std::uint32_t person_collisions = 0;
  std::uint32_t wall_contacts = 0;
  double path_length_m = 0.0;
  double min_person_distance_m = 0.0;
  std::uint64_t stopped_cycles = 0;  // cycles in which the supervisor held the robot
  std::uint32_t people = 0;
  std::uint32_t people_looking = 0;
};

// Where each person was at each cycle of the current run, for the pictures.
struct PersonTrail {
  hal::RingBuffer<hal::sim::Point2, 4096> points;
};

class SimSession {
 public:
  SimSession();
  SimSession(const SimSession&) = delete;
  SimSession& operator=(const SimSession&) = delete;

  hal::Status init(const Config& config);
  // One episode from `seed`: at most `max_cycles` cycles (0: the scenario's time limit).
  hal::Status run(const hal::sim::Scenario& scenario, std::uint64_t seed,
                  std::uint64_t max_cycles, SimRunResult& result);

  const Firmware& firmware() const { return firmware_; }
  Firmware& firmware() { return firmware_; }
  const hal::sim::SimWorld& world() const { return world_; }
  hal::sim::SimWorld& world() { return world_; }  // for fault injection
  const PersonTrail& trail(std::size_t person) const { return trails_[person]; }
  // Heap allocations made while stepping the world (outside the firmware's cycles).
  std::uint64_t world_heap_allocations() const { return world_allocations_; }
  static constexpr std::size_t static_bytes() { return sizeof(SimSession); }

 private:
  hal::MonotonicClock timing_clock_;
  hal::sim::SimWorld world_;
  RobotIo io_;
  Firmware firmware_;
  hal::sim::WorldSettings settings_;
  PersonTrail trails_[hal::sim::Scenario::kMaxPeople];
  std::uint64_t world_allocations_ = 0;
};

// The world settings a configuration asks for.
hal::sim::WorldSettings world_settings(const Config& config);

}  // namespace socnav::firmware
