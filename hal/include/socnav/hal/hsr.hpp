#pragma once
// The robot's own figures, once, for every layer's defaults: a Toyota HSR-class base as the
// paper drove it (PROTOCOLS.md, "HSR"). The configuration may change each (robot.*); code that
// needs a default takes it from here.
namespace socnav::hal::hsr {

inline constexpr double kMaxSpeedMps = 0.22;      // the paper's speed (its navigation allows 0.3)
inline constexpr double kMaxYawRateRadps = 1.5;   // HSR navigation's limit
inline constexpr double kBaseRadiusM = 0.215;     // the base is 0.43 m across
inline constexpr double kLidarForwardM = 0.1675;  // base_range_sensor_link, ahead of the centre

}  // namespace socnav::hal::hsr
