#include "socnav/firmware/base_link_config.hpp"

namespace socnav::firmware {

drivers::base::CanopenBaseConfig canopen_base_config(const Config& config) {
  const DeviceConfig& d = config.devices;
  drivers::base::CanopenBaseConfig b;
  // node_id is at most 125 (the schema's bound), so the three ids stay CANopen ids.
  const auto first = static_cast<std::uint8_t>(d.base_node_id);
  b.nodes = {first, static_cast<std::uint8_t>(first + 1), static_cast<std::uint8_t>(first + 2)};
  b.geometry.wheel_radius_m = d.base_wheel_radius_m;
  b.geometry.caster_offset_m = d.base_caster_offset_m;
  b.geometry.tread_m = d.base_tread_m;
  b.geometry.wheel_limit_radps = d.base_wheel_limit_radps;
  b.geometry.roll_limit_radps = d.base_roll_limit_radps;
  b.counts_per_rad = d.base_counts_per_rad;
  b.mode = static_cast<std::int8_t>(d.base_mode);
  b.accel_mps2 = d.base_accel_mps2;
  b.yaw_accel_radps2 = d.base_yaw_accel_radps2;
  b.wheel_accel_radps2 = d.base_wheel_accel_radps2;
  b.roll_accel_radps2 = d.base_roll_accel_radps2;
  b.heartbeat_ms = static_cast<std::uint16_t>(d.base_heartbeat_ms);
  b.heartbeat_timeout_ns = hal::ms_to_ns(d.base_heartbeat_timeout_ms);
  b.command_timeout_ns = hal::ms_to_ns(d.base_command_timeout_ms);
  b.cycle_ns = hal::us_to_ns(config.loop.period_us);
  return b;
}

}  // namespace socnav::firmware
