#include "socnav/drivers/hokuyo/scip_reply.hpp"

#include "socnav/drivers/hokuyo/scip_codec.hpp"

namespace socnav::drivers::hokuyo {

ReplyParse parse_reply(std::string_view block, ScipReply& out) {
  out = ScipReply{};
  std::size_t pos = 0;
  const auto next_line = [&](std::string_view& line) {
    if (pos > block.size()) return false;
    const std::size_t lf = block.find('\n', pos);
    const std::size_t end = lf == std::string_view::npos ? block.size() : lf;
    line = block.substr(pos, end - pos);
    pos = end + 1;
    return true;
  };
  std::string_view status;
  if (!next_line(out.echo) || !next_line(status)) return ReplyParse::kNoStatus;
  if (status.size() == 3) {
    out.status = status.substr(0, 2);
    out.status_checksum_ok = line_checksum_ok(status);
  } else if (status.size() == 1) {
    out.status = status;
    out.status_checksum_ok = true;  // no checksum to check
  } else {
    return ReplyParse::kNoStatus;
  }
  std::string_view line;
  while (pos <= block.size() && next_line(line)) {
    if (out.line_count == ScipReply::kMaxLines) return ReplyParse::kTooManyLines;
    out.lines[out.line_count++] = line;
  }
  return ReplyParse::kOk;
}

}  // namespace socnav::drivers::hokuyo
