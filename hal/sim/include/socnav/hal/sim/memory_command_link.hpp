#pragma once
// The command link in memory, for runs on a virtual clock: the simulator (or a test) posts
// command lines as if they had come over the network, and reads the replies the loop sent. The
// loop sees the same hal::CommandLink as over UDP.
#include <array>
#include <cstring>
#include <string_view>

#include "socnav/hal/command_link.hpp"
#include "socnav/hal/fixed_string.hpp"
#include "socnav/hal/ring_buffer.hpp"

namespace socnav::hal::sim {

class MemoryCommandLink final : public CommandLink {
 public:
  static constexpr std::size_t kMaxMessageBytes = 4096;
  using Message = FixedString<kMaxMessageBytes>;
  static constexpr LinkPeer kOperator{0x7F000001u, 1};  // 127.0.0.1, as a local client

  // Queues a line for the loop; false when the queue is full.
  bool post(std::string_view line) {
    if (inbox_.full()) return false;
    Message m;
    m.assign(line);
    return inbox_.push(m);
  }

  LinkReceive receive(std::span<char> buffer, std::size_t& length, LinkPeer& from) override {
    length = 0;
    Message m;
    if (!inbox_.pop(m)) return LinkReceive::kNone;
    from = kOperator;
    length = m.size() < buffer.size() ? m.size() : buffer.size();
    std::memcpy(buffer.data(), m.c_str(), length);
    return m.size() > buffer.size() ? LinkReceive::kOversized : LinkReceive::kMessage;
  }
  bool send(const LinkPeer&, std::span<const char> message) override {
    Message m;
    m.assign(std::string_view(message.data(), message.size()));
    (void)outbox_.push(m);  // full: the oldest reply goes
    return true;
  }
  bool loopback_only() const override { return loopback_only_; }
  // As if bound to an address other machines reach (the secret is then required).
  void set_loopback_only(bool loopback_only) { loopback_only_ = loopback_only; }

  // The oldest reply the loop sent and nobody has read; false when none.
  bool take_reply(Message& out) { return outbox_.pop(out); }
  void clear() {
    inbox_.clear();
    outbox_.clear();
  }

 private:
  bool loopback_only_ = true;
  RingBuffer<Message, 16> inbox_;
  RingBuffer<Message, 16> outbox_;
};

}  // namespace socnav::hal::sim
