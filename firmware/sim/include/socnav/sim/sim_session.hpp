#pragma once
// The firmware on the simulated HAL: one SimWorld, one Firmware, run for as many episodes as
// asked. The world steps between cycles on its virtual clock; the executive times the cycles on
// the real monotonic clock. Large: give it static storage.
#include <array>
#include <cstdint>

#include "socnav/firmware/config.hpp"
#include "socnav/firmware/firmware.hpp"
#include "socnav/firmware/robot_io.hpp"
#include "socnav/hal/clock.hpp"
#include "socnav/hal/random.hpp"
#include "socnav/hal/ring_buffer.hpp"
#include "socnav/hal/sim/memory_command_link.hpp"
#include "socnav/hal/sim/scenario_template.hpp"
#include "socnav/hal/sim/sim_world.hpp"
#include "socnav/hal/static_vector.hpp"
#include "socnav/sim/camera_model_person_finder.hpp"
#include "socnav/sim/recorded_crowd.hpp"
#include "socnav/sim/run_metrics.hpp"
#include "socnav/sim/run_trace.hpp"
#include "socnav/sim/sim_base_link.hpp"
#include "socnav/sim/sim_lidar_link.hpp"
#include "socnav/sim/stolen_time_clock.hpp"

namespace socnav::firmware {

struct SimRunResult {
  std::uint64_t seed = 0;
  std::uint64_t cycles = 0;  // all the cycles run (the figures stop at the goal)
  std::uint32_t people = 0;
  std::uint32_t people_looking = 0;
  std::uint64_t stopped_cycles = 0;  // cycles in which the supervisor held the robot
  // The supervisor's stops by reason, and of them those it let go again (the cause cleared).
  std::array<std::uint64_t, kStopReasonCount> stops{};
  std::array<std::uint64_t, kStopReasonCount> recoveries{};
  RunMetrics metrics;  // from the run's trace
};

// Where the trace of each cycle goes besides the run's figures (socnav_sim --trace).
class TraceSink {
 public:
  virtual ~TraceSink() = default;
  virtual void write(const TraceCycle& cycle) = 0;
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

  // `operator_link`: the command channel the operator uses (socnav_sim --realtime --command);
  // without one, each run's goal is posted on an in-memory link. Either way goals reach the
  // firmware through its command channel, as on the robot.
  // `face_finder` and `people_finder`: the learned ones the configuration names (the camera
  // model's stand-in for a person detector is the session's own). They run inline (virtual
  // time), so that a run repeats exactly.
  hal::Status init(const Config& config, hal::CommandLink* operator_link = nullptr,
                   perception::FaceFinder* face_finder = nullptr,
                   perception::ImagePersonFinder* people_finder = nullptr);
  // Loads a map_server map for the runs on it (initialisation): a scenario template's map file.
  hal::Result<planner::LoadedMap> load_map_file(const char* yaml_path);
  // Loads a template's recorded crowd for the runs with it (initialisation).
  hal::Status load_crowd(const hal::sim::CrowdTemplate& crowd) { return crowd_.load(crowd); }
  const RecordedCrowd& crowd() const { return crowd_; }
  // The run of `t` for `seed`. A template with a map file runs on the map loaded for it; one with
  // no time limit gets time to drive a detour three times the straight line at full speed. With
  // a crowd, the recording's people about in the run's window take the person slots the
  // template's own people leave free (initialisation: it allocates).
  hal::Result<hal::sim::Scenario> scenario(const hal::sim::ScenarioTemplate& t, std::uint64_t seed);
  // Of the last scenario's crowd, the recorded people left out for want of a slot.
  std::uint32_t crowd_left_out() const { return crowd_left_out_; }

