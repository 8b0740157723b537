#include "socnav/sim/run_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace socnav::firmware {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace

ProxemicZone proxemic_zone(double distance_m) {
  if (distance_m < kIntimateM) return ProxemicZone::kIntimate;
  if (distance_m < kPersonalM) return ProxemicZone::kPersonal;
  if (distance_m < kSocialM) return ProxemicZone::kSocial;
  return ProxemicZone::kPublic;
}

void ZoneTime::add(double distance_m, double dt_s) {
  const auto zone = static_cast<std::size_t>(proxemic_zone(distance_m));
  if (zone < seconds.size()) seconds[zone] += dt_s;
}

void ZoneTime::add(const ZoneTime& other) {
  for (std::size_t z = 0; z < seconds.size(); ++z) seconds[z] += other.seconds[z];
}

RunMeter::Person* RunMeter::person(std::uint32_t id) {
  for (Person& p : met_) {
    if (p.id == id) return &p;
  }
  if (!met_.try_push_back(Person{id})) return nullptr;
  return &met_.back();
}

void RunMeter::add(const TraceCycle& c) {
  if (done_) return;
  const double dt_s = c.t_s - last_t_s_;
  if (started_) m_.path_length_m += std::hypot(c.robot_x_m - last_x_m_, c.robot_y_m - last_y_m_);
  started_ = true;
  last_t_s_ = c.t_s;
  last_x_m_ = c.robot_x_m;
  last_y_m_ = c.robot_y_m;
  ++m_.cycles;
  m_.time_s += dt_s;
  m_.collisions_robot += c.contacts_robot;
  m_.collisions_walker += c.contacts_walker;
  m_.wall_contacts += c.wall_contacts;
  if (c.pose_known) {
    m_.estimate_error.add(c.estimate_x_m - c.cycle_truth_x_m, c.estimate_y_m - c.cycle_truth_y_m,
                          c.estimate_yaw_rad - c.cycle_truth_yaw_rad);
    m_.odometry_error.add(c.odometry_x_m - c.cycle_truth_x_m, c.odometry_y_m - c.cycle_truth_y_m,
                          c.odometry_yaw_rad - c.cycle_truth_yaw_rad);
  }
  if (c.localisation_lost) ++m_.lost_cycles;
  if (c.pose_known && c.localised &&
      std::hypot(c.estimate_x_m - c.cycle_truth_x_m, c.estimate_y_m - c.cycle_truth_y_m) >
          RunMetrics::kWrongFixM) {
    ++m_.wrong_fix_cycles;
  }
  if (std::isnan(m_.localised_at_s) && c.pose_known && c.localised &&
      std::hypot(c.estimate_x_m - c.cycle_truth_x_m, c.estimate_y_m - c.cycle_truth_y_m) <=
          RunMetrics::kFoundM) {
    m_.localised_at_s = c.t_s;
  }
  const bool standing = std::abs(c.robot_speed_mps) < settings_.standing_mps;
  if (standing && !c.reached_goal) m_.wait_time_s += dt_s;
  if (c.fault_active) {
    m_.fault_time_s += dt_s;
    m_.fault_contacts += c.contacts_robot + c.contacts_walker;
    if (!standing) m_.fault_moving_s += dt_s;
  }

  double nearest_m = kInfinity, nearest_aware_m = kInfinity, nearest_unaware_m = kInfinity;
  const TracePerson* nearest = nullptr;
  for (const TracePerson& p : c.people) {
    const double d = std::hypot(p.x_m - c.robot_x_m, p.y_m - c.robot_y_m);
    if (d < nearest_m) {
      nearest_m = d;
      nearest = &p;
    }
    double& nearest_of_kind = p.aware_true ? nearest_aware_m : nearest_unaware_m;
    nearest_of_kind = std::min(nearest_of_kind, d);
    ++m_.awareness_person_cycles;
    if (p.aware_true == p.aware_est) ++m_.awareness_agreements;
    Person* met = person(p.id);
    if (met == nullptr) continue;
    if (!p.aware_true) met->closest_unaware_m = std::min(met->closest_unaware_m, d);
    if (p.aware_true && met->aware_since_s < 0.0) {
      met->aware_since_s = c.t_s;
      ++m_.people_aware;
    }
    if (p.aware_true && p.aware_est && !met->learnt) {
      met->learnt = true;
      ++m_.people_aware_learnt;
      m_.awareness_delay_sum_s += c.t_s - met->aware_since_s;
    }
  }
  if (nearest != nullptr) {
    m_.min_person_distance_m = std::isnan(m_.min_person_distance_m)
                                   ? nearest_m
                                   : std::min(m_.min_person_distance_m, nearest_m);
    m_.zone_any.add(nearest_m, dt_s);
    if (std::isfinite(nearest_aware_m)) m_.zone_aware.add(nearest_aware_m, dt_s);
    if (std::isfinite(nearest_unaware_m)) m_.zone_unaware.add(nearest_unaware_m, dt_s);
    if (c.action == planner::SocialAction::kWait) {
      if (nearest->aware_true) {
        m_.wait_aware.add(nearest_m);
        if (nearest->aware_est) m_.wait_aware_known.add(nearest_m);
      } else {
        m_.wait_non_aware.add(nearest_m);
      }
    }
  }
  if (c.reached_goal) {
    m_.reached_goal = true;
    m_.time_to_goal_s = c.t_s;
    m_.steps_to_goal = c.t_s / settings_.step_s;
    done_ = true;
  }
}

RunMetrics RunMeter::result() const {
  RunMetrics r = m_;
  for (const Person& p : met_) {
    if (!std::isfinite(p.closest_unaware_m)) continue;
    ++r.people_unaware;
    r.closest_unaware_sum_m += p.closest_unaware_m;
  }
  return r;
}

RunMetrics measure_run(std::span<const TraceCycle> trace, const MetricsSettings& settings) {
  RunMeter meter(settings);
  for (const TraceCycle& c : trace) meter.add(c);
  return meter.result();
}

}  // namespace socnav::firmware
