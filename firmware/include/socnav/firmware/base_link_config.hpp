#pragma once
// The CANopen base's settings as the configuration gives them (devices.base.*), for socnav_fw's
// base on the robot and socnav_sim's base behind the simulated drives alike.
#include "socnav/drivers/base/canopen_base.hpp"
#include "socnav/firmware/config.hpp"

namespace socnav::firmware {

drivers::base::CanopenBaseConfig canopen_base_config(const Config& config);

}  // namespace socnav::firmware
