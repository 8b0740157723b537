#include "socnav/sim/trajectory_eval.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include "socnav/hal/random.hpp"
#include "socnav/hal/sim/sim_lidar.hpp"
#include "socnav/hal/sim/sim_map.hpp"
#include "socnav/hal/sim/sim_person.hpp"
#include "socnav/perception/laser_people.hpp"

namespace socnav::firmware {

namespace {

// Whitespace-separated fields in a line.
int count_columns(const char* line) {
  int n = 0;
  bool in_field = false;
  for (const char* c = line; *c != '\0'; ++c) {
    const bool space = *c == ' ' || *c == '\t' || *c == '\n' || *c == '\r';
    if (!space && !in_field) ++n;
    in_field = !space;
  }
  return n;
}

}  // namespace

hal::Result<std::vector<TrajectoryPoint>> load_trajectories(const char* path, double frame_period_s,
                                                            TrajectoryLayout layout) {
  std::FILE* in = std::fopen(path, "r");
  if (in == nullptr) return hal::Error::make(hal::ErrorCode::kNotFound, "%s: cannot open", path);
  std::vector<TrajectoryPoint> points;
  char line[256];
  int row = 0;
  const bool obsmat = layout == TrajectoryLayout::kObsmat;
  const int columns_wanted = obsmat ? 8 : 4;
  while (std::fgets(line, sizeof line, in)) {
    ++row;
    double frame = 0.0, person = 0.0, x = 0.0, y = 0.0, z = 0.0;
    if (line[0] == '#' || line[0] == '\n') continue;
    // The layouts differ in their column count: reading one as the other gives numbers, not an
    // error (an obsmat row read as frame-person-x-y takes z for y), so the count is checked.
    const int columns = count_columns(line);
    const bool parsed =
        obsmat ? std::sscanf(line, "%lf %lf %lf %lf %lf", &frame, &person, &x, &z, &y) == 5
               : std::sscanf(line, "%lf %lf %lf %lf", &frame, &person, &x, &y) == 4;
    if (columns != columns_wanted || !parsed || person < 0) {
      std::fclose(in);
      if (columns != columns_wanted) {
        return hal::Error::make(hal::ErrorCode::kParseError,
                                "%s:%d: %d columns, not the %d of %s%s", path, row, columns,
                                columns_wanted, obsmat ? "an obsmat file" : "frame person x y",
                                !obsmat && columns == 8 ? " (an obsmat file? give --obsmat)" : "");
      }
      return hal::Error::make(hal::ErrorCode::kParseError, "%s:%d: not '%s'", path, row,
                              obsmat ? "frame person x z y ..." : "frame person x y");
    }
    points.push_back({frame * frame_period_s, static_cast<std::uint32_t>(person), x, y});
  }
  std::fclose(in);
  if (points.empty()) return hal::Error::make(hal::ErrorCode::kParseError, "%s: no rows", path);
  std::stable_sort(
      points.begin(), points.end(),
      [](const TrajectoryPoint& a, const TrajectoryPoint& b) { return a.time_s < b.time_s; });
  return points;
}

namespace {

// One person's recorded track, and where it was at time t (linear between samples).
struct Recorded {
  std::vector<TrajectoryPoint> samples;
  bool at(double t, hal::sim::Point2& p) const {
    if (samples.empty() || t < samples.front().time_s || t > samples.back().time_s) return false;
    auto next = std::lower_bound(samples.begin(), samples.end(), t,
                                 [](const TrajectoryPoint& s, double v) { return s.time_s < v; });
    if (next == samples.begin()) {
      p = {next->x_m, next->y_m};
      return true;
    }
    const auto prev = next - 1;
    const double f = (t - prev->time_s) / std::max(1e-9, next->time_s - prev->time_s);
    p = {prev->x_m + f * (next->x_m - prev->x_m), prev->y_m + f * (next->y_m - prev->y_m)};
    return true;
  }
};

}  // namespace

TrajectoryEvalResult evaluate_laser_path(const std::vector<TrajectoryPoint>& points,
                                         const TrajectoryEvalOptions& options) {
  TrajectoryEvalResult result;
  if (points.empty()) return result;
  const double t0 = points.front().time_s;
  // Up to the file's last row: past it nobody is annotated, and every track would count as false.
  const double t1 = options.duration_s > 0.0
                        ? std::min(t0 + options.duration_s, points.back().time_s)
                        : points.back().time_s;
  std::map<std::uint32_t, Recorded> people;
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  for (const TrajectoryPoint& p : points) {
    if (p.time_s > t1) break;
    people[p.person].samples.push_back(p);
    min_x = std::min(min_x, p.x_m);
    max_x = std::max(max_x, p.x_m);
    min_y = std::min(min_y, p.y_m);
    max_y = std::max(max_y, p.y_m);
  }
  result.people = static_cast<std::uint32_t>(people.size());
  result.sensor_x_m = 0.5 * (min_x + max_x);
  result.sensor_y_m = 0.5 * (min_y + max_y);

  auto map = std::make_unique<hal::sim::SimMap>();
  const std::uint8_t free_cell = 0;
  (void)map->assign(1, 1, 0.05, -1000.0, -1000.0, std::span<const std::uint8_t>(&free_cell, 1));
  hal::sim::LidarModel model;  // a UST-20LX, 1 cm noise
  model.mount_x_m = 0.0;
  auto lidar = std::make_unique<hal::sim::SimLidar>();
  lidar->reset(model, options.seed);
  const hal::sim::RobotPose sensor{result.sensor_x_m, result.sensor_y_m, 0.0};

  std::vector<hal::sim::SimPerson> walkers;
  std::vector<std::uint32_t> ids;
  std::vector<bool> placed;
  for (const auto& [id, rec] : people) {
    hal::sim::PersonSpec spec;
    spec.mode = hal::sim::WalkMode::kReplay;
    spec.start = {rec.samples.front().x_m, rec.samples.front().y_m};
    walkers.emplace_back();
    walkers.back().reset(static_cast<std::uint16_t>(id), spec, options.seed + id);
    ids.push_back(id);
    placed.push_back(false);
  }
  perception::TrackerConfig tracking;
  tracking.birth_min_free_beams = options.birth_min_free_beams;
  auto path = std::make_unique<perception::LaserPeople>(perception::LegDetectorConfig{}, tracking);
  perception::ClearMot mot;
  hal::Random clutter(options.seed * 7 + 3);
  auto scan = std::make_unique<hal::LidarScan>();
  std::vector<hal::sim::SimPerson> present;
  std::vector<perception::MotObject> truth, hypotheses;
  const auto dt_ns = static_cast<hal::TimeNs>(options.cycle_s * 1e9);
  hal::TimeNs now_ns = 0;
  for (double t = t0; t <= t1; t += options.cycle_s, now_ns += dt_ns) {
    present.clear();
    truth.clear();
    for (std::size_t k = 0; k < walkers.size(); ++k) {
      hal::sim::Point2 p;
      if (!people[ids[k]].at(t, p)) {
        placed[k] = false;
        continue;
      }
      if (!placed[k]) {  // appears: no velocity from a jump
        hal::sim::PersonSpec spec;
        spec.mode = hal::sim::WalkMode::kReplay;
        spec.start = p;
        walkers[k].reset(static_cast<std::uint16_t>(ids[k]), spec, options.seed + ids[k]);
        placed[k] = true;
      }
      walkers[k].move_to(p, dt_ns);
      present.push_back(walkers[k]);
      if (std::hypot(p.x_m - sensor.x_m, p.y_m - sensor.y_m) <= options.sensor_range_m) {
        truth.push_back({ids[k], p.x_m, p.y_m});
      }
    }
    lidar->render(*map, present, sensor, now_ns);
    *scan = lidar->latest();
    for (std::uint32_t i = 0; i < scan->beam_count; ++i) {
      if (clutter.uniform() < options.clutter) {
        scan->ranges_m[i] = static_cast<float>(0.3 + clutter.uniform() * 9.7);  // a false return
      }
    }
    path->step(*scan, perception::Pose2{sensor.x_m, sensor.y_m, sensor.yaw_rad});
    hypotheses.clear();
    for (const perception::Track& track : path->tracker().tracks()) {
      if (track.confirmed) hypotheses.push_back({track.id, track.state(0), track.state(1)});
    }
    mot.frame(truth, hypotheses);
    for (const perception::MotObject& person : truth) {
      int hits = 0;
      for (std::uint32_t i = 0; i < scan->beam_count && hits < 3; ++i) {
        const float r = scan->ranges_m[i];
        if (!std::isfinite(r)) continue;
        const double a = scan->angle_rad(i);
        hits += std::hypot(sensor.x_m + r * std::cos(a) - person.x_m,
                           sensor.y_m + r * std::sin(a) - person.y_m) < 0.3;
      }
      if (hits < 3) continue;
      ++result.visible;
      for (const perception::MotObject& h : hypotheses) {
        if (std::hypot(h.x_m - person.x_m, h.y_m - person.y_m) <= 0.75) {
          ++result.visible_tracked;
          break;
        }
      }
    }
  }
  result.counts = mot.counts();
  return result;
}

}  // namespace socnav::firmware
