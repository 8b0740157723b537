#include "socnav/drivers/base/canopen_frames.hpp"

#include "socnav/drivers/base/can_bytes.hpp"

namespace socnav::drivers::base {
namespace {

// SDO command bytes (CiA 301, expedited transfers only).
constexpr std::uint8_t kDownloadExpedited = 0x23;  // | (4 - size) << 2, size indicated
constexpr std::uint8_t kDownloadReply = 0x60;
constexpr std::uint8_t kUploadRequest = 0x40;
constexpr std::uint8_t kUploadReplyExpedited = 0x43;  // | (4 - size) << 2
constexpr std::uint8_t kAbort = 0x80;

CanFrame frame(std::uint32_t id, std::uint8_t dlc) {
  CanFrame f;
  f.id = id;
  f.dlc = dlc;
  return f;
}

// The index and sub-index every SDO frame carries in bytes 1 to 3.
CanFrame sdo_frame(std::uint32_t id, std::uint8_t command, std::uint16_t index, std::uint8_t sub) {
  CanFrame f = frame(id, 8);
  f.data[0] = command;
  put_u16(f, 1, index);
  f.data[3] = sub;
  return f;
}

// An expedited frame carrying `size` (1 to 4) bytes of `value`: `command` is the size-indicated
// command byte for four bytes, and its n bits (3..2) say how many of the four are unused.
CanFrame sized_frame(std::uint32_t id, std::uint8_t command, std::uint16_t index, std::uint8_t sub,
                     std::uint32_t value, std::uint8_t size) {
  const std::uint8_t bytes = size < 1 ? 1 : size > 4 ? 4 : size;
  CanFrame f = sdo_frame(id, command | static_cast<std::uint8_t>((4 - bytes) << 2), index, sub);
  put_u32(f, 4, bytes == 4 ? value : value & ((1u << (8 * bytes)) - 1u));
  return f;
}

// The value of an expedited frame and its size from the command byte's s and n bits (0 when
// not indicated: all four bytes are taken).
std::uint32_t sized_value(const CanFrame& f, std::uint8_t& size) {
  const std::uint8_t command = f.data[0];
  const bool sized = (command & 0x01) != 0;
  size = sized ? static_cast<std::uint8_t>(4 - ((command >> 2) & 0x03)) : 0;
  const std::uint32_t raw = get_u32(f, 4);
  return size == 0 || size == 4 ? raw : raw & ((1u << (8 * size)) - 1u);
}

// The node of a frame whose identifier is `base` + node, or 0.
std::uint8_t node_of(const CanFrame& f, std::uint32_t base) {
  if ((f.id & (kCanExtendedFlag | kCanRemoteFlag | kCanErrorFlag)) != 0) return 0;
  const std::uint32_t node = f.id - base;
  return f.id > base && node <= kMaxNodeId ? static_cast<std::uint8_t>(node) : 0;
}

// A request or reply of node `node` (its identifier `base` + node), with its index and sub-index
// read; the caller reads the command byte.
template <typename Message>
std::optional<Message> sdo_message(const CanFrame& f, std::uint32_t base, std::uint8_t node) {
  if (node == 0 || node_of(f, base) != node || f.dlc != 8) return std::nullopt;
  Message m;
  m.index = get_u16(f, 1);
  m.sub = f.data[3];
  return m;
}

}  // namespace

CanFrame nmt_frame(NmtCommand command, std::uint8_t node) {
  CanFrame f = frame(kNmtId, 2);
  f.data[0] = static_cast<std::uint8_t>(command);
  f.data[1] = node;
  return f;
}

CanFrame sync_frame() {
  return frame(kSyncId, 0);
}

CanFrame sdo_write_frame(std::uint8_t node, std::uint16_t index, std::uint8_t sub,
                         std::uint32_t value, std::uint8_t size) {
  return sized_frame(kSdoRequestBase + node, kDownloadExpedited, index, sub, value, size);
}

CanFrame sdo_read_frame(std::uint8_t node, std::uint16_t index, std::uint8_t sub) {
  return sdo_frame(kSdoRequestBase + node, kUploadRequest, index, sub);
}

CanFrame sdo_abort_frame(std::uint8_t node, std::uint16_t index, std::uint8_t sub,
                         std::uint32_t code) {
  CanFrame f = sdo_frame(kSdoReplyBase + node, kAbort, index, sub);
  put_u32(f, 4, code);
  return f;
}

std::optional<SdoReply> decode_sdo_reply(const CanFrame& f, std::uint8_t node) {
  std::optional<SdoReply> r = sdo_message<SdoReply>(f, kSdoReplyBase, node);
  if (!r) return r;
  const std::uint8_t command = f.data[0];
  if (command == kDownloadReply) {
    r->kind = SdoReply::Kind::kWritten;
  } else if (command == kAbort) {
    r->kind = SdoReply::Kind::kAborted;
    r->abort_code = get_u32(f, 4);
  } else if ((command & 0xF2) == 0x42) {  // upload reply, expedited (e = 1); s gives n
    r->kind = SdoReply::Kind::kRead;
    r->value = sized_value(f, r->size);
  } else {
    return std::nullopt;  // segmented or block transfers: not used by this master
  }
  return r;
}

std::optional<SdoRequest> decode_sdo_request(const CanFrame& f, std::uint8_t node) {
  std::optional<SdoRequest> r = sdo_message<SdoRequest>(f, kSdoRequestBase, node);
  if (!r) return r;
  const std::uint8_t command = f.data[0];
  if (command == kUploadRequest) {
    r->kind = SdoRequest::Kind::kRead;
  } else if ((command & 0xF2) == 0x22) {  // download, expedited (e = 1); s gives n
    r->kind = SdoRequest::Kind::kWrite;
    r->value = sized_value(f, r->size);
  } else {
    return std::nullopt;  // segmented, block or abort: not served
  }
  return r;
}

CanFrame sdo_written_frame(std::uint8_t node, std::uint16_t index, std::uint8_t sub) {
  return sdo_frame(kSdoReplyBase + node, kDownloadReply, index, sub);
}

CanFrame sdo_read_reply_frame(std::uint8_t node, std::uint16_t index, std::uint8_t sub,
                              std::uint32_t value, std::uint8_t size) {
  return sized_frame(kSdoReplyBase + node, kUploadReplyExpedited, index, sub, value, size);
}

std::optional<NmtRequest> decode_nmt(const CanFrame& f) {
  if (f.id != kNmtId || f.dlc != 2 || f.data[1] > kMaxNodeId) return std::nullopt;
  switch (f.data[0]) {
    case 0x01:
    case 0x02:
    case 0x80:
    case 0x81:
    case 0x82:
      return NmtRequest{static_cast<NmtCommand>(f.data[0]), f.data[1]};
    default:
      return std::nullopt;
  }
}

const char* sdo_abort_text(std::uint32_t code) {
  switch (code) {
    case 0x05030000:
      return "toggle bit not alternated";
    case 0x05040000:
      return "SDO protocol timed out";
    case 0x05040001:
      return "command specifier not valid or unknown";
    case 0x05040005:
      return "out of memory";
    case 0x06010000:
      return "unsupported access to an object";
    case 0x06010001:
      return "attempt to read a write-only object";
    case 0x06010002:
      return "attempt to write a read-only object";
    case 0x06020000:
      return "object does not exist in the object dictionary";
    case 0x06040041:
      return "object cannot be mapped to the PDO";
    case 0x06040042:
      return "the mapped objects would exceed the PDO length";
    case 0x06040043:
      return "general parameter incompatibility";
    case 0x06040047:
      return "general internal incompatibility in the device";
    case 0x06060000:
      return "access failed due to a hardware error";
    case 0x06070010:
      return "data type does not match, length of service parameter does not match";
    case 0x06070012:
      return "data type does not match, length of service parameter too high";
    case 0x06070013:
      return "data type does not match, length of service parameter too low";
    case 0x06090011:
      return "sub-index does not exist";
    case 0x06090030:
      return "invalid value for parameter";
    case 0x06090031:
      return "value of parameter written too high";
    case 0x06090032:
      return "value of parameter written too low";
    case 0x08000000:
      return "general error";
    case 0x08000020:
      return "data cannot be transferred or stored to the application";
    case 0x08000021:
      return "data cannot be transferred or stored to the application because of local control";
    case 0x08000022:
      return "data cannot be transferred or stored to the application because of the present "
             "device state";
    default:
      return "unknown abort code";
  }
}

CanFrame heartbeat_frame(std::uint8_t node, NmtState state) {
  CanFrame f = frame(kHeartbeatBase + node, 1);
  f.data[0] = static_cast<std::uint8_t>(state);
  return f;
}

std::optional<Heartbeat> decode_heartbeat(const CanFrame& f) {
  const std::uint8_t node = node_of(f, kHeartbeatBase);
  if (node == 0 || f.dlc != 1) return std::nullopt;
  const std::uint8_t state = f.data[0] & 0x7F;  // bit 7 is the old node-guarding toggle
  switch (state) {
    case 0x00:
    case 0x04:
    case 0x05:
    case 0x7F:
      return Heartbeat{node, static_cast<NmtState>(state)};
    default:
      return std::nullopt;
  }
}

CanFrame emergency_frame(const Emergency& e) {
  CanFrame f = frame(kEmcyBase + e.node, 8);
  put_u16(f, 0, e.error_code);
  f.data[2] = e.error_register;
  for (int k = 0; k < 5; ++k) f.data[3 + k] = e.manufacturer[static_cast<std::size_t>(k)];
  return f;
}

std::optional<Emergency> decode_emergency(const CanFrame& f) {
  const std::uint8_t node = node_of(f, kEmcyBase);
  if (node == 0 || f.dlc != 8) return std::nullopt;
  Emergency e;
  e.node = node;
  e.error_code = get_u16(f, 0);
  e.error_register = f.data[2];
  for (int k = 0; k < 5; ++k) e.manufacturer[static_cast<std::size_t>(k)] = f.data[3 + k];
  return e;
}

}  // namespace socnav::drivers::base
