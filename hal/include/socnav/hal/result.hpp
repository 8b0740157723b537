#pragma once
// Errors as values. Everything that reads user input or hardware replies returns one of these
// instead of throwing: the caller decides between a clear message at init and a safe reaction in
// the loop.
#include <cstdint>
#include <utility>

#include "socnav/hal/fixed_string.hpp"

namespace socnav::hal {

enum class ErrorCode : std::uint8_t {
  kInvalidArgument,  // a value out of its allowed range
  kParseError,       // malformed file or frame
  kNotFound,         // missing file, key or device
  kUnavailable,      // the device or feature is not in this build or not reachable
  kCapacity,         // a fixed capacity would be exceeded
  kIo,               // an operating-system call failed
  kTimeout,
};

const char* to_string(ErrorCode code);

struct Error {
  ErrorCode code = ErrorCode::kInvalidArgument;
  FixedString<256> message;

  __attribute__((format(printf, 2, 3))) static Error make(ErrorCode code, const char* fmt, ...);
};

// Either a value or an Error. Small on purpose: no exceptions, no heap.
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : ok_(true), value_(std::move(value)) {}       // NOLINT: implicit by design
  Result(Error error) : ok_(false), error_(std::move(error)) {}  // NOLINT: implicit by design

  bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  const T& value() const { return value_; }
  T& value() { return value_; }
  const Error& error() const { return error_; }

 private:
  bool ok_;
  T value_{};
  Error error_{};
};

// A Result that carries no value: success or an Error.
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(Error error) : ok_(false), error_(std::move(error)) {}  // NOLINT: implicit by design
  static Status success() { return {}; }

  bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  const Error& error() const { return error_; }

 private:
  bool ok_ = true;
  Error error_{};
};

}  // namespace socnav::hal
