#pragma once
// The CANopen (CiA 301) frames a master of the base's drives sends and reads: NMT, SYNC, expedited
// SDO, heartbeat and EMCY. Pure encoding and decoding, no I/O: every byte layout is tested
// against worked bytes. Multi-byte values are little-endian on the bus.
#include <array>
#include <cstdint>
#include <optional>

#include "socnav/drivers/base/can_frame.hpp"

namespace socnav::drivers::base {

inline constexpr std::uint32_t kNmtId = 0x000;
inline constexpr std::uint32_t kSyncId = 0x080;
inline constexpr std::uint32_t kEmcyBase = 0x080;
inline constexpr std::uint32_t kTpdo1Base = 0x180;
inline constexpr std::uint32_t kRpdo1Base = 0x200;
inline constexpr std::uint32_t kSdoReplyBase = 0x580;
inline constexpr std::uint32_t kSdoRequestBase = 0x600;
inline constexpr std::uint32_t kHeartbeatBase = 0x700;
inline constexpr std::uint8_t kMaxNodeId = 127;

enum class NmtCommand : std::uint8_t {
  kStart = 0x01,
  kStop = 0x02,
  kPreOperational = 0x80,
  kResetNode = 0x81,
  kResetCommunication = 0x82,
};

// A node's state as its heartbeat (or boot-up message) gives it.
enum class NmtState : std::uint8_t {
  kBootUp = 0x00,
  kStopped = 0x04,
  kOperational = 0x05,
  kPreOperational = 0x7F,
};

// Node 0 addresses every node.
CanFrame nmt_frame(NmtCommand command, std::uint8_t node);
CanFrame sync_frame();

// An expedited download of `size` (1 to 4) bytes of `value` to object index:sub of `node`.
CanFrame sdo_write_frame(std::uint8_t node, std::uint16_t index, std::uint8_t sub,
                         std::uint32_t value, std::uint8_t size);
// An upload request for index:sub.
CanFrame sdo_read_frame(std::uint8_t node, std::uint16_t index, std::uint8_t sub);

struct SdoReply {
  enum class Kind : std::uint8_t { kWritten, kRead, kAborted };
  Kind kind = Kind::kWritten;
  std::uint16_t index = 0;
  std::uint8_t sub = 0;
  std::uint32_t value = 0;  // kRead: the value, zero-extended from `size` bytes
  std::uint8_t size = 0;    // kRead: 1 to 4 bytes, or 0 when the server did not say
  std::uint32_t abort_code = 0;
};
// `frame` as `node`'s reply to an expedited request; nothing when it is none (another node, a
// segmented transfer, a short frame or an unknown command byte).
std::optional<SdoReply> decode_sdo_reply(const CanFrame& frame, std::uint8_t node);
// The server's side of an expedited transfer: what a request asks, and the replies to it.
struct SdoRequest {
  enum class Kind : std::uint8_t { kWrite, kRead };
  Kind kind = Kind::kRead;
  std::uint16_t index = 0;
  std::uint8_t sub = 0;
  std::uint32_t value = 0;  // kWrite: the value, zero-extended from `size` bytes
  std::uint8_t size = 0;    // kWrite: 1 to 4 bytes, or 0 when the client did not say
};
// `frame` as an expedited request to `node`; nothing when it is none.
std::optional<SdoRequest> decode_sdo_request(const CanFrame& frame, std::uint8_t node);
CanFrame sdo_written_frame(std::uint8_t node, std::uint16_t index, std::uint8_t sub);
CanFrame sdo_read_reply_frame(std::uint8_t node, std::uint16_t index, std::uint8_t sub,
                              std::uint32_t value, std::uint8_t size);
CanFrame sdo_abort_frame(std::uint8_t node, std::uint16_t index, std::uint8_t sub,
                         std::uint32_t code);
// The CiA 301 meaning of an abort code, or "unknown abort code".
const char* sdo_abort_text(std::uint32_t code);

struct NmtRequest {
  NmtCommand command = NmtCommand::kStart;
  std::uint8_t node = 0;  // 0: every node
};
std::optional<NmtRequest> decode_nmt(const CanFrame& frame);

struct Heartbeat {
  std::uint8_t node = 0;
  NmtState state = NmtState::kBootUp;
};
CanFrame heartbeat_frame(std::uint8_t node, NmtState state);
std::optional<Heartbeat> decode_heartbeat(const CanFrame& frame);

struct Emergency {
  std::uint8_t node = 0;
  std::uint16_t error_code = 0;  // 0x0000: the error was reset
  std::uint8_t error_register = 0;
  std::array<std::uint8_t, 5> manufacturer{};
};
CanFrame emergency_frame(const Emergency& emergency);
std::optional<Emergency> decode_emergency(const CanFrame& frame);

// A PDO mapping entry (objects 0x1600.. / 0x1A00..): index, sub and length in bits.
constexpr std::uint32_t pdo_mapping_entry(std::uint16_t index, std::uint8_t sub,
                                          std::uint8_t bits) {
  return static_cast<std::uint32_t>(index) << 16 | static_cast<std::uint32_t>(sub) << 8 | bits;
}

}  // namespace socnav::drivers::base
