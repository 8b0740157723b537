#include "socnav/drivers/base/sdo_sequence.hpp"

#include "socnav/drivers/base/canopen_frames.hpp"

namespace socnav::drivers::base {

void SdoSequence::start(std::uint8_t node, std::span<const SdoWrite> writes,
                        hal::TimeNs timeout_ns) {
  node_ = node;
  writes_ = writes;
  timeout_ns_ = timeout_ns;
  next_ = 0;
  in_flight_ = false;
  trying_ = false;
  failure_.assign("");
  state_ = writes.empty() ? State::kDone : State::kRunning;
}

void SdoSequence::service(CanPort& port, hal::TimeNs now_ns) {
  if (state_ != State::kRunning) return;
  if (in_flight_) {
    if (now_ns - sent_ns_ > timeout_ns_) fail("no reply within the SDO timeout", 0);
    return;
  }
  if (!trying_) {
    trying_ = true;
    sent_ns_ = now_ns;
  }
  const SdoWrite& w = writes_[next_];
  const CanFrame request = w.check ? sdo_read_frame(node_, w.index, w.sub)
                                   : sdo_write_frame(node_, w.index, w.sub, w.value, w.size);
  if (port.send(request)) {
    in_flight_ = true;
    trying_ = false;
    sent_ns_ = now_ns;
  } else if (now_ns - sent_ns_ > timeout_ns_) {
    fail("the bus refused the request (transmit queue full)", 0);  // tried again until then
  }
}

bool SdoSequence::note(const CanFrame& frame) {
  if (state_ != State::kRunning) return false;
  const std::optional<SdoReply> reply = decode_sdo_reply(frame, node_);
  if (!reply) return false;
  const SdoWrite& w = writes_[next_];
  if (!in_flight_ || reply->index != w.index || reply->sub != w.sub) return true;  // stale
  in_flight_ = false;
  const SdoReply::Kind expected = w.check ? SdoReply::Kind::kRead : SdoReply::Kind::kWritten;
  if (reply->kind == SdoReply::Kind::kAborted) {
    fail(sdo_abort_text(reply->abort_code), reply->abort_code);
  } else if (reply->kind != expected) {
    fail(w.check ? "a download reply to an upload" : "an upload reply to a download", 0);
  } else if (w.check && reply->value != w.value) {
    failure_.format("node %u: 0x%04X:%02X reads %u, not %u as set", node_, w.index, w.sub,
                    reply->value, w.value);
    state_ = State::kFailed;
  } else if (++next_ == writes_.size()) {
    state_ = State::kDone;
  }
  return true;
}

void SdoSequence::fail(const char* reason, std::uint32_t code) {
  const SdoWrite& w = writes_[next_];
  const char* what = w.check ? "read" : "write";
  if (code != 0) {
    failure_.format("node %u: SDO %s 0x%04X:%02X aborted: %s (0x%08X)", node_, what, w.index, w.sub,
                    reason, code);
  } else {
    failure_.format("node %u: SDO %s 0x%04X:%02X: %s", node_, what, w.index, w.sub, reason);
  }
  state_ = State::kFailed;
  in_flight_ = false;
  trying_ = false;
}

}  // namespace socnav::drivers::base
