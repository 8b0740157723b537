#include "socnav/firmware/recorded_values.hpp"

#include <algorithm>

namespace socnav::firmware {

void encode(ByteWriter& out, const hal::DeviceHealth& h) {
  out.u8(static_cast<std::uint8_t>(h.state));
  out.u32(h.error_count);
  out.u32(h.reconnect_count);
  out.i32(h.last_error_code);
}

hal::DeviceHealth decode_health(ByteReader& in) {
  hal::DeviceHealth h;
  h.state = static_cast<hal::DeviceState>(in.u8());
  h.error_count = in.u32();
  h.reconnect_count = in.u32();
  h.last_error_code = in.i32();
  return h;
}

void encode(ByteWriter& out, const hal::LidarScan& scan) {
  const std::uint32_t n = std::min(scan.beam_count, hal::LidarScan::kMaxBeams);
  out.i64(scan.stamp_ns);
  out.u32(scan.sequence);
  out.u32(n);
  out.f32(scan.angle_min_rad);
  out.f32(scan.angle_increment_rad);
  out.f32(scan.range_min_m);
  out.f32(scan.range_max_m);
  out.f32(scan.scan_period_s);
  const bool intensities = std::any_of(scan.intensities.begin(), scan.intensities.begin() + n,
                                       [](float v) { return v != 0.0f; });
  out.u8(intensities ? 1 : 0);
  for (std::uint32_t k = 0; k < n; ++k) out.f32(scan.ranges_m[k]);
  if (intensities) {
    for (std::uint32_t k = 0; k < n; ++k) out.f32(scan.intensities[k]);
  }
}

bool decode(ByteReader& in, hal::LidarScan& scan) {
  scan.stamp_ns = in.i64();
  scan.sequence = in.u32();
  const std::uint32_t n = in.u32();
  if (n > hal::LidarScan::kMaxBeams) return false;
  scan.beam_count = n;
  scan.angle_min_rad = in.f32();
  scan.angle_increment_rad = in.f32();
  scan.range_min_m = in.f32();
  scan.range_max_m = in.f32();
  scan.scan_period_s = in.f32();
  const bool intensities = in.u8() != 0;
  for (std::uint32_t k = 0; k < n; ++k) scan.ranges_m[k] = in.f32();
  for (std::uint32_t k = 0; k < n; ++k) scan.intensities[k] = intensities ? in.f32() : 0.0f;
  return in.ok();
}

void encode(ByteWriter& out, const hal::Odometry& o) {
  out.i64(o.stamp_ns);
  out.u32(o.sequence);
  out.f64(o.x_m);
  out.f64(o.y_m);
  out.f64(o.yaw_rad);
  out.f32(o.vx_mps);
  out.f32(o.vy_mps);
  out.f32(o.wz_radps);
}

hal::Odometry decode_odometry(ByteReader& in) {
  hal::Odometry o;
  o.stamp_ns = in.i64();
  o.sequence = in.u32();
  o.x_m = in.f64();
  o.y_m = in.f64();
  o.yaw_rad = in.f64();
  o.vx_mps = in.f32();
  o.vy_mps = in.f32();
  o.wz_radps = in.f32();
  return o;
}

void encode(ByteWriter& out, const hal::DetectedPeople& people) {
  out.i64(people.stamp_ns);
  out.u8(static_cast<std::uint8_t>(people.people.size()));
  for (const hal::DetectedPerson& p : people.people) {
    out.f64(p.bearing_rad);
    out.f64(p.range_m);
    out.f64(p.p_gaze);
  }
}

bool decode(ByteReader& in, hal::DetectedPeople& people) {
  people.stamp_ns = in.i64();
  const std::uint8_t n = in.u8();
  if (n > hal::DetectedPeople::kMaxPeople) return false;
  people.people.clear();
  for (std::uint8_t k = 0; k < n; ++k) {
    hal::DetectedPerson p;
    p.bearing_rad = in.f64();
    p.range_m = in.f64();
    p.p_gaze = in.f64();
    (void)people.people.try_push_back(p);  // within the capacity checked above
  }
  return in.ok();
}

void encode(ByteWriter& out, const hal::CameraIntrinsics& k) {
  out.f32(k.fx_px);
  out.f32(k.fy_px);
  out.f32(k.cx_px);
  out.f32(k.cy_px);
  out.u16(k.width_px);
  out.u16(k.height_px);
}

hal::CameraIntrinsics decode_intrinsics(ByteReader& in) {
  hal::CameraIntrinsics k;
  k.fx_px = in.f32();
  k.fy_px = in.f32();
  k.cx_px = in.f32();
  k.cy_px = in.f32();
  k.width_px = in.u16();
  k.height_px = in.u16();
  return k;
}

void encode_frame_header(ByteWriter& out, const hal::RgbdFrame& frame) {
  out.i64(frame.stamp_ns);
  out.u32(frame.sequence);
  encode(out, frame.intrinsics);
}

void decode_frame_header(ByteReader& in, hal::RgbdFrame& frame) {
  frame.stamp_ns = in.i64();
  frame.sequence = in.u32();
  frame.intrinsics = decode_intrinsics(in);
}

void encode(ByteWriter& out, const hal::VelocityCommand& cmd) {
  out.f32(cmd.vx_mps);
  out.f32(cmd.vy_mps);
  out.f32(cmd.wz_radps);
  out.i64(cmd.stamp_ns);
}

hal::VelocityCommand decode_command(ByteReader& in) {
  hal::VelocityCommand cmd;
  cmd.vx_mps = in.f32();
  cmd.vy_mps = in.f32();
  cmd.wz_radps = in.f32();
  cmd.stamp_ns = in.i64();
  return cmd;
}

}  // namespace socnav::firmware
