#pragma once
// A small streaming JSON writer: it tracks commas and nesting, escapes strings, and writes
// non-finite numbers as null. To a file, indented (the reports, after the loop), or into a fixed
// buffer on one line (the command channel's replies and telemetry, inside the loop: no heap).
#include <cstdint>
#include <cstdio>
#include <span>
#include <string_view>

namespace socnav::firmware {

class JsonWriter {
 public:
  static constexpr int kMaxDepth = 16;

  explicit JsonWriter(std::FILE* out) : out_(out) {}
  // One line into `buffer`; what does not fit is cut and overflowed() says so.
  explicit JsonWriter(std::span<char> buffer) : buffer_(buffer), compact_(true) {}

  void begin_object(std::string_view key = {});
  void end_object();
  void begin_array(std::string_view key = {});
  void end_array();

  void value(std::string_view key, double v);
  void value(std::string_view key, std::uint64_t v);
  void value(std::string_view key, std::int64_t v);
  void value(std::string_view key, std::uint32_t v) { value(key, std::uint64_t{v}); }
  void value(std::string_view key, int v) { value(key, std::int64_t{v}); }
  void value(std::string_view key, bool v);
  void value(std::string_view key, std::string_view v);
  void value(std::string_view key, const char* v) { value(key, std::string_view(v)); }
  void null(std::string_view key);
  // Ends the document with a newline.
  void finish();

  // The buffer's text so far (buffer mode).
  std::string_view text() const { return {buffer_.data(), used_}; }
  bool overflowed() const { return overflowed_; }

 private:
  void put(char c);
  void put(std::string_view s);
  __attribute__((format(printf, 2, 3))) void print(const char* fmt, ...);
  void prefix(std::string_view key);
  void write_string(std::string_view s);
  void open(char bracket, std::string_view key);
  void close(char bracket);

  std::FILE* out_ = nullptr;
  std::span<char> buffer_;
  std::size_t used_ = 0;
  bool compact_ = false;
  bool overflowed_ = false;
  int depth_ = 0;
  bool first_[kMaxDepth] = {true};
};

}  // namespace socnav::firmware
