#pragma once
// The operator's command and telemetry channel, serviced by the loop without blocking and with
// bounded work: each cycle it reads at most kMaxMessagesPerCycle messages (a flood beyond them
// waits in, and overflows, the link's own buffer), carries out at most kMaxCommandsPerCycle of
// them and refuses the rest as a flood. Every message gets a reply: the command's result, or an
// error naming the problem (malformed, unknown command, oversized, no or wrong secret, flood,
// refused by the robot). Telemetry goes to the peers that asked to watch, at a configured rate.
// All buffers are members: no heap.
#include <array>
#include <cstdint>
#include <string_view>

#include "socnav/firmware/command.hpp"
#include "socnav/firmware/config.hpp"
#include "socnav/firmware/json_writer.hpp"
#include "socnav/hal/command_link.hpp"
#include "socnav/hal/fixed_string.hpp"
#include "socnav/hal/time.hpp"

namespace socnav::firmware {

// What carries the commands out and describes the robot: the firmware.
class CommandTarget {
 public:
  virtual ~CommandTarget() = default;
  // Carries out goal, cancel, stop, resume or set_pose. On refusal returns false and says why in
  // `refusal`, the robot's state unchanged. May add fields to the reply.
  virtual bool execute(const Command& command, hal::TimeNs now_ns, JsonWriter& reply,
                       hal::FixedString<256>& refusal) = 0;
  // The robot's state: pose, goal, action, people, supervisor, deadlines (status and telemetry).
  virtual void write_status(JsonWriter& out, hal::TimeNs now_ns) const = 0;
};

struct CommandCounters {
  std::uint64_t received = 0;  // messages read from the link
  std::uint64_t executed = 0;  // commands carried out
  std::uint64_t malformed = 0;
  std::uint64_t unknown = 0;
  std::uint64_t oversized = 0;
  std::uint64_t unauthenticated = 0;
  std::uint64_t flood = 0;
  std::uint64_t refused = 0;  // well-formed, but the robot said no (a goal in an obstacle, ...)
  std::uint64_t send_failures = 0;  // replies or telemetry the link could not take
  std::uint64_t telemetry_sent = 0;

  std::uint64_t errors() const {
    return malformed + unknown + oversized + unauthenticated + flood + refused;
  }
};

// The counters as the status and the report show them: a "commands" object.
void write_command_counters(const CommandCounters& counters, JsonWriter& out);

class CommandChannel {
 public:
  static constexpr std::size_t kMaxLineBytes = 1024;
  static constexpr std::size_t kMaxMessagesPerCycle = 16;
  static constexpr std::size_t kMaxCommandsPerCycle = 4;
  static constexpr std::size_t kMaxWatchers = 4;
  static constexpr std::size_t kMaxReplyBytes = 4096;
  // A watcher renews its watch within this, or is dropped.
  static constexpr std::uint32_t kWatchLeaseMs = 10'000;

  // `link` may be null: no channel. The config's secret and telemetry period (its address and
  // port are the link's).
  void configure(hal::CommandLink* link, const CommandConfig& config);
  void reset();  // clears watchers and counters
  bool connected() const { return link_ != nullptr; }
  // Off loopback every command must carry the secret.
  bool secret_required() const { return link_ != nullptr && !link_->loopback_only(); }

  // Reads and answers this cycle's messages (the sense stage).
  void service(CommandTarget& target, hal::TimeNs now_ns);
  // Sends telemetry to the watchers when it is due (the report stage).
  void publish(const CommandTarget& target, hal::TimeNs now_ns);

  const CommandCounters& counters() const { return counters_; }
  std::size_t watchers() const { return watchers_used_; }

 private:
  struct Watcher {
    hal::LinkPeer peer;
    hal::TimeNs lease_end_ns = 0;
    bool used = false;
  };

  void handle(std::string_view line, const hal::LinkPeer& from, bool carry_out,
              CommandTarget& target, hal::TimeNs now_ns);
  bool watch(const hal::LinkPeer& peer, hal::TimeNs now_ns);
  void reply_error(const hal::LinkPeer& to, const Command* command, const char* error,
                   std::string_view message);
  void send(const hal::LinkPeer& to, const JsonWriter& writer);
  bool secret_matches(const Command& command) const;

  hal::CommandLink* link_ = nullptr;
  CommandConfig config_;
  CommandCounters counters_;
  std::array<Watcher, kMaxWatchers> watchers_{};
  std::size_t watchers_used_ = 0;
  hal::TimeNs next_telemetry_ns_ = 0;
  std::array<char, kMaxLineBytes> line_{};
  std::array<char, kMaxReplyBytes> reply_{};
};

}  // namespace socnav::firmware
