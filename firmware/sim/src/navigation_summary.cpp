#include "socnav/sim/navigation_summary.hpp"

#include <algorithm>
#include <cmath>

namespace socnav::firmware {
namespace {

// Mean and sample standard deviation, with the extremes.
struct Spread {
  std::uint64_t n = 0;
  double sum = 0.0;
  double sum_sq = 0.0;
  double min = NavigationSummary::kNone;
  double max = NavigationSummary::kNone;

  void add(double v) {
    ++n;
    sum += v;
    sum_sq += v * v;
    min = n == 1 ? v : std::min(min, v);
    max = n == 1 ? v : std::max(max, v);
  }
  double mean() const { return n > 0 ? sum / static_cast<double>(n) : NavigationSummary::kNone; }
  double std() const {
    if (n == 0) return NavigationSummary::kNone;
    if (n == 1) return 0.0;
    const double m = mean();
    const double d = static_cast<double>(n);
    return std::sqrt(std::max(0.0, (sum_sq - d * m * m) / (d - 1.0)));
  }
};

void shares(const ZoneTime& zones, double time_s, std::array<double, kProxemicZones>& out) {
  for (std::size_t z = 0; z < out.size(); ++z)
    out[z] = time_s > 0.0 ? zones.seconds[z] / time_s : NavigationSummary::kNone;
}

void write_zones(JsonWriter& json, std::string_view key,
                 const std::array<double, kProxemicZones>& share) {
  json.begin_object(key);
  json.value("intimate", share[0]);
  json.value("personal", share[1]);
  json.value("social", share[2]);
  json.end_object();
}

}  // namespace

NavigationSummary summarise(std::span<const SimRunResult> runs) {
  NavigationSummary s;
  Spread steps, time, path, wait_time, least, localised_at;
  WaitDistance aware, non_aware, known;
  ZoneTime any, zone_aware, zone_unaware;
  double time_total_s = 0.0, closest_sum_m = 0.0, delay_sum_s = 0.0;
  std::uint64_t closest_people = 0, person_cycles = 0, agreements = 0;
  for (const SimRunResult& r : runs) {
    const RunMetrics& m = r.metrics;
    ++s.runs;
    s.collisions += m.collisions_robot + m.collisions_walker;
    s.collisions_driven += m.collisions_robot;
    s.collisions_walker += m.collisions_walker;
    s.wall_contacts += m.wall_contacts;
    s.estimate_error.merge(m.estimate_error);
    s.odometry_error.merge(m.odometry_error);
    s.lost_cycles += m.lost_cycles;
    s.wrong_fix_cycles += m.wrong_fix_cycles;
    if (!std::isnan(m.localised_at_s)) {
      localised_at.add(m.localised_at_s);
      ++s.localised_runs;
    }
    wait_time.add(m.wait_time_s);
    aware.add(m.wait_aware);
    non_aware.add(m.wait_non_aware);
    known.add(m.wait_aware_known);
    any.add(m.zone_any);
    zone_aware.add(m.zone_aware);
    zone_unaware.add(m.zone_unaware);
    time_total_s += m.time_s;
    if (!std::isnan(m.min_person_distance_m)) least.add(m.min_person_distance_m);
    closest_sum_m += m.closest_unaware_sum_m;
    closest_people += m.people_unaware;
    person_cycles += m.awareness_person_cycles;
    agreements += m.awareness_agreements;
    s.people_aware += m.people_aware;
    s.people_aware_learnt += m.people_aware_learnt;
    delay_sum_s += m.awareness_delay_sum_s;
    s.fault_time_s += m.fault_time_s;
    s.fault_contacts += m.fault_contacts;
    s.fault_moving_s += m.fault_moving_s;
    for (std::size_t k = 0; k < kStopReasonCount; ++k) {
      s.stops[k] += r.stops[k];
      s.recoveries[k] += r.recoveries[k];
    }
    if (!m.reached_goal) {
      ++s.timeouts;
      continue;
    }
    ++s.reached_goal;
    steps.add(m.steps_to_goal);
    time.add(m.time_to_goal_s);
    path.add(m.path_length_m);
  }
  s.steps_mean = steps.mean();
  s.steps_std = steps.std();
  s.steps_min = steps.min;
  s.steps_max = steps.max;
  s.time_to_goal_mean_s = time.mean();
  s.path_length_mean_m = path.mean();
  s.wait_time_mean_s = wait_time.mean();
  s.localised_at_mean_s = localised_at.mean();
  s.localised_at_max_s = localised_at.max;
  s.wait_distance_aware_mean_m = aware.mean_m();
  s.wait_distance_non_aware_mean_m = non_aware.mean_m();
  s.wait_distance_aware_known_mean_m = known.mean_m();
  s.wait_distance_aware_unknown_mean_m =
      WaitDistance{aware.sum_m - known.sum_m, aware.cycles - known.cycles}.mean_m();
  s.min_person_distance_m = least.min;
  s.min_person_distance_mean_m = least.mean();
  if (closest_people > 0) {
    s.closest_unaware_approach_mean_m = closest_sum_m / static_cast<double>(closest_people);
  }
  shares(any, time_total_s, s.proxemic_share);
  shares(zone_aware, time_total_s, s.proxemic_share_aware);
  shares(zone_unaware, time_total_s, s.proxemic_share_unaware);
  if (person_cycles > 0) {
    s.awareness_agreement = static_cast<double>(agreements) / static_cast<double>(person_cycles);
  }
  if (s.people_aware_learnt > 0) {
    s.awareness_delay_mean_s = delay_sum_s / static_cast<double>(s.people_aware_learnt);
  }
  return s;
}

void write_navigation_members(const NavigationSummary& s, JsonWriter& json) {
  json.value("runs", s.runs);
  json.value("reached_goal", s.reached_goal);
  json.value("timeouts", s.timeouts);
  json.value("collisions", s.collisions);
  json.value("collisions_driven", s.collisions_driven);
  json.value("collisions_walker", s.collisions_walker);
  json.value("wall_contacts", s.wall_contacts);
  json.value("steps_mean", s.steps_mean);
  json.value("steps_std", s.steps_std);
  json.value("steps_min", s.steps_min);
  json.value("steps_max", s.steps_max);
  json.value("time_to_goal_mean_s", s.time_to_goal_mean_s);
  json.value("path_length_mean_m", s.path_length_mean_m);
  json.value("wait_time_mean_s", s.wait_time_mean_s);
  json.value("wait_distance_aware_mean_m", s.wait_distance_aware_mean_m);
  json.value("wait_distance_non_aware_mean_m", s.wait_distance_non_aware_mean_m);
  json.value("wait_distance_aware_known_mean_m", s.wait_distance_aware_known_mean_m);
  json.value("wait_distance_aware_unknown_mean_m", s.wait_distance_aware_unknown_mean_m);
  json.value("min_person_distance_m", s.min_person_distance_m);
  json.value("min_person_distance_mean_m", s.min_person_distance_mean_m);
  json.value("closest_unaware_approach_mean_m", s.closest_unaware_approach_mean_m);
  write_zones(json, "proxemic_share", s.proxemic_share);
  write_zones(json, "proxemic_share_aware", s.proxemic_share_aware);
  write_zones(json, "proxemic_share_unaware", s.proxemic_share_unaware);
  json.value("awareness_agreement", s.awareness_agreement);
  json.value("people_aware", s.people_aware);
  json.value("people_aware_learnt", s.people_aware_learnt);
  json.value("awareness_delay_mean_s", s.awareness_delay_mean_s);
  json.begin_object("faults");
  json.value("time_s", s.fault_time_s);
  json.value("contacts", s.fault_contacts);
  json.value("moving_s", s.fault_moving_s);
  for (const auto& [key, counts] : {std::pair{"stops", &s.stops}, {"recoveries", &s.recoveries}}) {
    json.begin_object(key);
    for (std::size_t k = 0; k < kStopReasonCount; ++k)
      json.value(to_string(static_cast<StopReason>(k)), (*counts)[k]);
    json.end_object();
  }
  json.end_object();
}

void write_localisation_json(const NavigationSummary& s, JsonWriter& json) {
  const auto errors = [&json](const PoseError& e) {
    json.value("position_error_mean_m", e.position_m.mean());
    json.value("position_error_p95_m", e.position_m.percentile(0.95));
    json.value("position_error_max_m", e.position_m.max());
    json.value("heading_error_mean_deg", e.heading_deg.mean());
    json.value("heading_error_p95_deg", e.heading_deg.percentile(0.95));
    json.value("heading_error_max_deg", e.heading_deg.max());
  };
  json.begin_object("localisation");
  errors(s.estimate_error);
  json.value("lost_cycles", s.lost_cycles);
  json.value("wrong_fix_cycles", s.wrong_fix_cycles);
  json.value("localised_runs", s.localised_runs);
  json.value("localised_at_mean_s", s.localised_at_mean_s);
  json.value("localised_at_max_s", s.localised_at_max_s);
  json.value("cycles", s.estimate_error.position_m.count());
  json.begin_object("raw_odometry");
  errors(s.odometry_error);
  json.end_object();
  json.end_object();
}

void write_navigation_json(const NavigationSummary& s, JsonWriter& json) {
  json.begin_object("navigation");
  write_navigation_members(s, json);
  json.end_object();
}

}  // namespace socnav::firmware
