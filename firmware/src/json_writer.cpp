#include "socnav/firmware/json_writer.hpp"

#include <cinttypes>
#include <cmath>
#include <cstdarg>

namespace socnav::firmware {

void JsonWriter::put(char c) {
  if (out_ != nullptr) {
    std::fputc(c, out_);
  } else if (used_ < buffer_.size()) {
    buffer_[used_++] = c;
  } else {
    overflowed_ = true;
  }
}

void JsonWriter::put(std::string_view s) {
  for (const char c : s) put(c);
}

void JsonWriter::print(const char* fmt, ...) {
  char text[64];
  va_list args;
  va_start(args, fmt);
  const int n = std::vsnprintf(text, sizeof text, fmt, args);
  va_end(args);
  if (n > 0)
    put(std::string_view(text, static_cast<std::size_t>(n) < sizeof text ? n : sizeof text - 1));
}

void JsonWriter::prefix(std::string_view key) {
  if (depth_ > 0) {
    if (!first_[depth_]) put(',');
    if (!compact_) {
      put('\n');
      for (int i = 0; i < 2 * depth_; ++i) put(' ');
    }
    first_[depth_] = false;
  }
  if (!key.empty()) {
    write_string(key);
    put(compact_ ? ":" : ": ");
  }
}

void JsonWriter::write_string(std::string_view s) {
  put('"');
  for (const char c : s) {
    switch (c) {
      case '"':
        put("\\\"");
        break;
      case '\\':
        put("\\\\");
        break;
      case '\n':
        put("\\n");
        break;
      case '\t':
        put("\\t");
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          print("\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
        } else {
          put(c);
        }
    }
  }
  put('"');
}

void JsonWriter::open(char bracket, std::string_view key) {
  prefix(key);
  put(bracket);
  if (depth_ + 1 < kMaxDepth) ++depth_;
  first_[depth_] = true;
}

void JsonWriter::close(char bracket) {
  const bool empty = first_[depth_];
  if (depth_ > 0) --depth_;
  if (!empty && !compact_) {
    put('\n');
    for (int i = 0; i < 2 * depth_; ++i) put(' ');
  }
  put(bracket);
}

void JsonWriter::begin_object(std::string_view key) {
  open('{', key);
}
void JsonWriter::end_object() {
  close('}');
}
void JsonWriter::begin_array(std::string_view key) {
  open('[', key);
}
void JsonWriter::end_array() {
  close(']');
}

void JsonWriter::value(std::string_view key, double v) {
  prefix(key);
  if (std::isfinite(v)) {
    print("%.6g", v);
  } else {
    put("null");
  }
}

void JsonWriter::value(std::string_view key, std::uint64_t v) {
  prefix(key);
  print("%" PRIu64, v);
}

void JsonWriter::value(std::string_view key, std::int64_t v) {
  prefix(key);
  print("%" PRId64, v);
}

void JsonWriter::value(std::string_view key, bool v) {
  prefix(key);
  put(v ? "true" : "false");
}

void JsonWriter::value(std::string_view key, std::string_view v) {
  prefix(key);
  write_string(v);
}

void JsonWriter::null(std::string_view key) {
  prefix(key);
  put("null");
}

void JsonWriter::finish() {
  put('\n');
}

}  // namespace socnav::firmware
