#pragma once
// The report's `base` block: how commands reach the base (`link`: canopen, direct, none), and,
// through CANopen, each drive's node id, CiA 402 state, heartbeat misses and last EMCY code, and
// the bus's error count. Both programs write it; the nodes list is empty off CANopen.
#include <string_view>

#include "socnav/drivers/base/canopen_base.hpp"
#include "socnav/firmware/json_writer.hpp"

namespace socnav::firmware {

// Opens the "base" object and writes the link's fields; the caller may add its own, then
// closes it with json.end_object().
void begin_base_block(JsonWriter& json, std::string_view link,
                      const drivers::base::CanopenBase* master);

}  // namespace socnav::firmware
