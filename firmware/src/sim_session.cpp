#include "socnav/firmware/sim_session.hpp"

#include "socnav/hal/alloc_counter.hpp"

namespace socnav::firmware {

hal::sim::WorldSettings world_settings(const Config& config) {
  hal::sim::WorldSettings s;
  s.robot.max_speed_mps = config.robot.max_speed_mps;
  s.robot.max_yaw_rate_radps = config.robot.max_yaw_rate_radps;
  s.robot.radius_m = config.robot.radius_m;
  s.lidar.range_noise_sigma_m = config.sim.lidar_noise_m;
  s.render_camera_images = config.sim.render_camera;
  s.physics_step_ns = hal::us_to_ns(config.sim.physics_step_us);
  s.base_command_timeout_ns = hal::ms_to_ns(config.devices.base_command_timeout_ms);
  return s;
}

SimSession::SimSession()
    : io_{&world_.lidar(), &world_.camera(), &world_.base(), &world_.clock(), &timing_clock_},
      firmware_(io_) {}

hal::Status SimSession::init(const Config& config) {
  settings_ = world_settings(config);
  world_allocations_ = 0;
  return firmware_.init(config);
}

hal::Status SimSession::run(const hal::sim::Scenario& scenario, std::uint64_t seed,
                            std::uint64_t max_cycles, SimRunResult& result) {
  hal::Status loaded = world_.load(scenario, settings_, seed);
  if (!loaded) return loaded;
  firmware_.begin_run();
  for (PersonTrail& t : trails_) t.points.clear();

  const hal::TimeNs period_ns = hal::us_to_ns(firmware_.config().loop.period_us);
  if (max_cycles == 0) max_cycles = static_cast<std::uint64_t>(scenario.time_limit_ns / period_ns);

  result = SimRunResult{};
  result.seed = seed;
  for (const hal::sim::PersonSpec& p : scenario.people) {
    ++result.people;
    if (p.looks_at_robot) ++result.people_looking;
  }
  for (std::uint64_t cycle = 0; cycle < max_cycles; ++cycle) {
    firmware_.run_cycle();
    const auto people = world_.people();
    for (std::size_t k = 0; k < people.size(); ++k) (void)trails_[k].points.push(people[k].position());
    const hal::alloc::Scope step_allocations;
    world_.step(period_ns);
    world_allocations_ += step_allocations.allocations();
    ++result.cycles;
    if (world_.stats().reached_goal) break;
  }
  const hal::sim::WorldStats& stats = world_.stats();
  result.reached_goal = stats.reached_goal;
  result.goal_time_s = hal::ns_to_s(stats.goal_time_ns);
  result.cycles_to_goal = stats.reached_goal ? result.cycles : 0;
  result.person_collisions = stats.person_collisions;
  result.wall_contacts = stats.wall_contacts;
  result.path_length_m = world_.robot().distance_travelled_m();
  result.min_person_distance_m = stats.min_person_distance_m;
  result.stopped_cycles = firmware_.supervisor().stopped_cycles();
  return hal::Status::success();
}

}  // namespace socnav::firmware
