#pragma once
// The operator's commands, one JSON object a line (README, "The command channel"):
//   {"cmd":"goal","x":3.5,"y":1.0,"yaw":1.57,"id":7}   yaw and id optional
//   {"cmd":"cancel"} {"cmd":"stop"} {"cmd":"resume"} {"cmd":"status"} {"cmd":"watch"}
//   {"cmd":"record"}   writes the flight recording (socnav_fw, between cycles)
//   {"cmd":"set_pose","x":0,"y":1,"yaw":0}
//   {"cmd":"localise"} global localisation: the particles spread over the map's free space
// plus "secret" when the channel is reachable from other machines. Parsed without the heap: the
// object is flat, its keys are known, its values are numbers or short strings.
#include <cstdint>
#include <string_view>

#include "socnav/hal/fixed_string.hpp"

namespace socnav::firmware {

enum class CommandKind : std::uint8_t {
  kGoal,
  kCancel,
  kStop,
  kResume,
  kSetPose,
  kStatus,
  kWatch,
  kRecord,
  kLocalise
};
const char* to_string(CommandKind kind);

struct Command {
  CommandKind kind = CommandKind::kStatus;
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
  bool has_yaw = false;
  std::int64_t id = 0;  // echoed in the reply
  bool has_id = false;
  hal::FixedString<65> secret;
  bool has_secret = false;
};

enum class CommandError : std::uint8_t {
  kNone,
  kMalformed,       // not a flat JSON object of known fields with the right types
  kUnknownCommand,  // "cmd" names no command
};

struct CommandParse {
  CommandError error = CommandError::kNone;
  hal::FixedString<128> message;
  bool ok() const { return error == CommandError::kNone; }
};

// Parses one line (a trailing newline is allowed). `out.id` is set as soon as it is read, so an
// error reply can echo it.
CommandParse parse_command(std::string_view line, Command& out);

}  // namespace socnav::firmware
