#include "socnav/firmware/command_channel.hpp"

namespace socnav::firmware {

void write_command_counters(const CommandCounters& c, JsonWriter& out) {
  out.begin_object("commands");
  out.value("received", c.received);
  out.value("executed", c.executed);
  out.value("errors", c.errors());
  out.value("malformed", c.malformed);
  out.value("unknown", c.unknown);
  out.value("oversized", c.oversized);
  out.value("unauthenticated", c.unauthenticated);
  out.value("flood", c.flood);
  out.value("refused", c.refused);
  out.value("send_failures", c.send_failures);
  out.value("telemetry_sent", c.telemetry_sent);
  out.end_object();
}

void CommandChannel::configure(hal::CommandLink* link, const CommandConfig& config) {
  link_ = link;
  config_ = config;
  reset();
}

void CommandChannel::reset() {
  counters_ = CommandCounters{};
  watchers_ = {};
  watchers_used_ = 0;
  next_telemetry_ns_ = 0;
}

void CommandChannel::service(CommandTarget& target, hal::TimeNs now_ns) {
  if (link_ == nullptr) return;
  std::size_t carried_out = 0;
  for (std::size_t n = 0; n < kMaxMessagesPerCycle; ++n) {
    std::size_t length = 0;
    hal::LinkPeer from;
    const hal::LinkReceive got = link_->receive(line_, length, from);
    if (got == hal::LinkReceive::kNone) break;
    ++counters_.received;
    if (got == hal::LinkReceive::kOversized) {
      ++counters_.oversized;
      hal::FixedString<96> why;
      why.format("a line is at most %zu bytes", kMaxLineBytes);
      reply_error(from, nullptr, "oversized", why.view());
      continue;
    }
    const bool carry_out = carried_out < kMaxCommandsPerCycle;
    handle(std::string_view(line_.data(), length), from, carry_out, target, now_ns);
    if (carry_out) ++carried_out;
  }
}

bool CommandChannel::secret_matches(const Command& command) const {
  if (config_.secret.empty() && !secret_required()) return true;
  if (!command.has_secret || config_.secret.empty()) return false;
  // The same time for any wrong secret of the same length.
  const std::string_view want = config_.secret.view(), got = command.secret.view();
  unsigned diff = want.size() == got.size() ? 0u : 1u;
  for (std::size_t i = 0; i < want.size(); ++i) {
    diff |= static_cast<unsigned char>(want[i]) ^
            static_cast<unsigned char>(i < got.size() ? got[i] : 0);
  }
  return diff == 0;
}

void CommandChannel::handle(std::string_view line, const hal::LinkPeer& from, bool carry_out,
                            CommandTarget& target, hal::TimeNs now_ns) {
  Command command;
  const CommandParse parse = parse_command(line, command);
  if (!parse.ok()) {
    const bool unknown = parse.error == CommandError::kUnknownCommand;
    ++(unknown ? counters_.unknown : counters_.malformed);
    reply_error(from, &command, unknown ? "unknown_command" : "malformed", parse.message.view());
    return;
  }
  if (!secret_matches(command)) {
    ++counters_.unauthenticated;
    reply_error(from, &command, "unauthenticated",
                command.has_secret ? "wrong secret" : "this channel needs \"secret\"");
    return;
  }
  if (!carry_out) {
    ++counters_.flood;
    hal::FixedString<96> why;
    why.format("at most %zu commands a cycle", kMaxCommandsPerCycle);
    reply_error(from, &command, "flood", why.view());
    return;
  }
  JsonWriter reply(reply_);
  reply.begin_object();
  reply.value("ok", true);
  if (command.has_id) reply.value("id", command.id);
  reply.value("cmd", to_string(command.kind));
  switch (command.kind) {
    case CommandKind::kStatus:
      target.write_status(reply, now_ns);
      break;
    case CommandKind::kWatch:
      if (!watch(from, now_ns)) {
        ++counters_.refused;
        hal::FixedString<96> why;
        why.format("%zu peers watch already", kMaxWatchers);
        reply_error(from, &command, "refused", why.view());
        return;
      }
      reply.value("lease_s", hal::ns_to_s(hal::ms_to_ns(kWatchLeaseMs)));
      break;
    default: {
      hal::FixedString<256> refusal;
      if (!target.execute(command, now_ns, reply, refusal)) {
        ++counters_.refused;
        reply_error(from, &command, "refused", refusal.view());
        return;
      }
    }
  }
  reply.end_object();
  reply.finish();  // line-delimited: each message ends with a newline
  ++counters_.executed;
  send(from, reply);
}

bool CommandChannel::watch(const hal::LinkPeer& peer, hal::TimeNs now_ns) {
  Watcher* free_slot = nullptr;
  for (Watcher& w : watchers_) {
    if (w.used && w.peer == peer) {
      w.lease_end_ns = now_ns + hal::ms_to_ns(kWatchLeaseMs);
      return true;
    }
    if (!w.used && free_slot == nullptr) free_slot = &w;
  }
  if (free_slot == nullptr) return false;
  *free_slot = Watcher{peer, now_ns + hal::ms_to_ns(kWatchLeaseMs), true};
  ++watchers_used_;
  return true;
}

void CommandChannel::publish(const CommandTarget& target, hal::TimeNs now_ns) {
  if (link_ == nullptr || config_.telemetry_period_ms == 0 || watchers_used_ == 0) return;
  if (now_ns < next_telemetry_ns_) return;
  next_telemetry_ns_ = now_ns + hal::ms_to_ns(config_.telemetry_period_ms);
  JsonWriter telemetry(reply_);
  telemetry.begin_object();
  telemetry.value("type", "telemetry");
  target.write_status(telemetry, now_ns);
  telemetry.end_object();
  telemetry.finish();
  for (Watcher& w : watchers_) {
    if (!w.used) continue;
    if (now_ns > w.lease_end_ns) {  // the watcher stopped renewing: gone
      w.used = false;
      --watchers_used_;
      continue;
    }
    send(w.peer, telemetry);
    ++counters_.telemetry_sent;
  }
}

void CommandChannel::reply_error(const hal::LinkPeer& to, const Command* command, const char* error,
                                 std::string_view message) {
  JsonWriter reply(reply_);
  reply.begin_object();
  reply.value("ok", false);
  if (command != nullptr && command->has_id) reply.value("id", command->id);
  reply.value("error", error);
  reply.value("message", message);
  reply.end_object();
  reply.finish();
  send(to, reply);
}

void CommandChannel::send(const hal::LinkPeer& to, const JsonWriter& writer) {
  // A reply too long for its buffer would be cut mid-object: send a short error instead, so a
  // client never sees broken JSON.
  static constexpr std::string_view kTooLong =
      "{\"ok\":false,\"error\":\"internal\",\"message\":\"reply longer than the buffer\"}\n";
  const std::string_view text = writer.overflowed() ? kTooLong : writer.text();
  if (!link_->send(to, {text.data(), text.size()})) ++counters_.send_failures;
}

}  // namespace socnav::firmware
