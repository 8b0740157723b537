#pragma once
// A string with inline storage: names, hosts and messages that live in the loop's static state.
#include <cstdarg>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <string_view>

namespace socnav::hal {

template <std::size_t Capacity>
class FixedString {
 public:
  FixedString() = default;
  FixedString(std::string_view text) { assign(text); }  // NOLINT: implicit by design

  // Copies at most Capacity - 1 characters; returns false when `text` was cut.
  bool assign(std::string_view text) {
    const std::size_t n = text.size() < Capacity ? text.size() : Capacity - 1;
    std::memcpy(chars_, text.data(), n);
    chars_[n] = '\0';
    size_ = n;
    return n == text.size();
  }

  // printf-style formatting into the inline buffer; the result is cut to fit.
  __attribute__((format(printf, 2, 3))) void format(const char* fmt, ...) {
    va_list args;
    va_start(args, fmt);
    vformat(fmt, args);
    va_end(args);
  }
  __attribute__((format(printf, 2, 0))) void vformat(const char* fmt, va_list args) {
    const int n = std::vsnprintf(chars_, Capacity, fmt, args);
    size_ = n < 0 ? 0
                  : (static_cast<std::size_t>(n) < Capacity ? static_cast<std::size_t>(n)
                                                            : Capacity - 1);
  }

  const char* c_str() const { return chars_; }
  std::string_view view() const { return {chars_, size_}; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  static constexpr std::size_t capacity() { return Capacity; }
  bool operator==(std::string_view other) const { return view() == other; }

 private:
  char chars_[Capacity] = {};
  std::size_t size_ = 0;
};

}  // namespace socnav::hal
