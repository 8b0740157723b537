#include "socnav/hal/sim/sim_camera.hpp"

#include <algorithm>
#include <cmath>

#include "ray_geometry.hpp"
#include "socnav/hal/sim/sim_map.hpp"

namespace socnav::hal::sim {
namespace {

constexpr double kMinDetectionRangeM = 0.3;

struct Rgb {
  std::uint8_t r, g, b;
};
constexpr Rgb kWallColour{200, 200, 190};
constexpr Rgb kFloorColour{110, 100, 90};
constexpr Rgb kSkyColour{0, 0, 0};
// One clothing colour per person, so a later colour-based test can tell people apart.
constexpr Rgb kPersonColours[] = {{200, 40, 40},  {40, 160, 60},  {40, 80, 200},  {200, 160, 30},
                                  {150, 50, 160}, {30, 160, 170}, {220, 110, 40}, {90, 90, 90}};

Rgb shade(Rgb c, double depth_m) {
  const double f = std::clamp(1.2 - 0.08 * depth_m, 0.4, 1.0);  // darker further away
  return {static_cast<std::uint8_t>(c.r * f), static_cast<std::uint8_t>(c.g * f),
          static_cast<std::uint8_t>(c.b * f)};
}

}  // namespace

void SimCamera::reset(const CameraModel& model, std::uint64_t noise_seed) {
  model_ = model;
  model_.width_px = std::min(model_.width_px, RgbdFrame::kMaxWidthPx);
  model_.height_px = std::min(model_.height_px, RgbdFrame::kMaxHeightPx);
  const double f = 0.5 * model_.width_px / std::tan(0.5 * model_.horizontal_fov_rad);
  intrinsics_ = CameraIntrinsics{static_cast<float>(f),
                                 static_cast<float>(f),
                                 0.5f * static_cast<float>(model_.width_px) - 0.5f,
                                 0.5f * static_cast<float>(model_.height_px) - 0.5f,
                                 model_.width_px,
                                 model_.height_px};
  latest_.intrinsics = intrinsics_;
  visible_.clear();
  link_.reset();
  detections_.reset();
  detector_noise_ = Random(noise_seed);
}

void SimCamera::render(const SimMap& map, std::span<const SimPerson> people, const RobotPose& robot,
                       TimeNs stamp_ns, bool with_image) {
  if (!link_.delivering()) return;
  latest_.stamp_ns = stamp_ns;
  latest_.sequence = static_cast<std::uint32_t>(stamp_ns / model_.period_ns);
  latest_.intrinsics = intrinsics_;
  if (with_image) render_image(map, people, robot);
  find_visible(map, people, robot);
  link_.publish(latest_.sequence);
  detections_.publish(latest_.sequence);
}

void SimCamera::render_image(const SimMap& map, std::span<const SimPerson> people,
                             const RobotPose& robot) {
  const double fx = intrinsics_.fx_px;
  const double fy = intrinsics_.fy_px;
  const double cx = intrinsics_.cx_px;
  const double cy = intrinsics_.cy_px;
  const double far_m = model_.depth_max_m * 2.0;
  for (std::uint16_t u = 0; u < model_.width_px; ++u) {
    // Pixel ray in the camera frame (x forward, y left, z up): (1, a, b).
    const double a = (cx - u) / fx;
    const double norm = std::sqrt(1.0 + a * a);  // horizontal length per metre of forward depth
    const double angle = robot.yaw_rad + std::atan(a);
    const double dx = std::cos(angle);
    const double dy = std::sin(angle);
    const double wall_h = map.cast_ray(robot.x_m, robot.y_m, angle, far_m);
    double person_h = -1.0;
    std::size_t person_index = 0;
    for (std::size_t k = 0; k < people.size(); ++k) {
      const Point2 p = people[k].position();
      const double t =
          ray_circle_distance(robot.x_m, robot.y_m, dx, dy, p.x_m, p.y_m, SimPerson::kBodyRadiusM);
      if (t > 0.0 && (person_h < 0.0 || t < person_h)) {
        person_h = t;
        person_index = k;
      }
    }
    const double wall_z = wall_h >= 0.0 ? wall_h / norm : -1.0;  // forward depth of the wall
    const double person_z = person_h >= 0.0 ? person_h / norm : -1.0;
    const Rgb person_colour =
        kPersonColours[people.empty() ? 0 : people[person_index].id() % std::size(kPersonColours)];

    for (std::uint16_t v = 0; v < model_.height_px; ++v) {
      const double b = (cy - v) / fy;
      double depth = -1.0;
      Rgb colour = kSkyColour;
      const auto height_at = [&](double z) { return model_.height_m + z * b; };
      if (person_z > 0.0 && (wall_z < 0.0 || person_z < wall_z) && height_at(person_z) >= 0.0 &&
          height_at(person_z) <= SimPerson::kHeightM) {
        depth = person_z;
        colour = person_colour;
      } else if (b < 0.0 && (wall_z < 0.0 || model_.height_m / -b < wall_z)) {
        depth = model_.height_m / -b;
        colour = kFloorColour;
      } else if (wall_z > 0.0 && height_at(wall_z) <= model_.wall_height_m) {
        depth = wall_z;
        colour = kWallColour;
      }
      const std::uint32_t idx = std::uint32_t{v} * model_.width_px + u;
      const bool measured = depth >= model_.depth_min_m && depth <= model_.depth_max_m;
      latest_.depth_mm[idx] =
          measured ? static_cast<std::uint16_t>(std::lround(depth * 1000.0)) : RgbdFrame::kNoDepth;
      const Rgb lit = depth > 0.0 ? shade(colour, depth) : colour;
      latest_.rgb[3 * idx + 0] = lit.r;
      latest_.rgb[3 * idx + 1] = lit.g;
      latest_.rgb[3 * idx + 2] = lit.b;
    }
  }
}

void SimCamera::find_visible(const SimMap& map, std::span<const SimPerson> people,
                             const RobotPose& robot) {
  visible_.clear();
  for (const SimPerson& person : people) {
    const Point2 p = person.position();
    const double range = std::hypot(p.x_m - robot.x_m, p.y_m - robot.y_m);
    const double world_bearing = std::atan2(p.y_m - robot.y_m, p.x_m - robot.x_m);
    const double bearing = wrap_angle(world_bearing - robot.yaw_rad);
    if (std::abs(bearing) > 0.5 * model_.horizontal_fov_rad) continue;
    if (range < kMinDetectionRangeM || range > model_.detection_range_m) continue;
    const double wall = map.cast_ray(robot.x_m, robot.y_m, world_bearing, range);
    if (wall >= 0.0 && wall < range) continue;  // behind a wall
    VisiblePerson seen;
    seen.person_id = person.id();
    seen.bearing_rad = bearing;
    seen.range_m = range;
    seen.p_gaze = person.looks_at_robot() ? 1.0 : 0.0;
    if (!visible_.try_push_back(seen)) break;  // kMaxVisible >= Scenario::kMaxPeople
  }
}

ReadResult SimCamera::read_latest(RgbdFrame& out) {
  const ReadResult result = link_.take();
  if (result != ReadResult::kNew) return result;
  // Copy only the pixels in use: a full frame is 1.5 MB.
  const std::uint32_t pixels = std::uint32_t{model_.width_px} * model_.height_px;
  out.stamp_ns = latest_.stamp_ns;
  out.sequence = latest_.sequence;
  out.intrinsics = latest_.intrinsics;
  std::copy_n(latest_.rgb.begin(), 3 * pixels, out.rgb.begin());
  std::copy_n(latest_.depth_mm.begin(), pixels, out.depth_mm.begin());
  return ReadResult::kNew;
}

ReadResult SimCamera::read_latest(DetectedPeople& out) {
  const ReadResult result = detections_.take();
  if (result != ReadResult::kNew) return result;
  out.stamp_ns = latest_.stamp_ns;
  out.people.clear();
  for (const VisiblePerson& seen : visible_) {
    // A detector's error: a few degrees in bearing, depth worse with range.
    DetectedPerson p;
    p.bearing_rad = seen.bearing_rad + 0.03 * detector_noise_.normal();
    p.range_m = seen.range_m * (1.0 + 0.02 * detector_noise_.normal());
    p.p_gaze = seen.p_gaze;
    if (!out.people.try_push_back(p)) break;  // the same capacity as kMaxVisible
  }
  return ReadResult::kNew;
}

}  // namespace socnav::hal::sim
