#pragma once
// One SCIP 2.0 reply, split into its lines: the echo of the command, the status, and the payload
// lines; a reply ends with an empty line. The views point into the buffer the reply was framed in.
#include <array>
#include <cstdint>
#include <string_view>

namespace socnav::drivers::hokuyo {

struct ScipReply {
  // Enough for an ME reply of 1081 steps (6 characters each: 102 lines of 64) and the header.
  static constexpr std::uint32_t kMaxLines = 128;

  std::string_view echo;    // the command as sent, with its ";tag" if any
  std::string_view status;  // the two status characters ("00", "99", ...); empty when malformed
  bool status_checksum_ok = false;
  std::array<std::string_view, kMaxLines> lines{};  // payload lines, each with its checksum
  std::uint32_t line_count = 0;

  std::string_view command() const { return echo.substr(0, 2); }
  // The echo without its tag.
  std::string_view echo_command() const { return echo.substr(0, echo.find(';')); }
  bool status_is(std::string_view code) const { return status_checksum_ok && status == code; }
};

enum class ReplyParse : std::uint8_t { kOk, kNoStatus, kTooManyLines };

// Splits `block` (a reply without its final empty line: lines separated by LF) into `out`. The
// status line is two characters and a checksum; SCIP 1.1 devices answer the "SCIP2.0" command
// with a single character, which is accepted as a status without one.
ReplyParse parse_reply(std::string_view block, ScipReply& out);

}  // namespace socnav::drivers::hokuyo
