#pragma once
// How a device is doing, as every HAL device reports it. Health is data for the supervisor, never
// an exception or an abort: a sensor that misbehaves is a warning event and a safe reaction.
#include <cstdint>

namespace socnav::hal {

enum class DeviceState : std::uint8_t {
  kNotStarted,    // init() not called or failed
  kOk,            // data flows
  kStale,         // connected, but no new data within its timeout
  kFault,         // the device reports an error (status code, checksum, EMCY, ...)
  kDisconnected,  // link lost; the driver is reconnecting
};

const char* to_string(DeviceState state);

struct DeviceHealth {
  DeviceState state = DeviceState::kNotStarted;
  std::uint32_t error_count = 0;  // errors since start (checksums, timeouts, bad frames)
  std::uint32_t reconnect_count = 0;
  std::int32_t last_error_code = 0;  // device-specific code of the last error, 0 if none

  bool ok() const { return state == DeviceState::kOk; }
};

// Result of asking a device for its latest sample.
enum class ReadResult : std::uint8_t {
  kNew,          // a sample newer than the one returned last time was copied out
  kNoNewData,    // nothing new since the last call; the output was not touched
  kUnavailable,  // the device is not delivering (see health())
};

}  // namespace socnav::hal
