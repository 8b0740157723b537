// Names of the HAL's enumerations, for reports and messages.
#include <cstdarg>
#include <cstdio>

#include "socnav/hal/device_health.hpp"
#include "socnav/hal/event_log.hpp"
#include "socnav/hal/result.hpp"

namespace socnav::hal {

const char* to_string(DeviceState state) {
  switch (state) {
    case DeviceState::kNotStarted:
      return "not-started";
    case DeviceState::kOk:
      return "ok";
    case DeviceState::kStale:
      return "stale";
    case DeviceState::kFault:
      return "fault";
    case DeviceState::kDisconnected:
      return "disconnected";
  }
  return "?";
}

const char* to_string(ErrorCode code) {
  switch (code) {
    case ErrorCode::kInvalidArgument:
      return "invalid argument";
    case ErrorCode::kParseError:
      return "parse error";
    case ErrorCode::kNotFound:
      return "not found";
    case ErrorCode::kUnavailable:
      return "unavailable";
    case ErrorCode::kCapacity:
      return "capacity exceeded";
    case ErrorCode::kIo:
      return "i/o error";
    case ErrorCode::kTimeout:
      return "timeout";
  }
  return "?";
}

const char* to_string(Severity severity) {
  switch (severity) {
    case Severity::kInfo:
      return "info";
    case Severity::kWarning:
      return "warning";
    case Severity::kError:
      return "error";
  }
  return "?";
}

Error Error::make(ErrorCode code, const char* fmt, ...) {
  Error error;
  error.code = code;
  va_list args;
  va_start(args, fmt);
  error.message.vformat(fmt, args);
  va_end(args);
  return error;
}

}  // namespace socnav::hal
