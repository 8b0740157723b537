#pragma once
// A small streaming JSON writer for the machine-readable reports: it tracks commas and nesting,
// escapes strings, and writes non-finite numbers as null. Runs after the loop, never inside it.
#include <cstdint>
#include <cstdio>
#include <string_view>

namespace socnav::firmware {

class JsonWriter {
 public:
  static constexpr int kMaxDepth = 16;

  explicit JsonWriter(std::FILE* out) : out_(out) {}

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

 private:
  void prefix(std::string_view key);
  void write_string(std::string_view s);
  void open(char bracket, std::string_view key);
  void close(char bracket);

  std::FILE* out_;
  int depth_ = 0;
  bool first_[kMaxDepth] = {true};
};

}  // namespace socnav::firmware
