#include "socnav/firmware/command.hpp"

#include <charconv>
#include <cmath>
#include <cstdarg>

namespace socnav::firmware {

const char* to_string(CommandKind kind) {
  switch (kind) {
    case CommandKind::kGoal:
      return "goal";
    case CommandKind::kCancel:
      return "cancel";
    case CommandKind::kStop:
      return "stop";
    case CommandKind::kResume:
      return "resume";
    case CommandKind::kSetPose:
      return "set_pose";
    case CommandKind::kStatus:
      return "status";
    case CommandKind::kWatch:
      return "watch";
    case CommandKind::kRecord:
      return "record";
    case CommandKind::kLocalise:
      return "localise";
  }
  return "?";
}

namespace {

constexpr CommandKind kKinds[] = {
    CommandKind::kGoal,   CommandKind::kCancel,  CommandKind::kStop,
    CommandKind::kResume, CommandKind::kSetPose, CommandKind::kStatus,
    CommandKind::kWatch,  CommandKind::kRecord,  CommandKind::kLocalise};

// A cursor over the line; each reader reports the first problem into `parse`.
class Reader {
 public:
  Reader(std::string_view text, CommandParse& parse) : text_(text), parse_(parse) {}

  void skip_space() {
    while (at_ < text_.size() &&
           (text_[at_] == ' ' || text_[at_] == '\t' || text_[at_] == '\r' || text_[at_] == '\n')) {
      ++at_;
    }
  }
  bool done() const { return at_ >= text_.size(); }
  bool peek(char c) {
    skip_space();
    return at_ < text_.size() && text_[at_] == c;
  }
  bool expect(char c) {
    if (peek(c)) {
      ++at_;
      return true;
    }
    return fail("expected '%c' at byte %zu", c, at_);
  }
  // A string without escapes other than \" and \\ (keys and command names need none).
  template <std::size_t N>
  bool string(hal::FixedString<N>& out) {
    if (!expect('"')) return false;
    char chars[N];
    std::size_t n = 0;
    while (at_ < text_.size() && text_[at_] != '"') {
      char c = text_[at_++];
      if (c == '\\') {
        if (at_ >= text_.size() || (text_[at_] != '"' && text_[at_] != '\\')) {
          return fail("unsupported escape at byte %zu", at_);
        }
        c = text_[at_++];
      }
      if (static_cast<unsigned char>(c) < 0x20)
        return fail("control character at byte %zu", at_ - 1);
      if (n + 1 >= N) return fail("string longer than %zu characters at byte %zu", N - 1, at_);
      chars[n++] = c;
    }
    if (at_ >= text_.size()) return fail("unterminated string");
    ++at_;
    out.assign(std::string_view(chars, n));
    return true;
  }
  bool number(double& out) {
    skip_space();
    const char* first = text_.data() + at_;
    const char* last = text_.data() + text_.size();
    const auto [end, ec] = std::from_chars(first, last, out);
    if (ec != std::errc() || end == first || !std::isfinite(out)) {
      return fail("expected a number at byte %zu", at_);
    }
    at_ += static_cast<std::size_t>(end - first);
    return true;
  }
  bool integer(std::int64_t& out) {
    skip_space();
    const char* first = text_.data() + at_;
    const char* last = text_.data() + text_.size();
    const auto [end, ec] = std::from_chars(first, last, out);
    if (ec != std::errc() || end == first ||
        (end < last && (*end == '.' || *end == 'e' || *end == 'E'))) {
      return fail("expected a whole number at byte %zu", at_);
    }
    at_ += static_cast<std::size_t>(end - first);
    return true;
  }
  __attribute__((format(printf, 2, 3))) bool fail(const char* fmt, ...) {
    if (parse_.error == CommandError::kNone) {
      parse_.error = CommandError::kMalformed;
      va_list args;
      va_start(args, fmt);
      parse_.message.vformat(fmt, args);
      va_end(args);
    }
    return false;
  }

 private:
  std::string_view text_;
  CommandParse& parse_;
  std::size_t at_ = 0;
};

}  // namespace

CommandParse parse_command(std::string_view line, Command& out) {
  CommandParse parse;
  out = Command{};
  Reader r(line, parse);
  if (!r.expect('{')) return parse;
  hal::FixedString<33> cmd;
  bool has_cmd = false, has_x = false, has_y = false;
  if (!r.peek('}')) {
    do {
      hal::FixedString<33> key;
      if (!r.string(key) || !r.expect(':')) return parse;
      bool ok = true;
      if (key == "cmd") {
        ok = r.string(cmd);
        has_cmd = true;
      } else if (key == "x") {
        ok = r.number(out.x_m);
        has_x = true;
      } else if (key == "y") {
        ok = r.number(out.y_m);
        has_y = true;
      } else if (key == "yaw") {
        ok = r.number(out.yaw_rad);
        out.has_yaw = true;
      } else if (key == "id") {
        ok = r.integer(out.id);
        out.has_id = ok;
      } else if (key == "secret") {
        ok = r.string(out.secret);
        out.has_secret = true;
      } else {
        r.fail("unknown field '%s' (known: cmd, x, y, yaw, id, secret)", key.c_str());
        return parse;
      }
      if (!ok) return parse;
      if (!r.peek(',')) break;
      r.expect(',');
    } while (true);
  }
  if (!r.expect('}')) return parse;
  r.skip_space();
  if (!r.done()) {
    r.fail("text after the object");
    return parse;
  }
  if (!has_cmd) {
    r.fail("no \"cmd\" field");
    return parse;
  }
  bool known = false;
  for (const CommandKind k : kKinds) {
    if (cmd == to_string(k)) {
      out.kind = k;
      known = true;
    }
  }
  if (!known) {
    parse.error = CommandError::kUnknownCommand;
    parse.message.format(
        "unknown command '%s' (known: goal, cancel, stop, resume, set_pose, "
        "status, watch)",
        cmd.c_str());
    return parse;
  }
  const bool needs_position = out.kind == CommandKind::kGoal || out.kind == CommandKind::kSetPose;
  if (needs_position && (!has_x || !has_y)) {
    r.fail("%s needs numbers \"x\" and \"y\" (metres, in the map frame)", cmd.c_str());
  } else if (!needs_position && (has_x || has_y || out.has_yaw)) {
    r.fail("%s takes no position", cmd.c_str());
  } else if (out.has_yaw && std::abs(out.yaw_rad) > 4.0 * 3.14159265358979) {
    r.fail("yaw %.3f rad is out of range", out.yaw_rad);
  }
  return parse;
}

}  // namespace socnav::firmware