  // One episode from `seed`, in two parts: begin_run sets up the world, the robot's map and
  // initial pose, and (without an operator's link) posts the scenario's goal as a command line
  // (initialisation: it may allocate, and it reports an unreachable goal or a start in an
  // obstacle); run_cycles runs at most `max_cycles` cycles (0: the scenario's time limit)
  // without the heap. run() does both.
  hal::Status begin_run(const hal::sim::Scenario& scenario, std::uint64_t seed);
  void run_cycles(std::uint64_t max_cycles, SimRunResult& result, bool stop_at_goal = true);
  // The same a cycle at a time (socnav_sim --realtime): start_result, then run_cycle as often as
  // wanted (`scheduled_start_ns` as for Firmware::run_cycle), then finish_result.
  void start_result(SimRunResult& result);
  void run_cycle(SimRunResult& result, hal::TimeNs scheduled_start_ns = -1);
  void finish_result(SimRunResult& result) const;
  hal::Status run(const hal::sim::Scenario& scenario, std::uint64_t seed, std::uint64_t max_cycles,
                  SimRunResult& result);

  const Firmware& firmware() const { return firmware_; }
  Firmware& firmware() { return firmware_; }
  const hal::sim::SimWorld& world() const { return world_; }
  hal::sim::SimWorld& world() { return world_; }  // for fault injection
  SimLidarLink& lidar_link() { return lidar_link_; }
  SimBaseLink& base_link() { return base_link_; }
  const SimBaseLink& base_link() const { return base_link_; }
  // The in-memory command link (runs without an operator's link): the goal's reply, for tests.
  hal::sim::MemoryCommandLink& command_link() { return command_link_; }
  const PersonTrail& trail(std::size_t person) const { return trails_[person]; }
  // Each cycle's trace goes to `sink` too (null: none), marked as run `run` of `planner` (a
  // name that outlives the session).
  void set_trace_sink(TraceSink* sink, std::uint32_t run, std::string_view planner = "default") {
    trace_sink_ = sink;
    run_index_ = run;
    trace_.planner = planner;
  }
  const TraceCycle& last_trace() const { return trace_; }
  // Heap allocations made while stepping the world (outside the firmware's cycles).
  std::uint64_t world_heap_allocations() const { return world_allocations_; }
  static constexpr std::size_t static_bytes() { return sizeof(SimSession); }

 private:
  StolenTimeClock timing_clock_;
  hal::sim::SimWorld world_;
  SimLidarLink lidar_link_{world_};
  SimBaseLink base_link_{world_};
  CameraModelPersonFinder camera_model_people_{world_.camera()};
  hal::sim::MemoryCommandLink command_link_;
  RobotIo io_;
  Firmware firmware_;
  hal::sim::WorldSettings settings_;
  PersonTrail trails_[hal::sim::Scenario::kMaxPeople];
  std::uint64_t world_allocations_ = 0;
  hal::sim::Scenario scenario_;
  std::uint64_t seed_ = 0;
  RecordedCrowd crowd_;
  std::uint32_t crowd_left_out_ = 0;
  RunMeter meter_;
  TraceCycle trace_;
  MapFrame raw_frame_;  // the raw odometry from the run's start, for its error
  TraceSink* trace_sink_ = nullptr;
  std::uint32_t run_index_ = 0;
  std::array<std::uint64_t, kStageCount> stage_totals_us_{};
  // The scenario's faults as they are at world time `t_s`; whether any is on.
  bool apply_faults(double t_s);
  bool fault_on_ = false;
  // The trace of the cycle just run and the world step after it.
  void record_trace(TraceAction action, const hal::sim::WorldStats& before,
                    const hal::sim::RobotPose& cycle_truth);
  TraceAction planned_action() const;
  // The robot's confirmed track nearest the person at `person` (world frame), within a cell:
  // whether there is one, and whether its G is +1.
  bool nearest_track(hal::sim::Point2 person, bool& aware) const;
  // The loaded map's cells for the simulated world (non-zero = wall), and the built-in map's
  // pixel states for the robot's map.
  std::array<std::uint8_t, hal::sim::SimMap::kMaxCells> map_cells_{};
  bool map_loaded_ = false;
};

// The world settings a configuration asks for.
hal::sim::WorldSettings world_settings(const Config& config);

// The time a run whose scenario sets none gets: 30 s, and a detour three times the straight line
// from start to goal at full speed.
double route_time_limit_s(double straight_m, double max_speed_mps);

}  // namespace socnav::firmware
