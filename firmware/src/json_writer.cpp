#include "socnav/firmware/json_writer.hpp"

#include <cinttypes>
#include <cmath>

namespace socnav::firmware {

void JsonWriter::prefix(std::string_view key) {
  if (depth_ > 0) {
    if (!first_[depth_]) std::fputc(',', out_);
    std::fputc('\n', out_);
    std::fprintf(out_, "%*s", 2 * depth_, "");
    first_[depth_] = false;
  }
  if (!key.empty()) {
    write_string(key);
    std::fputs(": ", out_);
  }
}

void JsonWriter::write_string(std::string_view s) {
  std::fputc('"', out_);
  for (const char c : s) {
    switch (c) {
      case '"': std::fputs("\\\"", out_); break;
      case '\\': std::fputs("\\\\", out_); break;
      case '\n': std::fputs("\\n", out_); break;
      case '\t': std::fputs("\\t", out_); break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          std::fprintf(out_, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
        } else {
          std::fputc(c, out_);
        }
    }
  }
  std::fputc('"', out_);
}

void JsonWriter::open(char bracket, std::string_view key) {
  prefix(key);
  std::fputc(bracket, out_);
  if (depth_ + 1 < kMaxDepth) ++depth_;
  first_[depth_] = true;
}

void JsonWriter::close(char bracket) {
  const bool empty = first_[depth_];
  if (depth_ > 0) --depth_;
  if (!empty) {
    std::fputc('\n', out_);
    std::fprintf(out_, "%*s", 2 * depth_, "");
  }
  std::fputc(bracket, out_);
}

void JsonWriter::begin_object(std::string_view key) { open('{', key); }
void JsonWriter::end_object() { close('}'); }
void JsonWriter::begin_array(std::string_view key) { open('[', key); }
void JsonWriter::end_array() { close(']'); }

void JsonWriter::value(std::string_view key, double v) {
  prefix(key);
  if (std::isfinite(v)) {
    std::fprintf(out_, "%.6g", v);
  } else {
    std::fputs("null", out_);
  }
}

void JsonWriter::value(std::string_view key, std::uint64_t v) {
  prefix(key);
  std::fprintf(out_, "%" PRIu64, v);
}

void JsonWriter::value(std::string_view key, std::int64_t v) {
  prefix(key);
  std::fprintf(out_, "%" PRId64, v);
}

void JsonWriter::value(std::string_view key, bool v) {
  prefix(key);
  std::fputs(v ? "true" : "false", out_);
}

void JsonWriter::value(std::string_view key, std::string_view v) {
  prefix(key);
  write_string(v);
}

void JsonWriter::null(std::string_view key) {
  prefix(key);
  std::fputs("null", out_);
}

void JsonWriter::finish() { std::fputc('\n', out_); }

}  // namespace socnav::firmware
